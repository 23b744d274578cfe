#pragma once
// The plain-data particle exchange type between dem-side and the coupling core: structure of
// arrays in SI units, local particles of one rank only. No LIGGGHTS type leaks through it.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ligfoam::coupling {

struct ParticleBatch {
    std::vector<std::int64_t> id;    // global particle id (LIGGGHTS tag), >= 1
    std::vector<double> position;    // x0 y0 z0 x1 y1 z1 ... [m]
    std::vector<double> velocity;    // [m/s], same layout
    std::vector<double> diameter;    // [m]

    std::size_t size() const { return id.size(); }
    void resize(std::size_t n) {
        id.resize(n);
        position.resize(3 * n);
        velocity.resize(3 * n);
        diameter.resize(n);
    }
};

}  // namespace ligfoam::coupling
