#include "dem/BedScript.hpp"

#include <fmt/format.h>

namespace ligfoam::dem {

namespace {

// A 2x2 peratomtypepair table: (particle, particle), (particle, wall), (wall, particle),
// (wall, wall). The wall-wall entry is never used; it repeats the particle-wall value.
std::string pairTable(const char* fixId, const char* property, double particleValue, double wallValue) {
    return fmt::format("fix {} all property/global {} peratomtypepair 2 {:.17g} {:.17g} {:.17g} {:.17g}",
                       fixId, property, particleValue, wallValue, wallValue, wallValue);
}

// Everything after the box exists: materials, contact model, walls, gravity, integration.
void appendModel(std::vector<std::string>& c, const DemParameters& p) {
    const ContactCoefficients k = contactCoefficients(p);
    // Neighbour skin: a quarter diameter; particles here move < 1 m/s, i.e. < 1e-3 d a step.
    c.push_back(fmt::format("neighbor {:.17g} bin", 0.25 * p.particleDiameter));
    c.push_back("neigh_modify delay 0");
    const bool hertz = p.contactModel == ContactModel::hertz;
    if (hertz) {
        // one material for particles and walls; LIGGGHTS derives the damping of each contact
        // from e and the pair's effective mass
        c.push_back(fmt::format("fix youngs all property/global youngsModulus peratomtype {0:.17g} {0:.17g}",
                                p.youngsModulus));
        c.push_back(fmt::format("fix poisson all property/global poissonsRatio peratomtype {0:.17g} {0:.17g}",
                                p.poissonRatio));
        c.push_back(pairTable("restitution", "coefficientRestitution", p.restitution, wallRestitution(p)));
    } else {
        // one stiffness for every contact; the dashpot differs by m_eff (and e_w)
        c.push_back(pairTable("kn", "kn", p.normalStiffness, p.normalStiffness));
        c.push_back(pairTable("kt", "kt", p.tangentialStiffness, p.tangentialStiffness));
        c.push_back(pairTable("gamman", "gamman", k.normalDampingParticle, k.normalDampingWall));
        c.push_back(pairTable("gammat", "gammat", k.tangentialDampingParticle, k.tangentialDampingWall));
    }
    c.push_back(pairTable("friction", "coefficientFriction", p.frictionCoefficient, wallFrictionCoefficient(p)));
    const char* model = hertz ? "hertz" : "hooke/stiffness";
    c.push_back(fmt::format("pair_style gran model {} tangential history", model));
    c.push_back("pair_coeff * *");
    c.push_back(fmt::format("timestep {:.17g}", p.timeStep));
    c.push_back(fmt::format("fix gravity all gravity {:.17g} vector 0 -1 0", p.gravity));
    const struct { const char* id; const char* plane; double at; } walls[] = {
        {"wallLeft", "xplane", 0.0},  {"wallRight", "xplane", p.box.width},
        {"wallBottom", "yplane", 0.0}, {"wallTop", "yplane", p.box.height},
        {"wallFront", "zplane", 0.0},  {"wallRear", "zplane", p.box.thickness}};
    for (const auto& w : walls) {
        c.push_back(fmt::format(
            "fix {} all wall/gran model {} tangential history primitive type {} {} {:.17g}",
            w.id, model, wallType, w.plane, w.at));
    }
    c.push_back("fix integrate all nve/sphere");
    // LIGGGHTS would drop lost particles silently (or exit() on 'error'); DemSession counts
    // them after every run and throws with the step instead.
    c.push_back("thermo_modify lost ignore norm no");
}

void appendPreamble(std::vector<std::string>& c) {
    for (const char* line : {"units si", "atom_style granular", "atom_modify map array",
                             "boundary f f f", "newton off", "communicate single vel yes",
                             // The bed is wide in x and thin in z: split it along x only (a split
                             // along y leaves ranks above the bed without particles).
                             "processors * 1 1"}) {
        c.emplace_back(line);
    }
}

}  // namespace

std::vector<std::string> bedSetupCommands(const DemParameters& p) {
    std::vector<std::string> c;
    appendPreamble(c);
    c.push_back(fmt::format("region bedBox block 0 {:.17g} 0 {:.17g} 0 {:.17g} units box",
                            p.box.width, p.box.height, p.box.thickness));
    c.push_back("create_box 2 bedBox");
    appendModel(c, p);
    return c;
}

std::vector<std::string> bedRestartCommands(const DemParameters& p, const std::filesystem::path& restart) {
    std::vector<std::string> c;
    appendPreamble(c);
    c.push_back("read_restart " + restart.string());
    appendModel(c, p);
    return c;
}

std::vector<std::string> fillCommands(const DemParameters& p, double fillHeight) {
    const double r = 0.5 * p.particleDiameter;
    return {
        fmt::format("fix particleTemplate all particletemplate/sphere {} atom_type {} density constant "
                    "{:.17g} radius constant {:.17g}", p.randomSeed, particleType, p.particleDensity, r),
        // The two other seeds are fixed primes (LIGGGHTS wants primes > 10000).
        fmt::format("fix particleDistribution all particledistribution/discrete 32452843 1 particleTemplate 1.0"),
        fmt::format("region fillRegion block {0:.17g} {1:.17g} {0:.17g} {2:.17g} {0:.17g} {3:.17g} units box",
                    r, p.box.width - r, fillHeight, p.box.thickness - r),
        fmt::format("fix fill all insert/pack seed 32452867 distributiontemplate particleDistribution "
                    "insert_every once overlapcheck yes all_in yes particles_in_region {} region fillRegion",
                    p.particleCount),
    };
}

}  // namespace ligfoam::dem
