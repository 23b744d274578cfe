// ligfoam-bench-dem: DEM step time of a packed bed and the cost of one HDF5 snapshot, on however
// many ranks mpirun gives it. Prints one line of figures (rank 0) for bench/dem_step_time.sh.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <vector>

#include "dem/DemParameterTable.hpp"
#include "dem/DemSession.hpp"
#include "dem/SnapshotWriter.hpp"

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    CLI::App app{"DEM step time and snapshot cost on a packed bed"};
    std::filesystem::path restart = "run/packedBed/packedBed.restart", work = "run/bench-dem";
    long steps = 500;
    int snapshots = 5;
    long chunk = 0;
    bool fluidForces = false, restartForces = false;
    app.add_option("--restart", restart, "packed bed restart")->capture_default_str();
    app.add_option("--work", work, "scratch directory")->capture_default_str();
    app.add_option("--steps", steps, "timed DEM steps")->capture_default_str();
    app.add_option("--snapshots", snapshots, "timed snapshots")->capture_default_str();
    app.add_flag("--fluid-forces", fluidForces,
                 "step with the coupled solver's fluid-force fixes in place (zero forces): their own "
                 "cost per DEM step, which LIGGGHTS alone does not have");
    app.add_flag("--restart-forces", restartForces,
                 "with --fluid-forces: keep the fluid forces a coupled checkpoint's restart holds (the "
                 "coupled run's last ones, frozen) instead of zero, so the bed moves as it did there");
    app.add_option("--chunk", chunk, "run the timed steps in runs of this many DEM steps, as the coupled "
                   "solver does once per CFD step (0: one run)")->capture_default_str();
    std::string contactModel = "hooke/stiffness";
    app.add_option("--contact-model", contactModel, "hooke/stiffness (case 1's) or hertz (Y 5 MPa, nu 0.45)")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    int code = 0;
    try {
        ligfoam::dem::DemParameters p;  // case 1
        const auto problems = ligfoam::dem::applyContactModel(contactModel, "--contact-model", p);
        if (!problems.empty()) throw std::invalid_argument(problems.front());
        std::filesystem::create_directories(work);
        auto dem = ligfoam::dem::DemSession::restartedBed(MPI_COMM_WORLD, p, "bench", restart,
                                                          work / fmt::format("log.np{}", size));
        if (fluidForces) {
            dem->enableFluidForces();
            const std::size_t n = dem->localParticleCount();
            if (!restartForces) {
                dem->setFluidForces(std::vector<double>(3 * n, 0.0), std::vector<double>(n, 0.0),
                                    std::vector<double>(3 * n, 0.0));
            }
        }
        dem->run(10, true);  // setup outside the timing
        MPI_Barrier(MPI_COMM_WORLD);
        double t0 = MPI_Wtime();
        if (chunk > 0) {
            for (long done = 0; done < steps; done += chunk) dem->run(std::min(chunk, steps - done), false);
        } else {
            dem->run(steps, false);
        }
        MPI_Barrier(MPI_COMM_WORLD);
        const double perStep = (MPI_Wtime() - t0) / static_cast<double>(steps);

        const std::filesystem::path h5 = work / fmt::format("bench.np{}.h5", size);
        if (rank == 0) {
            std::filesystem::remove(h5);
            std::filesystem::remove(std::filesystem::path(h5).replace_extension(".xdmf"));
        }
        MPI_Barrier(MPI_COMM_WORLD);
        ligfoam::coupling::ParticleBatch batch;
        ligfoam::dem::SnapshotWriter writer(MPI_COMM_WORLD, h5, "{}", {p.box.width, p.box.height, p.box.thickness});
        MPI_Barrier(MPI_COMM_WORLD);
        t0 = MPI_Wtime();
        for (int s = 0; s < snapshots; ++s) {
            dem->readLocalParticles(batch);
            writer.writeFrame(dem->simulatedTime(), dem->step(), batch);
        }
        MPI_Barrier(MPI_COMM_WORLD);
        const double perSnapshot = (MPI_Wtime() - t0) / snapshots;
        const auto particles = dem->globalParticleCount();
        if (rank == 0) {
            std::cout << fmt::format("ranks {} particles {} step_ms {:.3f} snapshot_ms {:.2f} "
                                     "snapshot_per_step {:.2f} snapshot_share_at_50Hz {:.5f}\n",
                                     size, particles, 1e3 * perStep, 1e3 * perSnapshot, perSnapshot / perStep,
                                     perSnapshot / (perSnapshot + perStep * static_cast<double>(
                                         ligfoam::dem::stepsBetweenSnapshots(50, p.timeStep))));
        }
    } catch (const std::exception& e) {
        if (rank == 0) std::cerr << "ligfoam-bench-dem: " << e.what() << '\n';
        code = 1;
    }
    MPI_Finalize();
    return code;
}
