// ligfoam-pack-bed: fill the bed with its particles and let them settle, once, into the packed
// bed every case starts from. Writes <output>/packedBed.restart (LIGGGHTS restart) and
// <output>/packedBed.json (height, solids fraction, settling history).
//
// The paper's static bed is 0.060 m (alpha_s = 0.60). A settle with the cases' friction
// (mu = 0.577) gives 0.063 m; the particles are therefore poured with a lower friction
// (--fill-friction) and the cases switch their own friction on when they read the restart.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "dem/BedPacking.hpp"
#include "dem/BedScript.hpp"
#include "dem/DemParameterTable.hpp"
#include "dem/DemSession.hpp"

namespace ld = ligfoam::dem;

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);

    CLI::App app{"Fill and settle the bed's particles into the packed bed all cases start from"};
    std::filesystem::path output = "packedBed";
    ld::DemParameters p;
    double fillHeight = 0.0, fillFriction = 0.1, maxTime = 1.0, chunkTime = 0.01, settledSpeed = 1e-3;
    app.add_option("-o,--output", output, "output directory (must not hold a packed bed already)");
    app.add_option("--particles", p.particleCount, "number of particles")->capture_default_str();
    app.add_option("--width", p.box.width, "bed width W [m]")->capture_default_str();
    std::vector<std::string> demValues;
    std::string contactModel = "hooke/stiffness";
    app.add_option("--contact-model", contactModel, "hooke/stiffness (the paper's) or hertz")->capture_default_str();
    app.add_option("--dem", demValues,
                   "a DEM parameter KEY=VALUE of the bed (repeatable; the keys of ligfoam-dem-check), e.g. "
                   "particleDiameter=1.5e-3 particleDensity=2600 thickness=0.006");
    app.add_option("--fill-height", fillHeight,
                   "top of the random fill region [m]; default: where the spheres fill a quarter of the "
                   "region (insert/pack fails above about 0.29), at most the box height");
    app.add_option("--fill-friction", fillFriction, "friction coefficient while pouring")->capture_default_str();
    app.add_option("--restitution", p.restitution, "restitution while pouring")->capture_default_str();
    app.add_option("--max-time", maxTime, "give up settling after this simulated time [s]")->capture_default_str();
    // The mean, not the maximum: a few rattlers bounce in their cages for a long time with
    // e = 0.9 without changing the packing.
    app.add_option("--settled-speed", settledSpeed, "settled when the mean particle speed is below [m/s]")->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        MPI_Finalize();
        return code;
    }
    // --particles and --width are DEM keys too: the --dem values apply over them
    std::vector<std::pair<std::string, double>> values;
    std::vector<std::string> problems = ld::applyContactModel(contactModel, "ligfoam-pack-bed --contact-model", p);
    for (const auto& item : demValues) {
        const auto eq = item.find('=');
        char* end = nullptr;
        const double v = eq == std::string::npos ? 0.0 : std::strtod(item.c_str() + eq + 1, &end);
        if (eq == std::string::npos || eq == 0 || end == item.c_str() + eq + 1 || *end != '\0') {
            problems.push_back(fmt::format("--dem '{}': expected KEY=NUMBER", item));
        } else {
            values.emplace_back(item.substr(0, eq), v);
        }
    }
    // Without a step given, the largest the pouring's contacts admit, to one digit (4e-6 s for
    // the paper's bed): the packing then depends on the bed, not on the case that asked for it.
    const bool stepGiven = std::any_of(values.begin(), values.end(), [](const auto& kv) { return kv.first == "timeStep"; });
    if (!stepGiven) values.emplace_back("timeStep", 1e-12);  // admissible for any bed; replaced below
    for (auto& problem : ld::applyDemParameters(values, "ligfoam-pack-bed --dem", p)) problems.push_back(problem);
    if (!stepGiven && problems.empty()) p.timeStep = ld::roundMaximumTimeStep(p);
    if (!problems.empty()) {
        if (rank == 0) {
            for (const auto& problem : problems) std::cerr << "ligfoam-pack-bed: " << problem << '\n';
        }
        MPI_Finalize();
        return 2;
    }
    // the bed's own friction applies once the cases read the restart; the wall's too
    p.frictionCoefficient = fillFriction;
    p.wallFrictionCoefficient = fillFriction;
    const std::filesystem::path restart = output / "packedBed.restart";
    const std::filesystem::path report = output / "packedBed.json";
    try {
        if (std::filesystem::exists(restart)) {
            throw ld::DemInputError(fmt::format("{} exists already; remove it to pack again", restart.string()));
        }
        if (fillHeight == 0.0) {
            // insert/pack places spheres at random without overlap: it stalls near a solids
            // fraction of 0.29 in the region it may use (the box inset by a radius). A quarter
            // leaves room: 0.165 m for the full bed, 0.184 m for a 0.01 m wide one.
            const double r = 0.5 * ld::largestDiameter(p);
            const double solids = ld::packedSolidsFraction(p, 1.0) * p.box.width * p.box.thickness;
            fillHeight = std::min(p.box.height - r,
                                  r + solids / (0.25 * (p.box.width - 2 * r) * (p.box.thickness - 2 * r)));
        }
        if (!(fillHeight > 0 && fillHeight <= p.box.height)) {
            throw ld::DemInputError(fmt::format("--fill-height = {}: must be in (0, {}] m", fillHeight, p.box.height));
        }
        std::filesystem::create_directories(output);
        const auto override = ld::youngsModulusOverride(p);
        if (override && rank == 0) std::cout << "ligfoam-pack-bed: " << ld::youngsModulusOverrideNote(p) << '\n';
        const auto wallStart = std::chrono::steady_clock::now();
        auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "ligfoam-pack-bed", output / "log.liggghts");
        for (const auto& c : ld::fillCommands(p, fillHeight)) dem->command(c);
        dem->run(1, true);
        const std::int64_t inserted = dem->globalParticleCount();
        if (inserted != p.particleCount) {
            throw ld::DemInputError(fmt::format(
                "only {} of {} particles fit in the fill region up to {} m; raise --fill-height",
                inserted, p.particleCount, fillHeight));
        }
        dem->setExpectedParticleCount(inserted);
        const auto chunk = static_cast<std::int64_t>(std::llround(chunkTime / p.timeStep));
        // The bulk band for alpha_s: away from the bottom wall's layering and the surface, in
        // proportion to the bed (0.01-0.04 m for the paper's 0.06 m bed at alpha_s 0.6).
        const double expectedHeight = ld::packedSolidsFraction(p, 1.0) / 0.6;
        const double bulkLower = expectedHeight / 6.0, bulkUpper = 2.0 * expectedHeight / 3.0;
        nlohmann::json history = nlohmann::json::array();
        ligfoam::coupling::ParticleBatch particles;
        ld::PackingReport packing{};
        bool settled = false;
        while (dem->simulatedTime() < maxTime) {
            dem->run(chunk, false);
            dem->readLocalParticles(particles);
            packing = ld::measurePacking(MPI_COMM_WORLD, particles, p, 1e-3, bulkLower, bulkUpper);
            history.push_back({{"time", dem->simulatedTime()}, {"maxSpeed", packing.maxSpeed},
                               {"meanSpeed", packing.meanSpeed}, {"bedHeight", packing.bedHeight}});
            if (rank == 0) {
                std::cout << fmt::format("t = {:.3f} s  max speed {:.3e} m/s  mean {:.3e} m/s  bed {:.4f} m\n",
                                         dem->simulatedTime(), packing.maxSpeed, packing.meanSpeed,
                                         packing.bedHeight) << std::flush;
            }
            if (packing.meanSpeed < settledSpeed) {
                settled = true;
                break;
            }
        }
        if (!settled) {
            throw std::runtime_error(fmt::format("not settled after {} s (mean speed {:.3e} m/s); raise --max-time",
                                                 maxTime, packing.meanSpeed));
        }
        dem->writeRestart(restart);
        const double wallSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        if (rank == 0) {
            nlohmann::json out = {
                {"particles", inserted}, {"fillHeight", fillHeight}, {"fillFriction", fillFriction},
                {"restitution", p.restitution}, {"timeStep", p.timeStep}, {"packingSeed", p.packingSeed},
                {"settledTime", dem->simulatedTime()},
                {"settledMeanSpeed", packing.meanSpeed}, {"settledMaxSpeed", packing.maxSpeed},
                {"bedHeight", packing.bedHeight}, {"bulkSolidsFraction", packing.bulkSolidsFraction},
                {"bulkRegion", {bulkLower, bulkUpper}}, {"highestParticleTop", packing.highestParticleTop},
                {"solidsFractionProfile", {{"slabHeight", packing.slabHeight}, {"values", packing.solidsFraction}}},
                {"history", history}, {"wallSeconds", wallSeconds},
                {"restart", restart.filename().string()},
                // what the bed is, so that a run from it can check it is the bed of its case
                {"particleDiameter_m", p.particleDiameter}, {"particleDensity_kg_per_m3", p.particleDensity},
                {"normalStiffness_N_per_m", p.normalStiffness}, {"tangentialStiffness_N_per_m", p.tangentialStiffness},
                {"contactModel", ld::contactModelName(p.contactModel)}, {"youngsModulus_Pa", p.youngsModulus},
                {"poissonRatio", p.poissonRatio},
                {"liggghtsOverride", override ? nlohmann::json(*override) : nlohmann::json(nullptr)},
                {"box_m", {p.box.width, p.box.height, p.box.thickness}}};
            if (!p.sizeClasses.empty()) {
                // the distribution asked for, what was inserted, and the composition by height
                nlohmann::json classes = nlohmann::json::array();
                const auto numbers = ld::numberFractions(p);
                for (std::size_t k = 0; k < p.sizeClasses.size(); ++k) {
                    classes.push_back({{"diameter_m", p.sizeClasses[k].diameter},
                                       {"massFraction", p.sizeClasses[k].massFraction},
                                       {"expectedNumberFraction", numbers[k]},
                                       {"particles", packing.classCounts[k]},
                                       {"solidsFractionProfile", packing.classSolidsFraction[k]}});
                }
                out["sizeClasses"] = classes;
            }
            std::ofstream(report) << out.dump(2) << '\n';
            std::cout << fmt::format("packed bed: height {:.4f} m, bulk alpha_s {:.4f}, {} particles, "
                                     "settled at t = {:.3f} s in {:.0f} s wall; {}\n",
                                     packing.bedHeight, packing.bulkSolidsFraction, inserted,
                                     dem->simulatedTime(), wallSeconds, restart.string());
        }
    } catch (const std::exception& e) {
        // Every failure above is reached by all ranks alike (input checks, collective counts).
        if (rank == 0) std::cerr << "ligfoam-pack-bed: " << e.what() << '\n';
        MPI_Finalize();
        return 1;
    }
    MPI_Finalize();
    return 0;
}
