// ligfoam-calibrate: HDF5 particle snapshots -> A, B of h_w Z = A ln alpha_s + B (docs/physics.md §3),
// with a JSON result, CSVs, an OpenFOAM include file and the data for figures 1-3.
#include "analysis/CalibrateSnapshots.hpp"
#include "analysis/CalibrationError.hpp"
#include "analysis/CalibrationOutput.hpp"
#include "analysis/Sha256.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

using namespace ligfoam::analysis;

int main(int argc, char** argv) {
    CLI::App app{"ligfoam-calibrate: fit h_w Z = A ln(alpha_s) + B to DEM particle snapshots"};
    std::string input, outputDir = ".", alphaRegion{toString(WallAlphaRegion::twoWallSlabs)},
        estimator{toString(SlipEstimator::noiseCorrected)};
    CalibrationOptions o;
    FrameRange range;
    app.add_option("input", input, "HDF5 particle snapshot file (ligfoam-particles schema)")->required();
    app.add_option("-o,--output-dir", outputDir, "folder for calibration.json, *.csv and wallCalibration")
        ->capture_default_str();
    app.add_option("--cell-size", o.nominalCellSize, "nominal x-y cell size [m]; n = round(W / size)")->capture_default_str();
    app.add_option("--slabs", o.slabCount, "virtual slabs across the thickness")->capture_default_str();
    app.add_option("--alpha-region", alphaRegion, "alpha_s of a wall face: two-wall-slabs | wall-slab")->capture_default_str();
    app.add_option("--estimator", estimator,
                   "per-bin h_w: noise-corrected (the particles' velocity noise taken off) | paper (the paper's OLS)")
        ->capture_default_str();
    app.add_option("--distributor-exclusion", o.distributorExclusion, "[m] above y = 0")->capture_default_str();
    app.add_option("--surface-exclusion", o.surfaceExclusion, "[m] below the local surface")->capture_default_str();
    app.add_option("--surface-alpha", o.surfaceSolidsFraction, "alpha_s that defines the surface cell")->capture_default_str();
    app.add_option("--min-particles", o.minParticlesPerSlab, "minimum particle centres in each wall slab")->capture_default_str();
    app.add_option("--bin-low", o.binLow, "lowest alpha_s bin edge")->capture_default_str();
    app.add_option("--bin-high", o.binHigh, "highest alpha_s bin edge")->capture_default_str();
    app.add_option("--bin-width", o.binWidth, "alpha_s bin width")->capture_default_str();
    app.add_option("--min-bin-points", o.minPointsPerBin, "bins with fewer points stay out of the fit")->capture_default_str();
    app.add_option("--block-frames", o.bootstrapBlockFrames, "bootstrap block length [frames]")->capture_default_str();
    app.add_option("--bootstrap", o.bootstrapResamples, "bootstrap resamples (0: off)")->capture_default_str();
    app.add_option("--batch-frames", o.batchFrames, "batch-means batch length [frames] (0: off)")->capture_default_str();
    app.add_option("--confidence", o.confidenceLevel, "confidence level of the bootstrap and batch means")->capture_default_str();
    app.add_option("--seed", o.bootstrapSeed, "bootstrap and subsample seed")->capture_default_str();
    app.add_option("--specularity", o.specularity, "Johnson & Jackson specularity")->capture_default_str();
    app.add_option("--restitution", o.restitution, "e for the JJ curve (the case's)")->capture_default_str();
    app.add_option("--alpha-max", o.alphaMax, "kineticTheory alphaMax")->capture_default_str();
    app.add_option("--alpha-min-friction", o.alphaMinFriction, "kineticTheory alphaMinFriction")->capture_default_str();
    app.add_flag("--gidaspow-sinclair-jackson", o.gidaspowSinclairJackson,
                 "JJ curve with Gidaspow viscosity and SinclairJackson g0 (default: Syamlal and "
                 "CarnahanStarling, the closures of cases/tfm)");
    app.add_option("--particle-diameter", o.particleDiameter, "d_p for the JJ curve [m]")->capture_default_str();
    app.add_option("--scatter-points", o.scatterPoints, "scatter subsample size in scatter.csv")->capture_default_str();
    app.add_option("--first-frame", range.first, "first frame index")->capture_default_str();
    app.add_option("--last-frame", range.last, "last frame index (-1: last)")->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    try {
        o.alphaRegion = parseWallAlphaRegion(alphaRegion, "--alpha-region");
        o.estimator = parseSlipEstimator(estimator, "--estimator");
        std::filesystem::create_directories(outputDir);
        const SnapshotReader reader(input);
        const CalibrationResult result = calibrateSnapshots(reader, o, range);
        Provenance p;
        p.inputPath = std::filesystem::absolute(input).string();
        p.inputSha256 = sha256OfFile(input);
        p.caseJson = reader.caseJson();
        p.codeVersion = LIGFOAM_CODE_VERSION;
        for (int i = 0; i < argc; ++i) p.commandLine += (i ? " " : "") + std::string(argv[i]);
        const auto path = [&](const char* name) { return (std::filesystem::path(outputDir) / name).string(); };
        writeJson(path("calibration.json"), resultToJson(result, p));
        writeBinsCsv(path("bins.csv"), result);
        writeScatterCsv(path("scatter.csv"), result);
        writeJohnsonJacksonCsv(path("johnsonJackson.csv"), result);
        writeText(path("wallCalibration"), openFoamInclude(result, p));
        for (const std::string& w : result.warnings) std::cerr << "warning: " << w << '\n';
        const BatchMeansResult& m = result.batchMeans;
        if (m.done) {
            std::cout << fmt::format("batch means of {} batches of {} frames: A in [{:.4g}, {:.4g}], B in [{:.4g}, {:.4g}] "
                                     "({} %)\n",
                                     m.batches.size(), m.batchFrames, m.lowerA, m.upperA, m.lowerB, m.upperB,
                                     100.0 * o.confidenceLevel);
        }
        const BootstrapResult& b = result.bootstrap;
        const std::string interval =
            b.done ? fmt::format(" [{:.3g}, {:.3g}]", b.lowerZeroCrossing, b.upperZeroCrossing) : std::string();
        std::cout << fmt::format("A = {:.5g} +- {:.2g}, B = {:.5g} +- {:.2g}, alpha_0 = exp(-B/A) = {:.4g}{} ({} frames, "
                                 "{} bins, {} estimator); wrote {}\n",
                                 result.fit.A, result.fit.standardErrorA, result.fit.B, result.fit.standardErrorB,
                                 zeroCrossing(result.fit.A, result.fit.B), interval, result.frames, result.fit.bins,
                                 toString(o.estimator), outputDir);
    } catch (const CalibrationError& e) {
        std::cerr << "ligfoam-calibrate: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
