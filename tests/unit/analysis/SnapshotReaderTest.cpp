// The HDF5 reader: round trip, and the message of every schema error it must catch.
#include "SnapshotTestWriter.hpp"
#include "SyntheticBed.hpp"
#include "analysis/CalibrateSnapshots.hpp"
#include "analysis/CalibrationError.hpp"
#include "analysis/SnapshotReader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>

namespace {

using namespace ligfoam::analysis;
using ligfoam::analysis::testing::SnapshotFaults;
using ligfoam::analysis::testing::SnapshotFrame;
using ligfoam::analysis::testing::SnapshotTestWriter;

std::string outputPath(const std::string& name) { return std::string(LIGFOAM_TEST_OUTPUT_DIR) + "/" + name; }

SnapshotFrame smallFrame(int n, double t) {
    SnapshotFrame f;
    f.time = t;
    f.step = static_cast<std::int64_t>(t * 1e5);
    for (int i = 0; i < n; ++i) {
        f.position.insert(f.position.end(), {0.001 * i, 0.002 * i, 0.005});
        f.velocity.insert(f.velocity.end(), {0.0, 0.1 * i + t, 0.0});
        f.diameter.push_back(1.14e-3);
    }
    return f;
}

std::string writeFile(const std::string& name, const SnapshotFaults& faults, int frames) {
    const std::string path = outputPath(name);
    SnapshotTestWriter w(path, BedSize{0.15, 0.2, 0.01}, faults);
    for (int f = 0; f < frames; ++f) w.append(smallFrame(5 + f, 0.02 * f));
    return path;
}

// The CalibrationError message of opening `path`.
std::string openError(const std::string& path) {
    try {
        SnapshotReader reader(path);
    } catch (const CalibrationError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(SnapshotReader, readsBackWhatTheWriterWrote) {
    const std::string path = writeFile("reader_roundtrip.h5", {}, 3);
    SnapshotReader reader(path);
    ASSERT_EQ(reader.frameCount(), 3u);
    EXPECT_DOUBLE_EQ(reader.bedSize().width, 0.15);
    EXPECT_DOUBLE_EQ(reader.bedSize().thickness, 0.01);
    EXPECT_EQ(reader.frame(2).offset, 5 + 6);
    EXPECT_EQ(reader.frame(2).count, 7);
    EXPECT_NE(reader.caseJson().find("synthetic"), std::string::npos);
    ParticleFrameBuffer buffer;
    reader.readFrame(2, buffer);
    const SnapshotFrame expected = smallFrame(7, 0.04);
    EXPECT_EQ(buffer.position, expected.position);   // bitwise: doubles stored as doubles
    EXPECT_EQ(buffer.velocity, expected.velocity);
    EXPECT_EQ(buffer.diameter, expected.diameter);
}

TEST(SnapshotReader, rejectsAFileThatIsNotHdf5) {
    const std::string path = outputPath("not_hdf5.h5");
    std::ofstream(path) << "time,x,y\n0,1,2\n";
    EXPECT_EQ(openError(path), "snapshot file '" + path +
                                   "': cannot be opened as an HDF5 file (missing, unreadable or not HDF5)");
    EXPECT_NE(openError(outputPath("does_not_exist.h5")).find("cannot be opened as an HDF5 file"), std::string::npos);
}

TEST(SnapshotReader, rejectsTheWrongSchemaAndVersion) {
    SnapshotFaults wrongName;
    wrongName.schemaName = "liggghts-dump";
    const std::string a = writeFile("wrong_schema.h5", wrongName, 1);
    EXPECT_EQ(openError(a), "snapshot file '" + a +
                                "': root attribute 'schema' is 'liggghts-dump', expected 'ligfoam-particles' (not a "
                                "ligfoam particle snapshot)");
    SnapshotFaults wrongVersion;
    wrongVersion.version = 2;
    const std::string b = writeFile("wrong_version.h5", wrongVersion, 1);
    EXPECT_EQ(openError(b), "snapshot file '" + b + "': schema_version is 2; this reader reads version 1");
}

TEST(SnapshotReader, namesAMissingDataset) {
    SnapshotFaults missing;
    missing.omitDataset = "particles/velocity";
    const std::string path = writeFile("missing_velocity.h5", missing, 2);
    EXPECT_EQ(openError(path),
              "snapshot file '" + path + "': dataset '/particles/velocity' is missing (the schema needs it)");
}

TEST(SnapshotReader, rejectsAFileWithoutFrames) {
    const std::string path = writeFile("no_frames.h5", {}, 0);
    EXPECT_EQ(openError(path), "snapshot file '" + path + "': no frames (the frame table /frames is empty)");
}

TEST(SnapshotReader, rejectsATruncatedFile) {
    SnapshotFaults truncated;
    truncated.dropParticleRows = 3;   // frame 1 needs rows [5, 11); 8 are left
    const std::string path = writeFile("truncated.h5", truncated, 2);
    EXPECT_EQ(openError(path), "snapshot file '" + path +
                                   "': frame 1 (t = 0.02 s) needs particle rows [5, 11) but the shortest /particles "
                                   "dataset has 8 rows (truncated file?)");
}

TEST(SnapshotReader, rejectsAnInconsistentFrameTable) {
    SnapshotFaults shortTime;
    shortTime.dropLastFrameTimeRow = true;
    const std::string path = writeFile("short_time.h5", shortTime, 2);
    EXPECT_EQ(openError(path), "snapshot file '" + path +
                                   "': inconsistent frame table: /frames/time has 1 rows, /frames/step 2, "
                                   "/frames/offset 2, /frames/count 2");
}

TEST(CalibrateSnapshots, saysWhichBinsHaveTooFewPoints) {
    ligfoam::analysis::testing::SyntheticBedSpec spec;
    spec.frames = 1;
    const std::string path = outputPath("one_frame.h5");
    ligfoam::analysis::testing::writeSyntheticBed(path, spec);
    CalibrationOptions o;
    o.minPointsPerBin = 100;   // one frame has about 720 / 12 = 60 faces per bin
    std::string message;
    try {
        calibrateSnapshots(SnapshotReader(path), o);
    } catch (const CalibrationError& e) {
        message = e.what();
    }
    EXPECT_NE(message.find("calibration: only 0 alpha_s bin(s) have at least 100 points (minimum points per bin); "
                           "the fit of A ln alpha_s + B needs 3. Points per bin over 1 frame(s):"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("\n  [0.050, 0.100): "), std::string::npos) << message;
    EXPECT_NE(message.find(" points (too few)"), std::string::npos) << message;
    EXPECT_NE(message.find("Hint: more frames"), std::string::npos) << message;
}

TEST(CalibrateSnapshots, rejectsAFrameRangeOutsideTheFile) {
    const std::string path = writeFile("range.h5", {}, 3);
    std::string message;
    try {
        calibrateSnapshots(SnapshotReader(path), CalibrationOptions{}, FrameRange{2, 5});
    } catch (const CalibrationError& e) {
        message = e.what();
    }
    EXPECT_EQ(message, "'" + path + "': frame range [2, 5] is not inside the file's 3 frames [0, 2]");
}

}  // namespace
