#pragma once
// Writers of a calibration result: JSON (A, B, errors, bins, options, provenance), CSVs of the
// bins, the scatter subsample and the Johnson & Jackson curve, and the OpenFOAM include file
// (keys A, B, Z; provenance in comments) that calibratedParticleSlip patches #include.
#include "analysis/Calibration.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace ligfoam::analysis {

struct Provenance {
    std::string inputPath;
    std::string inputSha256;
    std::string caseJson;      // the file's case attribute
    std::string codeVersion;   // ligfoam version and git commit
    std::string commandLine;
};

nlohmann::json optionsToJson(const CalibrationOptions& options);
nlohmann::json resultToJson(const CalibrationResult& result, const Provenance& provenance);

void writeJson(const std::string& path, const nlohmann::json& json);
void writeBinsCsv(const std::string& path, const CalibrationResult& result);
void writeScatterCsv(const std::string& path, const CalibrationResult& result);
void writeJohnsonJacksonCsv(const std::string& path, const CalibrationResult& result);
// An OpenFOAM dictionary fragment: "A <a>;", "B <b>;", "Z <z>;" and comments only.
std::string openFoamInclude(const CalibrationResult& result, const Provenance& provenance);
void writeText(const std::string& path, const std::string& text);

}  // namespace ligfoam::analysis
