// ligfoam-dem-check: check DEM parameters given as key=value pairs (the keys of
// DemParameterTable) without starting LIGGGHTS; print every problem, or the derived contact
// numbers as JSON. Exit status 1 if there is any problem. Used by `ligfoam check`.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "coupling/CouplingSchedule.hpp"
#include "dem/DemParameterTable.hpp"
#include "dem/SnapshotWriter.hpp"

namespace ld = ligfoam::dem;

int main(int argc, char** argv) {
    std::string where = "command line";
    std::vector<std::pair<std::string, double>> values;
    std::vector<std::string> problems;
    double cfdTimeStep = 0.0, snapshotRate = 0.0;  // 0: not checked
    std::string contactModel = "hooke/stiffness";
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--where" && i + 1 < argc) {
            where = argv[++i];
            continue;
        }
        if ((arg == "--cfd-time-step" || arg == "--snapshot-rate") && i + 1 < argc) {
            char* end = nullptr;
            const double v = std::strtod(argv[i + 1], &end);
            if (end == argv[i + 1] || *end != '\0') {
                problems.push_back(fmt::format("{}: {} '{}': expected a number", where, arg, argv[i + 1]));
            } else {
                (arg == "--cfd-time-step" ? cfdTimeStep : snapshotRate) = v;
            }
            ++i;
            continue;
        }
        if (arg == "--list-contact-models") {   // for the launcher's case-file check
            for (const auto& name : ld::contactModelNames()) std::cout << name << '\n';
            return 0;
        }
        if (arg == "--help" || arg == "-h") {
            std::cout << "usage: ligfoam-dem-check [--where SOURCE] [--cfd-time-step DT] [--snapshot-rate HZ] "
                         "[contactModel=hooke/stiffness|hertz] key=value ...\n"
                         "       ligfoam-dem-check --list-contact-models\n"
                         "  --cfd-time-step: also check that the CFD step is a whole number of DEM steps\n"
                         "  --snapshot-rate: also check that the snapshot interval is a whole number of DEM steps\n"
                         "keys:\n";
            for (const auto& k : ld::demParameterKeys()) {
                std::cout << fmt::format("  {:22} [{}] {} (default {})\n", k.name, k.unit, k.description,
                                         k.get(ld::DemParameters{}));
            }
            return 0;
        }
        if (arg.rfind("contactModel=", 0) == 0) {
            contactModel = arg.substr(std::string("contactModel=").size());
            continue;
        }
        const auto eq = arg.find('=');
        char* end = nullptr;
        const double v = eq == std::string::npos ? 0.0 : std::strtod(arg.c_str() + eq + 1, &end);
        if (eq == std::string::npos || end == arg.c_str() + eq + 1 || *end != '\0') {
            problems.push_back(fmt::format("{}: '{}': expected key=number", where, arg));
            continue;
        }
        values.emplace_back(arg.substr(0, eq), v);
    }
    ld::DemParameters p;
    for (auto& msg : ld::applyContactModel(contactModel, where, p)) problems.push_back(std::move(msg));
    for (auto& msg : ld::applyDemParameters(values, where, p)) problems.push_back(std::move(msg));
    // The schedule checks of the coupled run, with the same functions the solver uses.
    if (cfdTimeStep != 0.0) {
        try {
            ligfoam::coupling::makeCouplingSchedule(cfdTimeStep, p.timeStep);
        } catch (const std::invalid_argument& e) {
            problems.push_back(fmt::format("{}: {}", where, e.what()));
        }
    }
    if (snapshotRate != 0.0) {
        try {
            ld::stepsBetweenSnapshots(snapshotRate, p.timeStep);
        } catch (const std::invalid_argument& e) {
            problems.push_back(fmt::format("{}: {}", where, e.what()));
        }
    }
    if (!problems.empty()) {
        for (const auto& msg : problems) std::cerr << msg << '\n';
        return 1;
    }
    const ld::ContactCoefficients c = ld::contactCoefficients(p);
    nlohmann::json out{{"collisionTimeParticle", c.collisionTimeParticle}, {"collisionTimeWall", c.collisionTimeWall},
                       {"maximumTimeStep", ld::maximumTimeStep(p)}, {"timeStep", p.timeStep},
                       {"normalDampingParticle", c.normalDampingParticle}, {"normalDampingWall", c.normalDampingWall}};
    const auto override = ld::youngsModulusOverride(p);
    out["liggghtsOverride"] = override ? nlohmann::json(*override) : nlohmann::json(nullptr);
    out["notes"] = override ? nlohmann::json::array({ld::youngsModulusOverrideNote(p)}) : nlohmann::json::array();
    std::cout << out.dump(2) << '\n';
    return 0;
}
