#pragma once
// How the two codes advance together: one CFD step is a whole number of DEM steps; the exchange
// happens at every CFD step; snapshots at a whole number of DEM steps.
#include <cstdint>

namespace ligfoam::coupling {

struct CouplingSchedule {
    double cfdTimeStep;               // [s]
    double demTimeStep;               // [s]
    std::int64_t demStepsPerCfdStep;  // >= 1
};

// Throws std::invalid_argument naming both steps unless cfd / dem is a whole number >= 1
// (to 1e-9 relative: the time steps are user decimals such as 1e-4 and 4e-6).
CouplingSchedule makeCouplingSchedule(double cfdTimeStep, double demTimeStep);

}  // namespace ligfoam::coupling
