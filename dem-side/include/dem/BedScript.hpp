#pragma once
// The LIGGGHTS input of the bed, generated from DemParameters (never hand-edited scripts):
// the box with six granular walls, the contact model with its per-contact-kind coefficients,
// gravity and integration. Atom types 1 ... N are the N size classes (one for a monodisperse
// bed), type N + 1 the walls' material (wallAtomType).
#include <filesystem>
#include <string>
#include <vector>

#include "dem/DemParameters.hpp"

namespace ligfoam::dem {

inline constexpr int particleType = 1;   // of a monodisperse bed, and of the first class

// The box, domain decomposition, contact model, walls, gravity, time step and integrator for a
// new simulation (`create_box`) — no particles yet.
std::vector<std::string> bedSetupCommands(const DemParameters& p);

// The same bed continued from a LIGGGHTS restart file (`read_restart` instead of `create_box`).
// Contact coefficients, gravity and time step come from `p`, so a case can change them.
std::vector<std::string> bedRestartCommands(const DemParameters& p, const std::filesystem::path& restart);

// Insert p.particleCount non-overlapping spheres at random in the box up to `fillHeight`
// (one insertion, at the next step), each class with its share of the mass on average.
std::vector<std::string> fillCommands(const DemParameters& p, double fillHeight);

}  // namespace ligfoam::dem
