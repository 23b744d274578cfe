// Throughput of the wall calibration on full-bed frames (69,611 particles) read from the page
// cache, single core: C++ (SnapshotReader + CalibrationAccumulator) against a straightforward
// numpy implementation of the same binning (calibration_binning_numpy.py), side by side.
//
// usage: ligfoam_bench_calibration [frames=20] [file=/tmp/ligfoam_bench_calibration.h5]
#include "SnapshotTestWriter.hpp"
#include "analysis/Calibration.hpp"
#include "analysis/SnapshotReader.hpp"

#include <fmt/format.h>

#include <ctime>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace ligfoam::analysis;

namespace {

constexpr long bedParticles = 69611;
constexpr double diameter = 1.14e-3;

// A fluidized-bed-like frame: centres uniform in the lower 0.1 m of the bed (expanded from the
// static 0.06 m), velocities random; particles may overlap (the binning does not care).
testing::SnapshotFrame benchFrame(const BedSize& bed, int f) {
    std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(f));
    const double r = 0.5 * diameter;
    std::uniform_real_distribution<double> ux(r, bed.width - r), uy(r, 0.1), uz(r, bed.thickness - r);
    std::normal_distribution<double> v(0.0, 0.3);
    testing::SnapshotFrame frame;
    frame.time = 0.02 * f;
    frame.step = 1000 * f;
    frame.position.resize(3 * bedParticles);
    frame.velocity.resize(3 * bedParticles);
    frame.diameter.assign(bedParticles, diameter);
    for (long i = 0; i < bedParticles; ++i) {
        frame.position[3 * i] = ux(rng);
        frame.position[3 * i + 1] = uy(rng);
        frame.position[3 * i + 2] = uz(rng);
        for (int k = 0; k < 3; ++k) frame.velocity[3 * i + k] = v(rng);
    }
    return frame;
}

// Rates use the process's CPU time, not wall time: the machine is shared, and CPU time is what
// "one core" means. (Page-cache copies done by the kernel on our behalf count as system time.)
struct CpuClock {
    using time_point = double;
    static double now() {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }
};
double seconds(double a, double b) { return b - a; }

}  // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::stoi(argv[1]) : 20;
    const std::string path = argc > 2 ? argv[2] : "/tmp/ligfoam_bench_calibration.h5";
    const BedSize bed{0.15, 0.2, 0.01};
    {
        testing::SnapshotTestWriter writer(path, bed);
        for (int f = 0; f < frames; ++f) writer.append(benchFrame(bed, f));
    }
    {   // warm the page cache
        std::ifstream in(path, std::ios::binary);
        std::vector<char> buf(1 << 20);
        while (in.read(buf.data(), static_cast<std::streamsize>(buf.size()))) {
        }
    }
    CalibrationOptions options;
    options.bootstrapResamples = 0;
    const SnapshotReader reader(path);
    const SlabGrid grid = SlabGrid::fromBed(reader.bedSize(), options.nominalCellSize, options.slabCount);
    ParticleFrameBuffer buffer;
    const double particleFrames = static_cast<double>(bedParticles) * frames;

    // read only
    auto t0 = CpuClock::now();
    for (int f = 0; f < frames; ++f) reader.readFrame(static_cast<std::size_t>(f), buffer);
    auto t1 = CpuClock::now();
    const double readRate = particleFrames / seconds(t0, t1);

    // binning only (one frame in memory, repeated)
    CalibrationAccumulator binOnly(grid, options);
    t0 = CpuClock::now();
    for (int f = 0; f < frames; ++f) binOnly.addFrame(buffer.view());
    t1 = CpuClock::now();
    const double binRate = particleFrames / seconds(t0, t1);

    // read + bin, the command's loop
    CalibrationAccumulator accumulator(grid, options);
    t0 = CpuClock::now();
    for (int f = 0; f < frames; ++f) {
        reader.readFrame(static_cast<std::size_t>(f), buffer);
        accumulator.addFrame(buffer.view());
    }
    t1 = CpuClock::now();
    const double totalRate = particleFrames / seconds(t0, t1);
    std::string cppCounts = "points per bin [";
    for (const BinSummary& b : accumulator.finish().bins) cppCounts += fmt::format("{}{}", b.lower > 0.06 ? ", " : "", b.points);
    cppCounts += "]";

    // numpy, same file, same binning
    const std::string command = fmt::format("{} {} {} 2>&1", LIGFOAM_PYTHON, LIGFOAM_NUMPY_BENCH, path);
    std::string numpyOut;
    double numpyRate = 0.0;
    if (FILE* pipe = popen(command.c_str(), "r")) {
        char line[512];
        while (std::fgets(line, sizeof line, pipe)) {
            numpyOut += line;
            std::sscanf(line, "particle_frames_per_s %lf", &numpyRate);
        }
        pclose(pipe);
    }
    fmt::print("calibration throughput, {} frames x {} particles, one core (process CPU time), file in page cache\n", frames, bedParticles);
    fmt::print("  {:<34} {:>14}\n", "", "particle-frames/s");
    fmt::print("  {:<34} {:>14.4g}\n", "C++ HDF5 read only", readRate);
    fmt::print("  {:<34} {:>14.4g}\n", "C++ binning only (in memory)", binRate);
    fmt::print("  {:<34} {:>14.4g}\n", "C++ read + binning", totalRate);
    fmt::print("  {:<34} {:>14.4g}\n", "numpy read + binning", numpyRate);
    fmt::print("  C++   {}\n", cppCounts);
    if (numpyOut.find("points per bin") != std::string::npos) {
        fmt::print("  numpy {}", numpyOut.substr(numpyOut.find("points per bin"), numpyOut.find('\n', numpyOut.find("points per bin")) - numpyOut.find("points per bin") + 1));
    }
    if (numpyRate > 0.0) {
        fmt::print("  C++ / numpy: {:.1f}x\n", totalRate / numpyRate);
    } else {
        fmt::print("  numpy run failed:\n{}\n", numpyOut);
    }
    std::remove(path.c_str());
    return numpyRate > 0.0 ? 0 : 1;
}
