#pragma once
// The gas's void fraction from the exchange's solids fraction (docs/physics.md §2):
//   eps_c = max(1 - alpha_s,c, minVoidFraction)
// The floor keeps the gas equations off eps -> 0 where the spread of overlapping spheres over-packs
// a cell for a moment; it changes the gas's solids volume Σ (1 - eps_c) V_c by the floored
// cells' excess only, so it returns how many cells it floored.
#include <cstddef>
#include <vector>

namespace ligfoam::coupling {

// voidFraction resized to solidsFraction's size; the count of cells floored.
std::size_t voidFractionFromSolids(const std::vector<double>& solidsFraction, double minVoidFraction,
                                   std::vector<double>& voidFraction);

}  // namespace ligfoam::coupling
