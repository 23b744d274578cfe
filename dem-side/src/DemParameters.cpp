#include "dem/DemParameters.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ligfoam::dem {

namespace {
constexpr double pi = 3.14159265358979323846;
}

double sphereMass(double diameter, double density) {
    return density * pi * diameter * diameter * diameter / 6.0;
}

double wallRestitution(const DemParameters& p) { return p.wallRestitution.value_or(p.restitution); }

double wallFrictionCoefficient(const DemParameters& p) {
    return p.wallFrictionCoefficient.value_or(p.frictionCoefficient);
}

double dampingRatioFromRestitution(double restitution) {
    const double lnE = std::log(restitution);
    return -lnE / std::sqrt(pi * pi + lnE * lnE);
}

double massNormalisedDamping(double stiffness, double effectiveMass, double dampingRatio) {
    return 2.0 * dampingRatio * std::sqrt(stiffness / effectiveMass);
}

double dampedCollisionTime(double stiffness, double effectiveMass, double dampingRatio) {
    const double omega0 = std::sqrt(stiffness / effectiveMass);
    return pi / (omega0 * std::sqrt(1.0 - dampingRatio * dampingRatio));
}

double hertzCollisionTime(double effectiveMass, double effectiveRadius, double youngsModulus, double poissonRatio,
                          double impactVelocity) {
    const double yEff = youngsModulus / (2.0 * (1.0 - poissonRatio * poissonRatio));
    // 2.868 = 2 * 1.4716 (the half-period integral of the Hertz oscillator, Johnson eq. 11.47)
    return 2.868 * std::pow(effectiveMass * effectiveMass / (effectiveRadius * yEff * yEff * impactVelocity), 0.2);
}

ContactCoefficients contactCoefficients(const DemParameters& p) {
    ContactCoefficients c{};
    c.particleMass = sphereMass(p.particleDiameter, p.particleDensity);
    c.dampingRatio = dampingRatioFromRestitution(p.restitution);
    c.dampingRatioWall = dampingRatioFromRestitution(wallRestitution(p));
    const double mPair = 0.5 * c.particleMass;  // two equal spheres
    const double mWall = c.particleMass;         // a sphere against an immovable wall
    c.normalDampingParticle = massNormalisedDamping(p.normalStiffness, mPair, c.dampingRatio);
    c.normalDampingWall = massNormalisedDamping(p.normalStiffness, mWall, c.dampingRatioWall);
    c.tangentialDampingParticle = massNormalisedDamping(p.tangentialStiffness, mPair, c.dampingRatio);
    c.tangentialDampingWall = massNormalisedDamping(p.tangentialStiffness, mWall, c.dampingRatioWall);
    if (p.contactModel == ContactModel::hertz) {
        const double r = 0.5 * p.particleDiameter;   // R_eff: R/2 between equal spheres, R on a wall
        c.collisionTimeParticle = hertzCollisionTime(mPair, 0.5 * r, p.youngsModulus, p.poissonRatio, p.maxImpactVelocity);
        c.collisionTimeWall = hertzCollisionTime(mWall, r, p.youngsModulus, p.poissonRatio, p.maxImpactVelocity);
    } else {
        c.collisionTimeParticle = dampedCollisionTime(p.normalStiffness, mPair, c.dampingRatio);
        c.collisionTimeWall = dampedCollisionTime(p.normalStiffness, mWall, c.dampingRatioWall);
    }
    return c;
}

double maximumTimeStep(const DemParameters& p) {
    const ContactCoefficients c = contactCoefficients(p);
    auto limit = [&](double collisionTime, double zeta) {
        return collisionTime / std::fmax(p.minStepsPerCollision, p.stepsPerDampingRatio * zeta);
    };
    return std::fmin(limit(c.collisionTimeParticle, c.dampingRatio), limit(c.collisionTimeWall, c.dampingRatioWall));
}

double roundMaximumTimeStep(const DemParameters& p) {
    const double dtMax = maximumTimeStep(p);
    const double unit = std::pow(10.0, std::floor(std::log10(dtMax)));
    return std::floor(dtMax / unit) * unit;
}

std::vector<std::string> checkDemParameters(const DemParameters& p, const std::string& where) {
    std::vector<std::string> problems;
    auto require = [&](bool ok, const char* key, double given, const char* allowed) {
        if (!ok) problems.push_back(fmt::format("{}: {} = {}: {}", where, key, given, allowed));
    };
    require(p.box.width > 0, "box.width", p.box.width, "must be > 0 m");
    require(p.box.height > 0, "box.height", p.box.height, "must be > 0 m");
    require(p.box.thickness > 0, "box.thickness", p.box.thickness, "must be > 0 m");
    require(p.particleCount >= 1, "particleCount", static_cast<double>(p.particleCount), "must be >= 1");
    require(p.particleDiameter > 0, "particleDiameter", p.particleDiameter, "must be > 0 m");
    const double smallestSide = std::fmin(p.box.width, std::fmin(p.box.height, p.box.thickness));
    require(!(p.particleDiameter > 0) || p.particleDiameter < smallestSide, "particleDiameter",
            p.particleDiameter, "must be smaller than the smallest box side");
    require(p.particleDensity > 0, "particleDensity", p.particleDensity, "must be > 0 kg/m^3");
    require(p.normalStiffness > 0, "normalStiffness", p.normalStiffness, "must be > 0 N/m");
    require(p.tangentialStiffness > 0, "tangentialStiffness", p.tangentialStiffness, "must be > 0 N/m");
    require(p.restitution > 0 && p.restitution <= 1, "restitution", p.restitution,
            "must be in (0, 1] (a linear dashpot cannot give e = 0)");
    require(p.frictionCoefficient >= 0, "frictionCoefficient", p.frictionCoefficient,
            "must be >= 0 (tan of the friction angle)");
    const double ew = wallRestitution(p), muw = wallFrictionCoefficient(p);
    if (p.wallRestitution) {
        require(ew > 0 && ew <= 1, "wallRestitution", ew, "must be in (0, 1] (a linear dashpot cannot give e = 0)");
    }
    if (p.wallFrictionCoefficient) {
        require(muw >= 0, "wallFrictionCoefficient", muw, "must be >= 0 (tan of the friction angle)");
    }
    require(p.gravity >= 0, "gravity", p.gravity, "must be >= 0 m/s^2 (it acts along -y)");
    const bool hertz = p.contactModel == ContactModel::hertz;
    if (hertz) {
        require(p.youngsModulus > 0, "youngsModulus", p.youngsModulus, "must be > 0 Pa");
        require(p.poissonRatio >= 0 && p.poissonRatio < 0.5, "poissonRatio", p.poissonRatio, "must be in [0, 0.5)");
        require(p.maxImpactVelocity > 0, "maxImpactVelocity", p.maxImpactVelocity, "must be > 0 m/s");
    }
    require(p.minStepsPerCollision >= 10, "minStepsPerCollision", p.minStepsPerCollision,
            "must be >= 10");
    require(p.stepsPerDampingRatio >= 0, "stepsPerDampingRatio", p.stepsPerDampingRatio, "must be >= 0");
    require(p.timeStep > 0, "timeStep", p.timeStep, "must be > 0 s");
    require(p.randomSeed > 10000, "randomSeed", p.randomSeed, "must be a prime > 10000 (LIGGGHTS)");
    // The collision time needs valid diameter, density, stiffness and restitution.
    const bool contactValid = p.particleDiameter > 0 && p.particleDensity > 0 && p.normalStiffness > 0 &&
                              p.tangentialStiffness > 0 && p.restitution > 0 && p.restitution <= 1 &&
                              ew > 0 && ew <= 1 &&
                              (!hertz || (p.youngsModulus > 0 && p.poissonRatio >= 0 && p.poissonRatio < 0.5 &&
                                          p.maxImpactVelocity > 0)) &&
                              p.minStepsPerCollision >= 10 && p.stepsPerDampingRatio >= 0 && p.timeStep > 0;
    if (!contactValid) return problems;

    const ContactCoefficients c = contactCoefficients(p);
    const double dtMax = maximumTimeStep(p);
    if (p.timeStep > dtMax) {
        problems.push_back(fmt::format(
            "{}: timeStep = {:g} s: too large for the collision times {:.4g} s (particle-particle, "
            "restitution {:g}) and {:.4g} s (particle-wall, restitution {:g}); must be <= {:.4g} s",
            where, p.timeStep, c.collisionTimeParticle, p.restitution, c.collisionTimeWall, ew, dtMax));
    }
    if (!(p.box.width > 0 && p.box.height > 0 && p.box.thickness > 0 && p.particleCount >= 1)) return problems;
    const double bedVolume = p.box.width * p.box.height * p.box.thickness;
    const double solidsVolume = static_cast<double>(p.particleCount) * pi *
                                std::pow(p.particleDiameter, 3) / 6.0;
    if (solidsVolume > 0.64 * bedVolume) {
        problems.push_back(fmt::format(
            "{}: particleCount = {}: {:.4g} m^3 of spheres cannot fit in the {:.4g} m^3 box "
            "(random close packing is 0.64)", where, p.particleCount, solidsVolume, bedVolume));
    }
    return problems;
}

double packedSolidsFraction(const DemParameters& p, double bedHeight) {
    const double solidsVolume = static_cast<double>(p.particleCount) * pi *
                                std::pow(p.particleDiameter, 3) / 6.0;
    return solidsVolume / (p.box.width * bedHeight * p.box.thickness);
}

}  // namespace ligfoam::dem
