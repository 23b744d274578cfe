#include "coupling/VoidFraction.hpp"

#include <algorithm>

namespace ligfoam::coupling {

std::size_t voidFractionFromSolids(const std::vector<double>& solidsFraction, double minVoidFraction,
                                   std::vector<double>& voidFraction) {
    voidFraction.resize(solidsFraction.size());
    std::size_t floored = 0;
    for (std::size_t c = 0; c < solidsFraction.size(); ++c) {
        const double eps = 1.0 - solidsFraction[c];
        if (eps < minVoidFraction) ++floored;
        voidFraction[c] = std::max(eps, minVoidFraction);
    }
    return floored;
}

}  // namespace ligfoam::coupling
