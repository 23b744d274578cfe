#pragma once
// Measures of a packed bed from its particles (no LIGGGHTS): solids-fraction profile along the
// height with the exact sphere-slab volume, bulk solids fraction and static bed height.
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "coupling/ParticleBatch.hpp"
#include "dem/DemParameters.hpp"

namespace ligfoam::dem {

struct PackingReport {
    double slabHeight;                  // [m]
    std::vector<double> solidsFraction; // per horizontal slab from y = 0, over the full W x Z section
    double bulkSolidsFraction;          // mean over bulkLower <= y < bulkUpper
    double bedHeight;                   // V_solids / (W Z alpha_bulk) [m]
    double highestParticleTop;          // max(y + d/2) [m]
    double meanSpeed, maxSpeed;         // [m/s]
    // per size class (sizeClassesInForce order): its spheres' solids fraction per slab (summing
    // over the classes to solidsFraction), and its particle count
    std::vector<std::vector<double>> classSolidsFraction;
    std::vector<std::int64_t> classCounts;
};

// Collective over `comm` (each rank passes its local particles).
PackingReport measurePacking(MPI_Comm comm, const coupling::ParticleBatch& local, const DemParameters& p,
                             double slabHeight, double bulkLower, double bulkUpper);

}  // namespace ligfoam::dem
