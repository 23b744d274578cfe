#include "coupling/CouplingSchedule.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace ligfoam::coupling {

CouplingSchedule makeCouplingSchedule(double cfdTimeStep, double demTimeStep) {
    if (!(cfdTimeStep > 0) || !(demTimeStep > 0)) {
        throw std::invalid_argument(fmt::format("CFD step {} s and DEM step {} s: both must be > 0",
                                                cfdTimeStep, demTimeStep));
    }
    const double ratio = cfdTimeStep / demTimeStep;
    const double whole = std::round(ratio);
    if (whole < 1 || std::abs(ratio - whole) > 1e-9 * ratio) {
        throw std::invalid_argument(fmt::format(
            "CFD step {:g} s is {:.6g} DEM steps of {:g} s; it must be a whole number >= 1 of them "
            "(e.g. {:g} s)", cfdTimeStep, ratio, demTimeStep, std::max(1.0, whole) * demTimeStep));
    }
    return {cfdTimeStep, demTimeStep, static_cast<std::int64_t>(whole)};
}

}  // namespace ligfoam::coupling
