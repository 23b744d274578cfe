// The command ligfoam-calibrate end to end: JSON, CSVs, the OpenFOAM include file, the figures.
#include "SyntheticBed.hpp"
#include "analysis/CalibrationOutput.hpp"
#include "analysis/Sha256.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

int run(const std::string& command) { return std::system(command.c_str()); }

TEST(LigfoamCalibrate, writesJsonCsvAndAnOpenFoamInclude) {
    ligfoam::analysis::testing::SyntheticBedSpec spec;
    spec.frames = 12;
    const fs::path dir = fs::path(LIGFOAM_TEST_OUTPUT_DIR) / "calibrate_cli";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string input = (dir / "snapshots.h5").string();
    ligfoam::analysis::testing::writeSyntheticBed(input, spec);
    const std::string out = (dir / "result").string();
    ASSERT_EQ(run(std::string(LIGFOAM_CALIBRATE_EXE) + " " + input + " -o " + out +
                  " --block-frames 2 --bootstrap 100 --min-bin-points 50 > " + (dir / "log.txt").string() + " 2>&1"),
              0)
        << slurp(dir / "log.txt");

    const auto json = nlohmann::json::parse(slurp(fs::path(out) / "calibration.json"));
    EXPECT_EQ(json["provenance"]["inputSha256"], ligfoam::analysis::sha256OfFile(input));
    EXPECT_EQ(json["options"]["minPointsPerBin"], 50);
    EXPECT_EQ(json["options"]["bootstrapBlockFrames"], 2);
    EXPECT_EQ(json["options"]["alphaRegion"], "two-wall-slabs");
    EXPECT_EQ(json["bins"].size(), 12u);
    EXPECT_EQ(json["frames"], 12);
    EXPECT_TRUE(json["bootstrap"]["done"]);
    EXPECT_NE(json["provenance"]["codeVersion"].get<std::string>().find("0.1.0"), std::string::npos);

    // The include file: only "key value;" entries A, B, Z (and // comments), values as in the JSON.
    const std::string include = slurp(fs::path(out) / "wallCalibration");
    std::istringstream lines(include);
    std::string line;
    std::map<std::string, double> entries;
    const std::regex entry(R"(^(\w+)\s+([-+0-9.eE]+);$)");
    for (std::smatch m; std::getline(lines, line);) {
        if (line.empty() || line.rfind("//", 0) == 0) continue;
        ASSERT_TRUE(std::regex_match(line, m, entry)) << "not a dictionary entry: '" << line << "'";
        entries[m[1]] = std::stod(m[2]);
    }
    ASSERT_EQ(entries.size(), 3u);
    EXPECT_DOUBLE_EQ(entries["A"], json["A"].get<double>());
    EXPECT_DOUBLE_EQ(entries["B"], json["B"].get<double>());
    EXPECT_DOUBLE_EQ(entries["Z"], 0.01);
    EXPECT_NE(include.find(json["provenance"]["inputSha256"].get<std::string>()), std::string::npos);

    EXPECT_EQ(slurp(fs::path(out) / "bins.csv").substr(0, 30), "lower,upper,mean_alpha,points,");
    EXPECT_NE(slurp(fs::path(out) / "scatter.csv").find("\n"), std::string::npos);

    // Figures 1-3 from the outputs (Agg backend, Debian's matplotlib).
    const std::string figures = (dir / "figures").string();
    ASSERT_EQ(run("/usr/bin/python3 " + std::string(LIGFOAM_SOURCE_DIR) + "/analysis/scripts/plot_calibration.py " +
                  out + " " + out + " --labels case1,again -o " + figures + " > " + (dir / "plot.txt").string() +
                  " 2>&1"),
              0)
        << slurp(dir / "plot.txt");
    for (const char* png : {"figure1_scatter.png", "figure2_hwZ.png", "figure3_AB.png"}) {
        EXPECT_GT(fs::file_size(fs::path(figures) / png), 10000u) << png;
    }
}

TEST(LigfoamCalibrate, exitsWithTheReaderMessageOnABadFile) {
    const fs::path dir = fs::path(LIGFOAM_TEST_OUTPUT_DIR) / "calibrate_cli_bad";
    fs::create_directories(dir);
    const std::string input = (dir / "empty.h5").string();
    std::ofstream(input) << "";
    const std::string log = (dir / "log.txt").string();
    EXPECT_NE(run(std::string(LIGFOAM_CALIBRATE_EXE) + " " + input + " -o " + (dir / "out").string() + " > " + log +
                  " 2>&1"),
              0);
    EXPECT_NE(slurp(log).find("ligfoam-calibrate: snapshot file '" + input + "': cannot be opened as an HDF5 file"),
              std::string::npos)
        << slurp(log);
}

}  // namespace
