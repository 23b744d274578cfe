// The field-snapshot reader on files written to the schema, its error messages, and the
// ligfoam-compare command end to end on synthetic DEM and TFM files.
#include "analysis/CompareError.hpp"
#include "analysis/FieldSnapshotReader.hpp"
#include "SnapshotTestWriter.hpp"
#include "coupling/FieldSnapshotSchema.hpp"
#include "coupling/Hdf5Attributes.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

using namespace ligfoam::analysis;
namespace schema = ligfoam::coupling::field_schema;

namespace {

const std::string outDir = std::string(LIGFOAM_TEST_OUTPUT_DIR) + "/compare";

void stringAttr(hid_t f, const char* name, const std::string& v) {
    ASSERT_TRUE(ligfoam::coupling::hdf5::writeStringAttribute(f, name, v)) << name;
}

template <typename T>
void arrayAttr(hid_t f, const char* name, hid_t type, const std::vector<T>& v) {
    ASSERT_TRUE(ligfoam::coupling::hdf5::writeNumberAttribute(f, name, type, type, v.data(), v.size())) << name;
}

void dataset(hid_t f, const char* name, hid_t type, const std::vector<hsize_t>& dims, const void* data) {
    hid_t s = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t d = H5Dcreate2(f, name, type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(d);
    H5Sclose(s);
}

// A field file of F frames on nx x ny x nz; alpha(f, k) from `alphaOf`, U = (0, V_y, 0).
template <typename AlphaOf, typename VyOf>
void writeFieldFile(const std::string& path, int nx, int ny, int nz, const std::vector<double>& times, AlphaOf alphaOf,
                    VyOf vyOf, const std::string& schemaName = schema::schemaName) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    stringAttr(f, schema::attrSchema, schemaName);
    arrayAttr<std::int64_t>(f, schema::attrVersion, H5T_NATIVE_INT64, {schema::version});
    stringAttr(f, schema::attrUnits, schema::unitsJson);
    stringAttr(f, schema::attrCase, R"({"variant":"test"})");
    arrayAttr<double>(f, schema::attrBedSize, H5T_NATIVE_DOUBLE, {0.15, 0.2, 0.01});
    arrayAttr<std::int64_t>(f, schema::attrGridCells, H5T_NATIVE_INT64, {nx, ny, nz});
    H5Gclose(H5Gcreate2(f, schema::framesGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Gclose(H5Gcreate2(f, schema::fieldsGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    const std::size_t n = static_cast<std::size_t>(nx) * ny * nz, F = times.size();
    std::vector<double> alpha(F * n), u(3 * F * n, 0.0);
    std::vector<std::int64_t> steps(F);
    for (std::size_t k = 0; k < F; ++k) {
        steps[k] = static_cast<std::int64_t>(10 * k);
        for (std::size_t c = 0; c < n; ++c) {
            const int ix = static_cast<int>(c % nx), iy = static_cast<int>((c / nx) % ny), iz = static_cast<int>(c / (nx * ny));
            alpha[k * n + c] = alphaOf(k, ix, iy, iz);
            u[3 * (k * n + c) + 1] = vyOf(k, ix, iy, iz);
        }
    }
    const hsize_t hF = F, hz = nz, hy = ny, hx = nx;
    dataset(f, schema::frameTime, H5T_NATIVE_DOUBLE, {hF}, times.data());
    dataset(f, schema::frameStep, H5T_NATIVE_INT64, {hF}, steps.data());
    dataset(f, schema::solidsFraction, H5T_NATIVE_DOUBLE, {hF, hz, hy, hx}, alpha.data());
    dataset(f, schema::solidsVelocity, H5T_NATIVE_DOUBLE, {hF, hz, hy, hx, 3}, u.data());
    H5Fclose(f);
}

constexpr double pi = 3.14159265358979323846;

}  // namespace

TEST(FieldSnapshotReader, ReadsFramesAsWritten) {
    const std::string path = outDir + "/fields_roundtrip.h5";
    writeFieldFile(path, 4, 5, 3, {0.02, 0.04},
                   [](std::size_t k, int ix, int iy, int iz) { return 0.01 * ix + 0.1 * iy + iz + 10.0 * k; },
                   [](std::size_t k, int ix, int, int) { return -1.0 * ix - 100.0 * k; });
    const FieldSnapshotReader r(path);
    EXPECT_EQ(r.nx(), 4);
    EXPECT_EQ(r.ny(), 5);
    EXPECT_EQ(r.nz(), 3);
    EXPECT_EQ(r.frameCount(), 2u);
    EXPECT_EQ(r.frameTime(1), 0.04);
    EXPECT_EQ(r.frameStep(1), 10);
    EXPECT_EQ(r.caseJson(), R"({"variant":"test"})");
    EXPECT_EQ(r.bedSize().height, 0.2);
    std::vector<double> a, u;
    r.readFrame(1, a, u);
    ASSERT_EQ(a.size(), 60u);
    const std::size_t c = (2 * 5 + 3) * 4 + 1;   // iz 2, iy 3, ix 1
    EXPECT_EQ(a[c], 0.01 * 1 + 0.1 * 3 + 2 + 10.0);
    EXPECT_EQ(u[3 * c + 1], -1.0 - 100.0);
}

TEST(FieldSnapshotReader, ErrorsNameTheFileAndWhat) {
    const std::string path = outDir + "/fields_wrong_schema.h5";
    writeFieldFile(path, 2, 2, 1, {0.02}, [](std::size_t, int, int, int) { return 0.5; },
                   [](std::size_t, int, int, int) { return 0.0; }, "ligfoam-particles");
    try {
        FieldSnapshotReader r(path);
        FAIL() << "no error";
    } catch (const CompareError& e) {
        EXPECT_EQ(std::string(e.what()), "field snapshot file '" + path +
                                             "': root attribute 'schema' is 'ligfoam-particles', expected "
                                             "'ligfoam-fields' (not a ligfoam field snapshot)");
    }
    try {
        FieldSnapshotReader r(outDir + "/missing.h5");
        FAIL() << "no error";
    } catch (const CompareError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot be opened as an HDF5 file"), std::string::npos);
    }
}

namespace {

// Synthetic sources in `dir`: new.h5 and jj.h5 (TFM new BC: 2 convection cells, down at the walls;
// JJ: 4; both with a rising 2 cm bubble) and dem.h5 (a lattice in the lower 3 cm, rising at 0.1 m/s
// in the middle third).
void writeSyntheticSources(const std::string& dir) {
    std::vector<double> times;
    for (int k = 0; k < 10; ++k) times.push_back(0.02 * k);
    auto alpha = [](std::size_t k, int ix, int iy, int) {
        const double x = (ix + 0.5) * 0.15 / 45, y = (iy + 0.5) * 0.2 / 60;
        if (y > 0.08) return 0.0;
        return std::hypot(x - 0.075, y - (0.02 + 0.3 * 0.02 * k)) < 0.01 ? 0.0 : 0.6;
    };
    writeFieldFile(dir + "/new.h5", 45, 60, 3, times, alpha, [](std::size_t, int ix, int, int) {
        return -0.1 * std::cos(2.0 * pi * (ix + 0.5) / 45.0);
    });
    writeFieldFile(dir + "/jj.h5", 45, 60, 3, times, alpha, [](std::size_t, int ix, int, int) {
        return -0.1 * std::cos(4.0 * pi * (ix + 0.5) / 45.0);
    });
    {   // DEM: particles on a lattice in the lower 3 cm, rising at 0.1 m/s in the middle third
        ligfoam::analysis::testing::SnapshotTestWriter w(dir + "/dem.h5", BedSize{0.15, 0.2, 0.01});
        for (int k = 0; k < 3; ++k) {
            ligfoam::analysis::testing::SnapshotFrame f;
            f.time = 0.02 * k;
            for (double x = 0.6e-3; x < 0.15; x += 1.2e-3) {
                for (double y = 0.6e-3; y < 0.03; y += 1.2e-3) {
                    for (double z = 0.6e-3; z < 0.01; z += 1.2e-3) {
                        f.position.insert(f.position.end(), {x, y, z});
                        f.velocity.insert(f.velocity.end(), {0.0, (x > 0.05 && x < 0.1) ? 0.1 : -0.05, 0.0});
                        f.diameter.push_back(1.14e-3);
                    }
                }
            }
            w.append(f);
        }
    }
}

std::string compareCommand(const std::string& dir, const std::string& sources, const std::string& out) {
    return std::string(LIGFOAM_COMPARE_EXE) + " " + sources + " --profile-height 0.015 --no-figures -o " + dir + "/" +
           out + " > " + dir + "/" + out + ".txt 2>&1";
}

nlohmann::json readJson(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

}  // namespace

TEST(CompareCommand, DemAndTwoTfmSourcesGiveJsonCsvFiguresAndReport) {
    const std::string dir = outDir + "/cli";
    std::filesystem::remove_all(dir);
    writeSyntheticSources(dir);
    const std::string cmd = std::string(LIGFOAM_COMPARE_EXE) + " --dem " + dir + "/dem.h5 --tfm-new " + dir +
                            "/new.h5 --tfm-jj " + dir + "/jj.h5 --profile-height 0.015 -o " + dir + " > " + dir +
                            "/stdout.txt 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    for (const char* f : {"compare.json", "report.md", "holdup.csv", "velocity_profile.csv", "map_dem.csv",
                          "map_tfm_new_bc.csv", "bubble_diameter_height.csv", "bubble_velocity_diameter.csv",
                          "fig4_alpha_map.png", "fig5_holdup_velocity.png", "fig6_bubbles.png"}) {
        EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
    }
    std::ifstream in(dir + "/compare.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j["sources"].size(), 3u);
    EXPECT_EQ(j["sources"][0]["velocityProfile"]["convectionCells"], 2);   // - + -
    EXPECT_EQ(j["sources"][1]["velocityProfile"]["convectionCells"], 2);
    EXPECT_EQ(j["sources"][2]["velocityProfile"]["convectionCells"], 4);
    EXPECT_EQ(j["options"]["bubbleThreshold"], 0.3);
    EXPECT_EQ(j["differences"].size(), 2u);
    EXPECT_EQ(j["differences"][1]["convectionCells"]["source"], 4);
    // the lattice holds 125 x 25 x 8 spheres in 0.15 x 0.03 x 0.01 m: its solids height is
    // N V_p / (W Z); 1e-9 relative: exact volumes, summed over 60 rows
    const double solids = 125.0 * 25 * 8 * pi / 6 * std::pow(1.14e-3, 3) / (0.15 * 0.01);
    EXPECT_NEAR(j["sources"][0]["holdup"]["solidsHeight_m"].get<double>() / solids, 1.0, 1e-9);
    std::ifstream report(dir + "/report.md");
    std::stringstream buffer;
    buffer << report.rdbuf();
    const std::string md = buffer.str();
    EXPECT_NE(md.find("- convection cells: 4 (DEM 2)"), std::string::npos) << md;
    EXPECT_NE(md.find("![fig6_bubbles.png](fig6_bubbles.png)"), std::string::npos);
}

// The TFM sources analysed alone, then joined to the DEM with --reuse, give what one comparison of
// all three gives: the reused metrics and the differences from the DEM equal, to the last bit.
TEST(CompareCommand, ReusedSourcesJoinAsAnalysedThen) {
    const std::string dir = outDir + "/reuse";
    std::filesystem::remove_all(dir);
    writeSyntheticSources(dir);
    const std::string all = "--dem " + dir + "/dem.h5 --tfm-new " + dir + "/new.h5 --tfm-jj " + dir + "/jj.h5";
    ASSERT_EQ(std::system(compareCommand(dir, all, "all").c_str()), 0);
    ASSERT_EQ(std::system(compareCommand(dir, "--tfm-new " + dir + "/new.h5 --tfm-jj " + dir + "/jj.h5", "tfm").c_str()), 0);
    ASSERT_EQ(std::system(compareCommand(dir, "--reuse " + dir + "/tfm/compare.json --dem " + dir + "/dem.h5",
                                         "joined").c_str()), 0);
    const nlohmann::json one = readJson(dir + "/all/compare.json"), joined = readJson(dir + "/joined/compare.json");
    ASSERT_EQ(joined["sources"].size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(joined["sources"][i], one["sources"][i]) << "source " << i << " (" << one["sources"][i]["label"] << ")";
    }
    EXPECT_EQ(joined["differences"], one["differences"]);
    EXPECT_NE(readText(dir + "/joined.txt").find("TFM JJ: reused from"), std::string::npos);

    // analysed with another profile height: refused, naming the option and both values
    const std::string other = std::string(LIGFOAM_COMPARE_EXE) + " --reuse " + dir + "/tfm/compare.json --dem " + dir +
                              "/dem.h5 --profile-height 0.02 --no-figures -o " + dir + "/other > " + dir +
                              "/other.txt 2>&1";
    EXPECT_NE(std::system(other.c_str()), 0);
    const std::string message = readText(dir + "/other.txt");
    EXPECT_NE(message.find("analysed with other options (profileHeight_m 0.015 (here 0.02))"), std::string::npos)
        << message;
    EXPECT_FALSE(std::filesystem::exists(dir + "/other/compare.json"));
}

// The CLI's parts: the three sources analysed over t = 0-0.08 s, then the two TFM runs over
// 0.10-0.18 s with --sums of the first (batches of 0.1 s; the DEM's frames end at 0.04 s, so it
// comes from the first part alone) give the metrics of one analysis of 0-0.18 s, to the last bit,
// through sums.json's text; a part that shares a batch with the first is refused.
TEST(CompareCommand, PartsMergedBySumsEqualTheWholeWindow) {
    const std::string dir = outDir + "/parts";
    std::filesystem::remove_all(dir);
    writeSyntheticSources(dir);
    const std::string tfm = "--tfm-new " + dir + "/new.h5 --tfm-jj " + dir + "/jj.h5 --batch-length 0.1";
    const std::string all = "--dem " + dir + "/dem.h5 " + tfm;
    ASSERT_EQ(std::system(compareCommand(dir, all, "whole").c_str()), 0);
    ASSERT_EQ(std::system(compareCommand(dir, all + " --field-window 0 0.09 --bubble-window 0 0.09", "first").c_str()), 0);
    ASSERT_EQ(std::system(compareCommand(dir, tfm + " --field-window 0.1 0.2 --bubble-window 0.1 0.2 --sums " + dir +
                                                  "/first/sums.json", "merged").c_str()), 0);
    const nlohmann::json whole = readJson(dir + "/whole/compare.json"), merged = readJson(dir + "/merged/compare.json");
    ASSERT_EQ(merged["sources"].size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(merged["sources"][i], whole["sources"][i]) << "source " << i << " (" << whole["sources"][i]["label"] << ")";
        EXPECT_EQ(whole["sources"][i]["intervals"]["fieldBatches"], i == 0 ? 1 : 2);
    }
    EXPECT_EQ(merged["differences"], whole["differences"]);
    EXPECT_TRUE(readJson(dir + "/merged/sums.json") == readJson(dir + "/whole/sums.json"));   // (too long to print)
    EXPECT_NE(readText(dir + "/merged.txt").find("DEM: sums of " + dir + "/first/sums.json"), std::string::npos);

    EXPECT_NE(std::system(compareCommand(dir, tfm + " --field-window 0.06 0.2 --bubble-window 0.06 0.2 --sums " + dir +
                                                  "/first/sums.json", "overlap").c_str()), 0);
    const std::string message = readText(dir + "/overlap.txt");
    EXPECT_NE(message.find("both hold frames of the batch t = 0 .. 0.1 s"), std::string::npos) << message;
}

// A TFM source of another wall condition (--tfm LABEL=FILE) is analysed as --tfm-jj's is: the
// same file under a label of its own gives the same metrics and difference from the DEM, ranked
// after the paper's two. Malformed arguments and labels of the other options are refused.
TEST(CompareCommand, LabelledTfmSourceIsAnalysedAsTheOthers) {
    const std::string dir = outDir + "/labelled";
    std::filesystem::remove_all(dir);
    writeSyntheticSources(dir);
    const std::string dem = "--dem " + dir + "/dem.h5";
    ASSERT_EQ(std::system(compareCommand(dir, dem + " --tfm-jj " + dir + "/jj.h5", "jj").c_str()), 0);
    ASSERT_EQ(std::system(compareCommand(dir, dem + " --tfm 'TFM LB=" + dir + "/jj.h5' --tfm-new " + dir + "/new.h5",
                                         "lb").c_str()), 0);
    const nlohmann::json jj = readJson(dir + "/jj/compare.json"), lb = readJson(dir + "/lb/compare.json");
    ASSERT_EQ(lb["sources"].size(), 3u);
    EXPECT_EQ(lb["sources"][1]["label"], "TFM new BC");
    EXPECT_EQ(lb["sources"][2]["label"], "TFM LB");
    nlohmann::json asJJ = lb["sources"][2], diffAsJJ = lb["differences"][1];
    asJJ["label"] = "TFM JJ";
    diffAsJJ["source"] = "TFM JJ";
    EXPECT_EQ(asJJ, jj["sources"][1]);
    EXPECT_EQ(diffAsJJ, jj["differences"][0]);

    for (const auto& [argument, says] : std::vector<std::pair<std::string, std::string>>{
             {"'TFM LB'", "expected LABEL=FILE"},
             {"'=" + dir + "/jj.h5'", "expected LABEL=FILE"},
             {"'TFM JJ=" + dir + "/jj.h5'", "another option's source"},
             {"'TFM LB=" + dir + "/jj.h5' --tfm 'TFM LB=" + dir + "/new.h5'", "given twice"}}) {
        const std::string out = "bad" + std::to_string(says.size()) + std::to_string(argument.size());
        EXPECT_NE(std::system(compareCommand(dir, dem + " --tfm " + argument, out).c_str()), 0) << argument;
        const std::string message = readText(dir + "/" + out + ".txt");
        EXPECT_NE(message.find(says), std::string::npos) << argument << ": " << message;
    }
}
