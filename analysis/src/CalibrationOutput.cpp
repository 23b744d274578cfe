#include "analysis/CalibrationOutput.hpp"

#include "analysis/CalibrationError.hpp"

#include <fmt/format.h>

#include <fstream>

namespace ligfoam::analysis {

namespace {

std::ofstream openOut(const std::string& path) {
    std::ofstream out(path);
    if (!out) throw CalibrationError(fmt::format("cannot write '{}' (does the folder exist?)", path));
    out.precision(17);
    return out;
}

const char* wallName(Wall w) { return w == Wall::front ? "front" : "rear"; }

}  // namespace

nlohmann::json optionsToJson(const CalibrationOptions& o) {
    return {
        {"cellSize_m", o.nominalCellSize},
        {"slabs", o.slabCount},
        {"alphaRegion", std::string(toString(o.alphaRegion))},
        {"estimator", std::string(toString(o.estimator))},
        {"distributorExclusion_m", o.distributorExclusion},
        {"surfaceExclusion_m", o.surfaceExclusion},
        {"surfaceSolidsFraction", o.surfaceSolidsFraction},
        {"minParticlesPerSlab", o.minParticlesPerSlab},
        {"binLow", o.binLow},
        {"binHigh", o.binHigh},
        {"binWidth", o.binWidth},
        {"minPointsPerBin", o.minPointsPerBin},
        {"bootstrapBlockFrames", o.bootstrapBlockFrames},
        {"bootstrapResamples", o.bootstrapResamples},
        {"batchFrames", o.batchFrames},
        {"confidenceLevel", o.confidenceLevel},
        {"bootstrapSeed", o.bootstrapSeed},
        {"specularity", o.specularity},
        {"restitution", o.restitution},
        {"alphaMax", o.alphaMax},
        {"alphaMinFriction", o.alphaMinFriction},
        {"kineticTheoryClosures", o.gidaspowSinclairJackson ? "Gidaspow viscosity, SinclairJackson g0"
                                                            : "Syamlal viscosity, CarnahanStarling g0"},
        {"particleDiameter_m", o.particleDiameter},
        {"scatterPoints", o.scatterPoints},
    };
}

namespace {

nlohmann::json paperBinsJson(const std::vector<BinSummary>& bins) {
    nlohmann::json out = nlohmann::json::array();
    for (const BinSummary& b : bins) {
        out.push_back({{"lower", b.lower}, {"upper", b.upper}, {"meanAlpha", b.meanAlpha}, {"points", b.points},
                       {"hwZ", b.normalizedSlip}, {"hwZStandardError", b.standardError},
                       {"intercept_per_s", b.interceptPerZ}, {"rSquared", b.rSquared}, {"usedInFit", b.usedInFit}});
    }
    return out;
}

nlohmann::json noiseCorrectedBinsJson(const std::vector<BinSummary>& bins, double t) {
    nlohmann::json out = nlohmann::json::array();
    for (const BinSummary& b : bins) {
        out.push_back({{"lower", b.lower}, {"upper", b.upper}, {"meanAlpha", b.meanAlpha}, {"points", b.points},
                       {"hwZ", b.normalizedSlip}, {"hwZStandardError", b.standardError},
                       {"hwZInterval", {b.normalizedSlip - t * b.standardError, b.normalizedSlip + t * b.standardError}},
                       {"intercept_per_s", b.interceptPerZ}, {"signalShare", b.rSquared}, {"usedInFit", b.usedInFit}});
    }
    return out;
}

nlohmann::json noiseJson(const CalibrationResult& r) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t k = 0; k < r.noise.size(); ++k) {
        const BinNoise& n = r.noise[k];
        const BinSummary& paper = r.paperBins[k];
        nlohmann::json bin = {{"lower", paper.lower}, {"upper", paper.upper},
                              {"wallSlabVelocitySD_m_per_s", n.wallVelocitySD < 0.0 ? nlohmann::json() : nlohmann::json(n.wallVelocitySD)},
                              {"innerSlabVelocitySD_m_per_s", n.innerVelocitySD < 0.0 ? nlohmann::json() : nlohmann::json(n.innerVelocitySD)},
                              {"wallSlabCountShare", n.wallCountShare}, {"innerSlabCountShare", n.innerCountShare},
                              {"signalShare", n.signalShare}};
        if (n.paperBiasKnown) {
            bin["paperNoiseBias"] = n.paperNoiseBias;
            bin["paperNoiseBiasShare"] = paper.normalizedSlip != 0.0 ? n.paperNoiseBias / paper.normalizedSlip : 0.0;
        } else {
            bin["paperNoiseBias"] = nullptr;
        }
        out.push_back(bin);
    }
    return out;
}

}  // namespace

nlohmann::json resultToJson(const CalibrationResult& r, const Provenance& p) {
    const bool paper = r.options.estimator == SlipEstimator::paper;
    const nlohmann::json bins = paper ? paperBinsJson(r.bins) : noiseCorrectedBinsJson(r.bins, r.binIntervalT);
    nlohmann::json bootstrap = {{"done", r.bootstrap.done}, {"blockFrames", r.bootstrap.blockFrames},
                                {"resamples", r.bootstrap.resamples}, {"discarded", r.bootstrap.discarded},
                                {"note", r.bootstrap.note}};
    if (r.bootstrap.done) {
        bootstrap["A"] = {r.bootstrap.lowerA, r.bootstrap.upperA};
        bootstrap["B"] = {r.bootstrap.lowerB, r.bootstrap.upperB};
        bootstrap["standardErrorA"] = r.bootstrap.standardErrorA;
        bootstrap["standardErrorB"] = r.bootstrap.standardErrorB;
        bootstrap["zeroCrossingAlpha"] = {r.bootstrap.lowerZeroCrossing, r.bootstrap.upperZeroCrossing};
    }
    nlohmann::json sweep = nlohmann::json::array();
    for (const BlockLengthSpread& s : r.blockSweep) {
        sweep.push_back({{"blockFrames", s.blockFrames}, {"resamples", s.resamples},
                         {"standardErrorA", s.standardErrorA}, {"standardErrorB", s.standardErrorB}});
    }
    bootstrap["blockLengthSweep"] = sweep;
    const BatchMeansResult& m = r.batchMeans;
    nlohmann::json batchMeans = {{"done", m.done}, {"batchFrames", m.batchFrames}, {"note", m.note}};
    if (m.done) {
        nlohmann::json batches = nlohmann::json::array();
        for (const BatchFit& b : m.batches) {
            batches.push_back({{"firstFrame", b.firstFrame}, {"frames", b.frames}, {"A", b.A}, {"B", b.B},
                               {"zeroCrossingAlpha", zeroCrossing(b.A, b.B)}});
        }
        batchMeans["batches"] = batches;
        batchMeans["meanA"] = m.meanA;
        batchMeans["meanB"] = m.meanB;
        batchMeans["standardErrorA"] = m.standardErrorA;
        batchMeans["standardErrorB"] = m.standardErrorB;
        batchMeans["A"] = {m.lowerA, m.upperA};
        batchMeans["B"] = {m.lowerB, m.upperB};
        batchMeans["degreesOfFreedom"] = m.degreesOfFreedom;
    }
    nlohmann::json caseJson = nlohmann::json::parse(p.caseJson, nullptr, false);
    if (caseJson.is_discarded()) caseJson = p.caseJson;
    const ExclusionCounts& e = r.exclusions;
    return {
        {"law", "h_w Z = A ln(alpha_s) + B"},
        {"A", r.fit.A},
        {"B", r.fit.B},
        {"Z_m", r.grid.bed.thickness},
        {"standardErrorA", r.fit.standardErrorA},
        {"standardErrorB", r.fit.standardErrorB},
        {"covarianceAB", r.fit.covarianceAB},
        {"zeroCrossingAlpha", zeroCrossing(r.fit.A, r.fit.B)},
        {"chiSquared", r.fit.chiSquared},
        {"degreesOfFreedom", r.fit.degreesOfFreedom},
        {"binsInFit", r.fit.bins},
        {"bootstrap", bootstrap},
        {"batchMeans", batchMeans},
        {"bins", bins},
        {"estimator", std::string(toString(r.options.estimator))},
        {"binsByEstimator", {{std::string(toString(SlipEstimator::paper)), paperBinsJson(r.paperBins)},
                             {std::string(toString(SlipEstimator::noiseCorrected)),
                              noiseCorrectedBinsJson(r.noiseCorrectedBins, r.binIntervalT)}}},
        {"binIntervalT", r.binIntervalT},
        {"noise", noiseJson(r)},
        {"frames", r.frames},
        {"grid", {{"nx", r.grid.nx}, {"ny", r.grid.ny}, {"slabs", r.grid.slabs}, {"dx_m", r.grid.dx},
                  {"dy_m", r.grid.dy}, {"dz_m", r.grid.dz},
                  {"bedSize_m", {r.grid.bed.width, r.grid.bed.height, r.grid.bed.thickness}}}},
        {"wallFaces", {{"accepted", e.accepted}, {"outsideBins", r.samplesOutsideBins},
                       {"excludedDistributor", e.distributor}, {"excludedSurface", e.surface},
                       {"excludedEmptyColumn", e.emptyColumn}, {"excludedFewParticles", e.fewParticles},
                       {"particlesOutsideBed", e.particlesOutside}}},
        {"options", optionsToJson(r.options)},
        {"warnings", r.warnings},
        {"provenance", {{"input", p.inputPath}, {"inputSha256", p.inputSha256}, {"case", caseJson},
                        {"codeVersion", p.codeVersion}, {"commandLine", p.commandLine}}},
    };
}

void writeJson(const std::string& path, const nlohmann::json& json) { openOut(path) << json.dump(2) << '\n'; }

void writeBinsCsv(const std::string& path, const CalibrationResult& r) {
    auto out = openOut(path);
    out << (r.options.estimator == SlipEstimator::paper
                ? "lower,upper,mean_alpha,points,hwZ,hwZ_se,intercept_per_s,r_squared,used_in_fit\n"
                : "lower,upper,mean_alpha,points,hwZ,hwZ_se,intercept_per_s,signal_share,used_in_fit\n");
    for (const BinSummary& b : r.bins) {
        out << b.lower << ',' << b.upper << ',' << b.meanAlpha << ',' << b.points << ',' << b.normalizedSlip << ','
            << b.standardError << ',' << b.interceptPerZ << ',' << b.rSquared << ',' << (b.usedInFit ? 1 : 0) << '\n';
    }
}

void writeScatterCsv(const std::string& path, const CalibrationResult& r) {
    auto out = openOut(path);
    out << "alpha,v_wall_m_per_s,dvdn_per_s,bin,frame,wall\n";
    for (const ScatterPoint& s : r.scatter) {
        out << s.solidsFraction << ',' << s.wallVelocity << ',' << s.wallGradient << ',' << s.bin << ',' << s.frame
            << ',' << wallName(s.wall) << '\n';
    }
}

void writeJohnsonJacksonCsv(const std::string& path, const CalibrationResult& r) {
    auto out = openOut(path);
    out << "alpha,hJJ_Z\n";
    for (const auto& [a, h] : r.johnsonJackson) out << a << ',' << h << '\n';
}

std::string openFoamInclude(const CalibrationResult& r, const Provenance& p) {
    std::string bootstrap = r.bootstrap.done ? fmt::format("A in [{:.6g}, {:.6g}], B in [{:.6g}, {:.6g}] ({} % block "
                                                           "bootstrap, {} resamples of {}-frame blocks)",
                                                           r.bootstrap.lowerA, r.bootstrap.upperA, r.bootstrap.lowerB,
                                                           r.bootstrap.upperB, 100.0 * r.options.confidenceLevel,
                                                           r.bootstrap.resamples, r.bootstrap.blockFrames)
                                             : std::string(r.bootstrap.note);
    return fmt::format(
        "// ligfoam wall calibration: h_w Z = A ln(alpha_s) + B on the front and rear walls.\n"
        "// Written by ligfoam-calibrate {}; #include it inside a calibratedParticleSlip patch dictionary.\n"
        "// input:   {}\n"
        "// sha256:  {}\n"
        "// frames:  {}, wall faces in bins: {}, bins in fit: {}\n"
        "// errors:  A +- {:.6g}, B +- {:.6g} (1 sigma from the bin errors); chi2/dof = {:.4g}\n"
        "// interval: {}\n"
        "\n"
        "A               {:.17g};\n"
        "B               {:.17g};\n"
        "Z               {:.17g};\n",
        p.codeVersion, p.inputPath, p.inputSha256, r.frames, r.exclusions.accepted - r.samplesOutsideBins, r.fit.bins,
        r.fit.standardErrorA, r.fit.standardErrorB,
        r.fit.degreesOfFreedom > 0 ? r.fit.chiSquared / r.fit.degreesOfFreedom : 0.0, bootstrap, r.fit.A, r.fit.B,
        r.grid.bed.thickness);
}

void writeText(const std::string& path, const std::string& text) { openOut(path) << text; }

}  // namespace ligfoam::analysis
