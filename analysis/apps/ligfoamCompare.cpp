// ligfoam-compare: DEM particle snapshots and TFM field snapshots -> the metrics of docs/physics.md §5
// (figures 4-6): compare.json, CSVs, fig4/5/6 PNGs (scripts/plot_compare.py) and report.md.
#include "analysis/CompareAnalysis.hpp"
#include "analysis/CompareError.hpp"
#include "analysis/CompareOutput.hpp"
#include "analysis/CalibrationError.hpp"
#include "analysis/FieldSnapshotReader.hpp"
#include "analysis/SnapshotReader.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

using namespace ligfoam::analysis;

namespace {

void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path);
    if (!out || !(out << text)) throw CompareError(fmt::format("cannot write '{}'", path.string()));
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"ligfoam-compare: DEM and TFM solids hold-up, velocity profiles, convection cells and bubbles"};
    std::string dem, tfmNew, tfmJJ, outputDir = ".";
    std::vector<double> fieldWindow, bubbleWindow, demWindow, tfmWindow;
    bool noFigures = false;
    CompareOptions o;
    app.add_option("--dem", dem, "DEM particle snapshots (ligfoam-particles HDF5)");
    app.add_option("--tfm-new", tfmNew, "TFM field snapshots, new BC (ligfoam-fields HDF5)");
    app.add_option("--tfm-jj", tfmJJ, "TFM field snapshots, Johnson & Jackson BC");
    app.add_option("-o,--output-dir", outputDir, "folder for compare.json, *.csv, fig*.png, report.md")->capture_default_str();
    app.add_option("--field-window", fieldWindow, "START END [s] of the alpha_s/velocity averages (default: all frames)")
        ->expected(2);
    app.add_option("--bubble-window", bubbleWindow, "START END [s] of the bubble statistics (default: all frames)")
        ->expected(2);
    // The DEM and the TFM reruns start up over different times (e.g. 1 s and 5 s): one window
    // per kind of source, for both the averages and the bubbles, overriding the two above.
    app.add_option("--dem-window", demWindow, "START END [s] of the DEM's averages and bubbles (overrides both windows)")
        ->expected(2);
    app.add_option("--tfm-window", tfmWindow, "START END [s] of the TFM runs' averages and bubbles (overrides both windows)")
        ->expected(2);
    app.add_option("--cell-size", o.nominalCellSize, "DEM binning cell [m]; n = round(W / size)")->capture_default_str();
    app.add_option("--profile-height", o.profileHeight, "height of the velocity profile [m]")->capture_default_str();
    app.add_option("--sign-dead-band", o.signDeadBand, "|V_y| [m/s] that does not count as a sign")->capture_default_str();
    app.add_option("--surface-holdup", o.surfaceHoldUp, "hold-up that defines the bed surface")->capture_default_str();
    app.add_option("--bubble-threshold", o.bubbles.threshold, "alpha_s below this is bubble")->capture_default_str();
    app.add_option("--connectivity", o.bubbles.connectivity, "4 or 8")->capture_default_str();
    app.add_option("--min-bubble-cells", o.bubbles.minCells, "smallest counted bubble [cells]")->capture_default_str();
    app.add_option("--max-bubble-speed", o.tracking.maxSpeed, "tracking reach [m/s]")->capture_default_str();
    app.add_option("--max-area-ratio", o.tracking.maxAreaRatio, "largest area ratio of a tracked pair")->capture_default_str();
    app.add_option("--max-frame-gap", o.maxFrameGap, "frames further apart [s] are not tracked")->capture_default_str();
    app.add_option("--height-bin", o.heightBinWidth, "bin of D_b versus height [m]")->capture_default_str();
    app.add_option("--diameter-bin", o.diameterBinWidth, "bin of rise velocity versus D_b [m]")->capture_default_str();
    app.add_option("--diameter-max", o.diameterBinMax, "last diameter bin edge [m]")->capture_default_str();
    app.add_flag("--no-figures", noFigures, "skip the PNG figures");
    CLI11_PARSE(app, argc, argv);

    try {
        if (dem.empty() && tfmNew.empty() && tfmJJ.empty()) {
            throw CompareError("no source: give at least one of --dem, --tfm-new, --tfm-jj");
        }
        if (fieldWindow.size() == 2) o.fieldWindow = TimeWindow{fieldWindow[0], fieldWindow[1]};
        if (bubbleWindow.size() == 2) o.bubbleWindow = TimeWindow{bubbleWindow[0], bubbleWindow[1]};
        o.validate();
        const auto withWindow = [&o](const std::vector<double>& w, const char* flag) {
            CompareOptions s = o;
            if (w.size() == 2) {
                if (!(w[1] >= w[0])) {
                    throw CompareError(fmt::format("{} {} {}: the end must be >= the start", flag, w[0], w[1]));
                }
                s.fieldWindow = s.bubbleWindow = TimeWindow{w[0], w[1]};
            }
            return s;
        };
        const CompareOptions demOptions = withWindow(demWindow, "--dem-window");
        const CompareOptions tfmOptions = withWindow(tfmWindow, "--tfm-window");
        const std::filesystem::path out(outputDir);
        std::filesystem::create_directories(out);
        std::vector<SourceMetrics> sources;
        if (!dem.empty()) {
            sources.push_back(analyseDem(SnapshotReader(dem), demOptions));
            sources.back().label = "DEM";
        }
        if (!tfmNew.empty()) {
            sources.push_back(analyseTfm(FieldSnapshotReader(tfmNew), tfmOptions));
            sources.back().label = "TFM new BC";
        }
        if (!tfmJJ.empty()) {
            sources.push_back(analyseTfm(FieldSnapshotReader(tfmJJ), tfmOptions));
            sources.back().label = "TFM JJ";
        }
        CompareProvenance p;
        p.codeVersion = LIGFOAM_CODE_VERSION;
        for (int i = 0; i < argc; ++i) p.commandLine += (i ? " " : "") + std::string(argv[i]);
        const nlohmann::json result = compareJson(sources, o, p);
        writeText(out / "compare.json", result.dump(1) + "\n");
        writeCompareCsv(sources, out.string());
        std::vector<std::string> figures;
        if (!noFigures) {
            const std::string command = fmt::format("'{}' '{}' '{}'", LIGFOAM_PYTHON, LIGFOAM_PLOT_COMPARE,
                                                    (out / "compare.json").string());
            if (std::system(command.c_str()) != 0) {
                throw CompareError(fmt::format("figure script failed: {}", command));
            }
            figures = {"fig4_alpha_map.png", "fig5_holdup_velocity.png", "fig6_bubbles.png"};
        }
        writeText(out / "report.md", compareReport(result, figures));
        for (const SourceMetrics& m : sources) {
            std::cout << fmt::format("{}: {} field frames, hold-up surface {:.4f} m, {} convection cells at y = {:.4f} m, "
                                     "{} bubbles (mean D_b {:.4f} m), {} tracks\n",
                                     m.label, m.fieldFrames, m.surfaceHeight, m.convectionCells, m.profileHeight,
                                     m.bubbleCount, m.meanDiameter, m.trackCount);
        }
        std::cout << "wrote " << (out / "report.md").string() << "\n";
    } catch (const CompareError& e) {
        std::cerr << "ligfoam-compare: " << e.what() << "\n";
        return 1;
    } catch (const CalibrationError& e) {   // the particle snapshot reader's errors
        std::cerr << "ligfoam-compare: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
