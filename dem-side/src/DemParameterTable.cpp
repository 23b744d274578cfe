#include "dem/DemParameterTable.hpp"

#include <fmt/format.h>

#include <cmath>

#include "coupling/DidYouMean.hpp"

namespace ligfoam::dem {

namespace {
#define LIGFOAM_DEM_KEY(key, member, unit, text)                                       \
    DemParameterKey {                                                                  \
        key, unit, text, [](const DemParameters& p) { return static_cast<double>(p.member); }, \
            [](DemParameters& p, double v) { p.member = static_cast<decltype(p.member)>(v); } \
    }
// sizeClass<K+1>Diameter and sizeClass<K+1>MassFraction: setting either makes the class exist
// (classes before it exist too, as zeros until given, so a gap is reported by the range check).
template <std::size_t K>
double classDiameter(const DemParameters& p) { return K < p.sizeClasses.size() ? p.sizeClasses[K].diameter : 0.0; }
template <std::size_t K>
double classMassFraction(const DemParameters& p) {
    return K < p.sizeClasses.size() ? p.sizeClasses[K].massFraction : 0.0;
}
template <std::size_t K>
SizeClass& sizeClass(DemParameters& p) {
    if (p.sizeClasses.size() <= K) p.sizeClasses.resize(K + 1, SizeClass{0.0, 0.0});
    return p.sizeClasses[K];
}
template <std::size_t K>
void setClassDiameter(DemParameters& p, double v) { sizeClass<K>(p).diameter = v; }
template <std::size_t K>
void setClassMassFraction(DemParameters& p, double v) { sizeClass<K>(p).massFraction = v; }

#define LIGFOAM_SIZE_CLASS_KEYS(k)                                                                     \
    DemParameterKey{"sizeClass" #k "Diameter", "m", "diameter of size class " #k " (a distribution)", \
                    classDiameter<k - 1>, setClassDiameter<k - 1>},                                    \
        DemParameterKey {                                                                              \
        "sizeClass" #k "MassFraction", "1", "share of the solids mass in size class " #k,              \
            classMassFraction<k - 1>, setClassMassFraction<k - 1>                                      \
    }
}  // namespace

const std::vector<DemParameterKey>& demParameterKeys() {
    static const std::vector<DemParameterKey> keys{
        LIGFOAM_DEM_KEY("width", box.width, "m", "bed width W (x)"),
        LIGFOAM_DEM_KEY("height", box.height, "m", "bed height H (y, gravity along -y)"),
        LIGFOAM_DEM_KEY("thickness", box.thickness, "m", "bed thickness Z (z)"),
        LIGFOAM_DEM_KEY("particleCount", particleCount, "1", "number of spheres"),
        LIGFOAM_DEM_KEY("particleDiameter", particleDiameter, "m", "sphere diameter d_p"),
        LIGFOAM_DEM_KEY("particleDensity", particleDensity, "kg/m^3", "solids density rho_s"),
        LIGFOAM_DEM_KEY("normalStiffness", normalStiffness, "N/m", "linear spring k_n"),
        LIGFOAM_DEM_KEY("tangentialStiffness", tangentialStiffness, "N/m", "linear spring k_t"),
        LIGFOAM_DEM_KEY("restitution", restitution, "1", "restitution coefficient e, particle-particle"),
        LIGFOAM_DEM_KEY("frictionCoefficient", frictionCoefficient, "1", "Coulomb mu = tan(friction angle), particle-particle"),
        DemParameterKey{"wallRestitution", "1", "restitution particle-wall (default: restitution)",
                        [](const DemParameters& p) { return wallRestitution(p); },
                        [](DemParameters& p, double v) { p.wallRestitution = v; }},
        DemParameterKey{"wallFrictionCoefficient", "1", "Coulomb mu particle-wall (default: frictionCoefficient)",
                        [](const DemParameters& p) { return wallFrictionCoefficient(p); },
                        [](DemParameters& p, double v) { p.wallFrictionCoefficient = v; }},
        LIGFOAM_DEM_KEY("youngsModulus", youngsModulus, "Pa", "Young's modulus Y (contactModel hertz)"),
        LIGFOAM_DEM_KEY("poissonRatio", poissonRatio, "1", "Poisson's ratio nu (contactModel hertz)"),
        LIGFOAM_DEM_KEY("maxImpactVelocity", maxImpactVelocity, "m/s", "fastest impact the Hertz step resolves"),
        LIGFOAM_DEM_KEY("gravity", gravity, "m/s^2", "gravitational acceleration along -y"),
        LIGFOAM_DEM_KEY("timeStep", timeStep, "s", "DEM time step"),
        LIGFOAM_DEM_KEY("minStepsPerCollision", minStepsPerCollision, "1", "least DEM steps per contact"),
        LIGFOAM_DEM_KEY("stepsPerDampingRatio", stepsPerDampingRatio, "1", "DEM steps per contact per unit zeta"),
        LIGFOAM_DEM_KEY("randomSeed", randomSeed, "1", "seed of the particle templates (prime > 10000)"),
        LIGFOAM_DEM_KEY("packingSeed", packingSeed, "1", "seed of the random fill: another packs another bed (prime > 10000)"),
        LIGFOAM_SIZE_CLASS_KEYS(1), LIGFOAM_SIZE_CLASS_KEYS(2), LIGFOAM_SIZE_CLASS_KEYS(3),
        LIGFOAM_SIZE_CLASS_KEYS(4), LIGFOAM_SIZE_CLASS_KEYS(5), LIGFOAM_SIZE_CLASS_KEYS(6),
        LIGFOAM_SIZE_CLASS_KEYS(7), LIGFOAM_SIZE_CLASS_KEYS(8),
    };
    static_assert(maxSizeClasses == 8, "one LIGFOAM_SIZE_CLASS_KEYS per class");
    return keys;
}
#undef LIGFOAM_DEM_KEY
#undef LIGFOAM_SIZE_CLASS_KEYS

const char* contactModelName(ContactModel model) {
    return model == ContactModel::hertz ? "hertz" : "hooke/stiffness";
}

namespace {
constexpr ContactModel allContactModels[] = {ContactModel::hookeStiffness, ContactModel::hertz};
}

std::vector<std::string> contactModelNames() {
    std::vector<std::string> names;
    for (ContactModel m : allContactModels) names.emplace_back(contactModelName(m));
    return names;
}

std::vector<std::string> applyContactModel(const std::string& name, const std::string& where, DemParameters& p) {
    for (ContactModel m : allContactModels) {
        if (name == contactModelName(m)) {
            p.contactModel = m;
            return {};
        }
    }
    const std::vector<std::string> names = contactModelNames();
    const std::string hint = coupling::closestMatch(name, names);
    return {fmt::format("{}: contactModel = {}: must be one of: {}{}", where, name, fmt::join(names, " "),
                        hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint))};
}

std::vector<std::string> applyDemParameters(const std::vector<std::pair<std::string, double>>& values,
                                            const std::string& where, DemParameters& p) {
    std::vector<std::string> problems;
    std::vector<std::string> names;
    for (const auto& k : demParameterKeys()) names.emplace_back(k.name);
    for (const auto& [key, value] : values) {
        const DemParameterKey* match = nullptr;
        for (const auto& k : demParameterKeys()) {
            if (key == k.name) match = &k;
        }
        if (match == nullptr) {
            problems.push_back(fmt::format("{}: {}", where, coupling::unknownKeyMessage("DEM key", key, names)));
            continue;
        }
        const bool seed = key == "randomSeed" || key == "packingSeed";
        const bool integral = key == "particleCount" || seed;
        if (seed && value > 4294967295.0) {   // a seed is 32-bit: a larger one would wrap
            problems.push_back(fmt::format("{}: {} = {:.17g}: must be a prime in (10000, 4294967295]", where, key, value));
            continue;
        }
        if (!std::isfinite(value) || (integral && (value != std::floor(value) || value < 0))) {
            problems.push_back(fmt::format("{}: {} = {}: must be a {}", where, key, value,
                                           integral ? "non-negative whole number" : "finite number"));
            continue;
        }
        match->set(p, value);
    }
    // every problem at once: the range checks of what was applied follow the key problems
    for (auto& problem : checkDemParameters(p, where)) problems.push_back(std::move(problem));
    return problems;
}

}  // namespace ligfoam::dem
