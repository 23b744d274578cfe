#pragma once
// Every setting of a coupled CFD-DEM run that is not a DEM parameter (those are
// dem::DemParameters), with its default in one place, and the table of its keys, ranges and
// units that feeds the reader of constant/couplingProperties, its error messages and the docs
// (docs/coupled-solver.md). Header-only, no OpenFOAM, no LIGGGHTS.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "coupling/DidYouMean.hpp"
#include "coupling/ParticleCellExchange.hpp"
#include "coupling/SphereBoxVolume.hpp"

namespace ligfoam::coupling {

// Where the particles of the run come from.
enum class ParticleSource {
    restart,  // a LIGGGHTS restart written by ligfoam-pack-bed (the beds)
    list      // explicit positions, at rest (single-particle validation cases)
};
inline constexpr std::array<const char*, 2> particleSourceNames{"restart", "list"};

struct CouplingSettings {
    ParticleSource particleSource = ParticleSource::restart;
    std::string restartFile;               // relative to the case directory (particleSource restart)
    std::vector<Point3> particlePositions; // [m] (particleSource list)
    bool frozenParticles = false;          // particles held fixed (v = 0): no DEM advance
    double snapshotRate = 50.0;            // particle snapshots [Hz]; 0: none
    std::string snapshotFile = "particles.h5";  // relative to the case directory
    // Diagnostic: every CFD step, each particle's id, beta and drag (at the slip the gas step is
    // solved with) appended as text to this file + ".<rank>" (case-relative); empty: none.
    // Large (a line per particle and step): for tests and debugging, not production runs.
    std::string particleForcesFile;
    DragSettings drag;                     // gas density, viscosity, drag clip
    // The gas equations see eps = max(1 - alpha_s, minVoidFraction): a cell can momentarily be
    // over-packed by the spread of overlapping spheres. 1 - drag.maxSolidsFraction by default,
    // so the drag law and the gas see the same bound.
    double minVoidFraction = 0.3;
    // The run stops if the gas (interstitial) Courant number exceeds it: PISO without outer
    // corrections loses accuracy and then stability above 1. The bed at dt = 1e-4 s stays near 0.1.
    double maxCourant = 1.0;
    // Simulated time between checkpoints [s], taken at field writes (the checkpoint's gas is the
    // time directory): at the first write at or past each multiple of it since t = 0, and at the
    // last step. 0: at every field write. A checkpoint of the full bed costs about 0.4 s (the
    // DEM restart and the LIGGGHTS set-ups that keep a resumed run bitwise), a field write a few
    // ms: the bed template takes one per 0.1 s (docs/coupled-solver.md, Checkpoints).
    double checkpointInterval = 0.0;
};

// A scalar key of couplingProperties: its range (inclusive unless open), unit and meaning.
struct ScalarKey {
    const char* name;
    double lower, upper;
    bool lowerOpen, upperOpen;
    const char* unit;
    const char* meaning;
    double CouplingSettings::*member;            // either a member of CouplingSettings ...
    double DragSettings::*dragMember;            // ... or of its DragSettings
    double GasProperties::*gasMember;            // ... or of the gas properties
};

inline constexpr double unbounded = std::numeric_limits<double>::infinity();

inline const std::vector<ScalarKey>& couplingScalarKeys() {
    static const std::vector<ScalarKey> keys{
        {"gasDensity", 0.0, unbounded, true, true, "kg/m^3", "rho_g", nullptr, nullptr,
         &GasProperties::density},
        {"gasDynamicViscosity", 0.0, unbounded, true, true, "Pa s", "mu_g", nullptr, nullptr,
         &GasProperties::dynamicViscosity},
        {"maxSolidsFraction", 0.0, 0.95, true, false, "-", "alpha_s seen by the drag law is clipped to it",
         nullptr, &DragSettings::maxSolidsFraction, nullptr},
        {"minVoidFraction", 0.05, 1.0, false, true, "-", "eps seen by the gas equations is bounded below by it",
         &CouplingSettings::minVoidFraction, nullptr, nullptr},
        {"snapshotRate", 0.0, 1e6, false, false, "Hz", "particle snapshots per simulated second (0: none)",
         &CouplingSettings::snapshotRate, nullptr, nullptr},
        {"maxCourant", 0.0, 1e3, true, false, "-", "the run stops if the gas Courant number exceeds it",
         &CouplingSettings::maxCourant, nullptr, nullptr},
        {"checkpointInterval", 0.0, unbounded, false, true, "s",
         "simulated time between checkpoints, taken at field writes (0: every write)",
         &CouplingSettings::checkpointInterval, nullptr, nullptr},
    };
    return keys;
}

inline double& scalarKeyValue(const ScalarKey& key, CouplingSettings& s) {
    if (key.member != nullptr) return s.*key.member;
    if (key.dragMember != nullptr) return s.drag.*key.dragMember;
    return s.drag.gas.*key.gasMember;
}

inline bool inRange(const ScalarKey& key, double v) {
    if (!std::isfinite(v)) return false;
    const bool aboveLower = key.lowerOpen ? v > key.lower : v >= key.lower;
    const bool belowUpper = key.upperOpen ? v < key.upper : v <= key.upper;
    return aboveLower && belowUpper;
}

// "(0, 0.95]", "[0.05, 1)", "(0, inf)"
inline std::string rangeText(const ScalarKey& key) {
    auto num = [](double v) {
        if (std::isinf(v)) return std::string("inf");
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') s.pop_back();
        return s;
    };
    return std::string(key.lowerOpen ? "(" : "[") + num(key.lower) + ", " + num(key.upper) +
           (key.upperOpen ? ")" : "]");
}

}  // namespace ligfoam::coupling
