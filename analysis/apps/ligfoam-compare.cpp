// ligfoam-compare: DEM particle snapshots and TFM field snapshots -> the metrics of docs/physics.md §5
// (figures 4-6): compare.json, CSVs, fig4/5/6 PNGs (scripts/plot_compare.py) and report.md.
#include "analysis/CompareAnalysis.hpp"
#include "analysis/CompareError.hpp"
#include "analysis/CompareOutput.hpp"
#include "analysis/CompareSums.hpp"
#include "analysis/CalibrationError.hpp"
#include "analysis/FieldSnapshotReader.hpp"
#include "analysis/SnapshotReader.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <utility>

using namespace ligfoam::analysis;

namespace {

void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path);
    if (!out || !(out << text)) throw CompareError(fmt::format("cannot write '{}'", path.string()));
}

// The options that decide a source's metrics: all but the two windows, which each source states.
nlohmann::json analysisOptions(nlohmann::json options) {
    options.erase("fieldWindow");
    options.erase("bubbleWindow");
    return options;
}

// "key theirs (here mine), ..." for each option that differs
std::string optionDifferences(const nlohmann::json& theirs, const nlohmann::json& mine) {
    std::string differ;
    for (const auto& [key, value] : mine.items()) {
        if (!theirs.contains(key) || theirs[key] != value) {
            differ += fmt::format("{}{} {} (here {})", differ.empty() ? "" : ", ", key,
                                  theirs.contains(key) ? theirs[key].dump() : "missing", value.dump());
        }
    }
    return differ;
}

// --reuse: the sources of an earlier compare.json, if it was analysed with these options.
std::vector<SourceMetrics> reusedSources(const std::string& path, const CompareOptions& options) {
    std::ifstream in(path);
    const nlohmann::json earlier = nlohmann::json::parse(in, nullptr, false);
    if (!in || earlier.is_discarded() || !earlier.contains("sources") || !earlier.contains("options")) {
        throw CompareError(fmt::format("--reuse {}: not a compare.json of ligfoam-compare", path));
    }
    const nlohmann::json theirs = analysisOptions(earlier["options"]), mine = analysisOptions(options.toJson());
    if (theirs != mine) {
        throw CompareError(fmt::format("--reuse {}: its sources were analysed with other options ({}); give the "
                                       "same options, or analyse the source again", path,
                                       optionDifferences(theirs, mine)));
    }
    std::vector<SourceMetrics> sources;
    for (const auto& j : earlier["sources"]) sources.push_back(sourceFromJson(j));
    return sources;
}

// --sums: each source's sums in a sums.json of an earlier run of this tool.
std::vector<std::pair<std::string, SourceSums>> readSumsFile(const std::string& path) {
    std::ifstream in(path);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (!in || j.is_discarded() || !j.contains("sources") || !j["sources"].is_array()) {
        throw CompareError(fmt::format("--sums {}: not a sums.json of ligfoam-compare", path));
    }
    std::vector<std::pair<std::string, SourceSums>> sources;
    for (const auto& s : j["sources"]) {
        if (!s.contains("label") || !s.contains("sums")) {
            throw CompareError(fmt::format("--sums {}: a source without its label or sums", path));
        }
        sources.emplace_back(s["label"].get<std::string>(), sumsFromJson(s["sums"]));
    }
    return sources;
}

// --tfm LABEL=FILE arguments: (label, file), refused with the argument when malformed, labelled
// as a source of its own (DEM, TFM new BC, TFM JJ) or given twice.
std::vector<std::pair<std::string, std::string>> labelledSources(const std::vector<std::string>& arguments) {
    std::vector<std::pair<std::string, std::string>> sources;
    for (const std::string& a : arguments) {
        const auto eq = a.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == a.size()) {
            throw CompareError(fmt::format("--tfm '{}': expected LABEL=FILE, e.g. 'TFM LB=fieldSnapshots.h5'", a));
        }
        const std::string label = a.substr(0, eq);
        const bool taken = std::any_of(sources.begin(), sources.end(), [&](const auto& s) { return s.first == label; });
        if (label == "DEM" || label == "TFM new BC" || label == "TFM JJ" || taken) {
            throw CompareError(fmt::format("--tfm '{}': the label '{}' is {}", a, label,
                                           taken ? "given twice" : "another option's source (--dem, --tfm-new, --tfm-jj)"));
        }
        sources.emplace_back(label, a.substr(eq + 1));
    }
    return sources;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"ligfoam-compare: DEM and TFM solids hold-up, velocity profiles, convection cells and bubbles"};
    std::string dem, tfmNew, tfmJJ, outputDir = ".";
    std::vector<std::string> reuse, sumsFiles, tfmOthers;
    std::vector<double> fieldWindow, bubbleWindow, demWindow, tfmWindow;
    bool noFigures = false, sumsOnly = false;
    CompareOptions o;
    app.add_option("--dem", dem, "DEM particle snapshots (ligfoam-particles HDF5)");
    app.add_option("--tfm-new", tfmNew, "TFM field snapshots, new BC (ligfoam-fields HDF5)");
    app.add_option("--tfm-jj", tfmJJ, "TFM field snapshots, Johnson & Jackson BC");
    app.add_option("--tfm", tfmOthers,
                   "LABEL=FILE: TFM field snapshots of another wall condition, compared as source LABEL "
                   "(e.g. 'TFM LB=fieldSnapshots.h5'; repeatable)");
    app.add_option("--reuse", reuse,
                   "compare.json of an earlier comparison: each of its sources (DEM, TFM new BC, TFM JJ) not given "
                   "above joins this one as analysed then (same options required; windows as they were)");
    app.add_option("--sums", sumsFiles,
                   "sums.json of earlier parts of the same runs: each of its sources is merged with the same source "
                   "analysed here (or stands alone); parts meet at batch edges (docs/compare.md)");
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
    app.add_option("--track-min-frames", o.tracking.minFrames,
                   "frames a bubble's path needs for its rise velocity (the slope fitted over them)")->capture_default_str();
    app.add_option("--height-bin", o.heightBinWidth, "bin of D_b versus height [m]")->capture_default_str();
    app.add_option("--alpha-band", o.alphaBandHeight, "height band of the alpha_s distribution [m]")->capture_default_str();
    app.add_option("--diameter-bin", o.diameterBinWidth, "bin of rise velocity versus D_b [m]")->capture_default_str();
    app.add_option("--diameter-max", o.diameterBinMax, "last diameter bin edge [m]")->capture_default_str();
    app.add_option("--batch-length", o.batchLength,
                   "time batches of the intervals [s], on a lattice from t = 0")->capture_default_str();
    app.add_option("--confidence", o.confidence, "confidence level of every interval")->capture_default_str();
    app.add_flag("--no-figures", noFigures, "skip the PNG figures");
    app.add_flag("--sums-only", sumsOnly,
                 "write sums.json alone (a part of a run, to be merged later with --sums); a window may then hold no "
                 "frame of a source");
    CLI11_PARSE(app, argc, argv);

    try {
        if (dem.empty() && tfmNew.empty() && tfmJJ.empty() && tfmOthers.empty() && reuse.empty() &&
            sumsFiles.empty()) {
            throw CompareError("no source: give at least one of --dem, --tfm-new, --tfm-jj, --tfm, --sums, --reuse");
        }
        const std::vector<std::pair<std::string, std::string>> otherTfm = labelledSources(tfmOthers);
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
        std::vector<std::pair<std::string, SourceSums>> summed;   // (label, sums)
        const bool bothWindows = !sumsOnly;   // a part may lie before the bubble window, or hold no frame
        if (!dem.empty()) summed.emplace_back("DEM", sumDem(SnapshotReader(dem), demOptions, bothWindows));
        if (!tfmNew.empty()) summed.emplace_back("TFM new BC", sumTfm(FieldSnapshotReader(tfmNew), tfmOptions, bothWindows));
        if (!tfmJJ.empty()) summed.emplace_back("TFM JJ", sumTfm(FieldSnapshotReader(tfmJJ), tfmOptions, bothWindows));
        for (const auto& [label, path] : otherTfm) {
            summed.emplace_back(label, sumTfm(FieldSnapshotReader(path), tfmOptions, bothWindows));
        }
        const nlohmann::json mine = analysisOptions(o.toJson());
        for (const std::string& path : sumsFiles) {
            for (auto& [label, part] : readSumsFile(path)) {
                if (part.options != mine) {
                    throw CompareError(fmt::format("--sums {}: its {} was analysed with other options ({}); give the "
                                                   "same options (all but the windows)", path, label,
                                                   optionDifferences(part.options, mine)));
                }
                auto it = std::find_if(summed.begin(), summed.end(), [&](const auto& x) { return x.first == label; });
                const bool merged = it != summed.end();
                std::cout << fmt::format("{}: sums of {} ({} field frames, t = {:.2f} .. {:.2f} s) {}\n", label, path,
                                         part.mapFrames, part.fieldFirst, part.fieldLast,
                                         merged ? "merged with this source" : "read");
                if (merged) {
                    it->second = mergeSums(part, it->second);
                } else {
                    summed.emplace_back(label, std::move(part));
                }
            }
        }
        const auto rank = [](const std::string& label) {   // the DEM first: the others' reference
            return label == "DEM" ? 0 : label == "TFM new BC" ? 1 : label == "TFM JJ" ? 2 : 3;
        };
        std::stable_sort(summed.begin(), summed.end(),
                         [&rank](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
        nlohmann::json sumsOut = {{"tool", "ligfoam-compare"}, {"sources", nlohmann::json::array()}};
        std::vector<SourceMetrics> sources;
        for (const auto& [label, sums] : summed) {
            sumsOut["sources"].push_back({{"label", label}, {"sums", sumsJson(sums)}});
            if (sumsOnly) continue;   // a part may hold no frame of a window: its metrics come with the others'
            sources.push_back(metricsFromSums(sums, o));
            sources.back().label = label;
        }
        writeText(out / "sums.json", sumsOut.dump() + "\n");
        if (sumsOnly) {
            for (const auto& [label, sums] : summed) {
                std::cout << fmt::format("{}: {} field frames (t = {:.2f} .. {:.2f} s), {} batches\n", label,
                                         sums.mapFrames, sums.fieldFirst, sums.fieldLast, sums.batches.size());
            }
            std::cout << "wrote " << (out / "sums.json").string() << "\n";
            return 0;
        }
        for (const std::string& path : reuse) {
            for (SourceMetrics& m : reusedSources(path, o)) {
                const bool given = std::any_of(sources.begin(), sources.end(),
                                               [&m](const SourceMetrics& s) { return s.label == m.label; });
                if (!given) {
                    std::cout << fmt::format("{}: reused from {} ({} field frames, t = {:.2f} .. {:.2f} s)\n", m.label,
                                             path, m.fieldFrames, m.fieldFirst, m.fieldLast);
                    sources.push_back(std::move(m));
                }
            }
        }
        std::stable_sort(sources.begin(), sources.end(),
                         [&rank](const SourceMetrics& a, const SourceMetrics& b) { return rank(a.label) < rank(b.label); });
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
        for (const auto& w : result["warnings"]) std::cerr << "ligfoam-compare: warning: " << w.get<std::string>() << "\n";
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
