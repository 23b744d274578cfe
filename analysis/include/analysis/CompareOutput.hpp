#pragma once
// Writers of the comparison results: compare.json (every metric, options, provenance), CSVs
// (hold-up, velocity profile, maps, bubble statistics) and report.md (differences in numbers,
// with the figures made by scripts/plot_compare.py from compare.json).
#include "analysis/CompareAnalysis.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ligfoam::analysis {

struct CompareProvenance {
    std::string codeVersion;
    std::string commandLine;
};

nlohmann::json sourceJson(const SourceMetrics& m);
// The inverse of sourceJson (NaN written as null reads back as NaN); CompareError names the
// source and the missing or mistyped key, or the array whose size does not fit its grid.
SourceMetrics sourceFromJson(const nlohmann::json& source);

// sources[0] is the reference when its label is "DEM".
nlohmann::json compareJson(const std::vector<SourceMetrics>& sources, const CompareOptions& options,
                           const CompareProvenance& provenance);

// holdup.csv, velocity_profile.csv, map_<slug>.csv, bubble_diameter_height.csv,
// bubble_velocity_diameter.csv into `directory`.
void writeCompareCsv(const std::vector<SourceMetrics>& sources, const std::string& directory);

// What a reader must know before trusting the numbers, one sentence each: a velocity profile at
// or above a source's bed surface lies in the freeboard (no convection cells to count there).
std::vector<std::string> compareWarnings(const std::vector<SourceMetrics>& sources);

// report.md from the JSON of compareJson(); `figures` lists the PNG names present.
std::string compareReport(const nlohmann::json& result, const std::vector<std::string>& figures);

std::string slug(const std::string& label);   // "TFM new BC" -> "tfm_new_bc"

}  // namespace ligfoam::analysis
