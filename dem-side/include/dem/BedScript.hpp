#pragma once
// The LIGGGHTS input of the bed, generated from DemParameters (never hand-edited scripts):
// the box with six granular walls, the contact model with its per-contact-kind coefficients,
// gravity and integration. Atom type 1 is the particles, type 2 the walls' material.
#include <filesystem>
#include <string>
#include <vector>

#include "dem/DemParameters.hpp"

namespace ligfoam::dem {

inline constexpr int particleType = 1;
inline constexpr int wallType = 2;

// The box, domain decomposition, contact model, walls, gravity, time step and integrator for a
// new simulation (`create_box`) — no particles yet.
std::vector<std::string> bedSetupCommands(const DemParameters& p);

// The same bed continued from a LIGGGHTS restart file (`read_restart` instead of `create_box`).
// Contact coefficients, gravity and time step come from `p`, so a case can change them.
std::vector<std::string> bedRestartCommands(const DemParameters& p, const std::filesystem::path& restart);

// Insert p.particleCount non-overlapping spheres at random in the box up to `fillHeight`
// (one insertion, at the next step).
std::vector<std::string> fillCommands(const DemParameters& p, double fillHeight);

}  // namespace ligfoam::dem
