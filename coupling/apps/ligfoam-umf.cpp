// ligfoam-umf: the minimum fluidization velocity of a drag law at a packing (coupling/
// MinimumFluidization.hpp), for the launcher's case files with U_mf = "computed": the coupled
// run's own laws, so the launcher restates no drag formula; --list-laws names them.
#include "coupling/DragLaw.hpp"
#include "coupling/MinimumFluidization.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <stdexcept>

namespace lc = ligfoam::coupling;

int main(int argc, char** argv) {
    CLI::App app{"ligfoam-umf: U_mf [m/s] of a drag law in a uniform fixed bed (prints one number)"};
    std::string law = "Beetstra";
    double phi = 0, d = 0, rhoS = 0, rhoG = 1.2, mu = 1.8e-5;
    app.add_option("--law", law, "drag law")->capture_default_str();
    app.add_option("--solids-fraction", phi, "the bed's solids fraction")->required();
    app.add_option("--diameter", d, "particle diameter [m]")->required();
    app.add_option("--particle-density", rhoS, "[kg/m^3]")->required();
    app.add_option("--gas-density", rhoG, "[kg/m^3]")->capture_default_str();
    app.add_option("--gas-viscosity", mu, "dynamic viscosity [Pa s]")->capture_default_str();
    // The launcher's case-file check asks for the laws here rather than keeping a list of its own.
    app.add_flag_callback(
        "--list-laws",
        [] {
            for (const auto& n : lc::dragLawNames()) std::cout << n << "\n";
            throw CLI::Success();
        },
        "print the drag laws, one a line, and exit");
    CLI11_PARSE(app, argc, argv);
    const auto drag = lc::makeDragLaw(law);
    if (!drag) {
        std::string names;
        for (const auto& n : lc::dragLawNames()) names += (names.empty() ? "" : ", ") + n;
        std::cerr << fmt::format("ligfoam-umf: --law {}: no such drag law (there are {})\n", law, names);
        return 1;
    }
    try {
        std::cout << fmt::format("{:.17g}\n", lc::minimumFluidizationVelocity(*drag, phi, d, rhoS, {rhoG, mu}));
    } catch (const std::invalid_argument& e) {
        std::cerr << "ligfoam-umf: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
