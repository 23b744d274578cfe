#pragma once
// An in-process LIGGGHTS 3.8 session on an MPI communicator. The LIGGGHTS headers stay in
// DemSession.cpp: users of this class see plain types only.
//
// LIGGGHTS' Error::all calls exit(): a command that LIGGGHTS rejects ends the whole process.
// The bed factories therefore check every parameter and file first and throw DemInputError
// (listing every problem) before anything reaches LIGGGHTS.
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>
#include <stdexcept>
#include <string>

#include "coupling/ParticleBatch.hpp"
#include "coupling/SphereBoxVolume.hpp"
#include "dem/DemParameters.hpp"

namespace ligfoam::dem {

// Bad user input, found before LIGGGHTS saw it. what() lists every problem, one per line.
class DemInputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Particles left the box (LIGGGHTS deletes them). The session stays usable for inspection;
// nothing written before (restarts, snapshots) is touched.
class ParticleLossError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class DemSession {
public:
    // Opens LIGGGHTS on `comm`. Its log goes to `logFile`, its screen output to
    // `logFile` + ".screen" (never to the terminal; "-screen none" crashes fix insert/pack).
    DemSession(MPI_Comm comm, const std::filesystem::path& logFile);
    ~DemSession();
    DemSession(const DemSession&) = delete;
    DemSession& operator=(const DemSession&) = delete;

    // An empty bed (box, walls, contact model) from parameters checked first; `where` names
    // their source in error messages.
    static std::unique_ptr<DemSession> emptyBed(MPI_Comm comm, const DemParameters& p,
                                                const std::string& where,
                                                const std::filesystem::path& logFile);
    // The bed continued from a restart written by writeRestart(), with the contact model, time
    // step and gravity of `p` (a case may change them). Expects p.particleCount particles.
    static std::unique_ptr<DemSession> restartedBed(MPI_Comm comm, const DemParameters& p,
                                                    const std::string& where,
                                                    const std::filesystem::path& restartFile,
                                                    const std::filesystem::path& logFile);

    // One LIGGGHTS input command, verbatim (unchecked: only for commands this code generated).
    void command(const std::string& line);

    // Spheres of `diameter` [m] and `density` [kg/m^3] at the `centres` [m] (LIGGGHTS'
    // create_atoms, ids after the bed's count: 1..n in an empty bed). A centre outside the box
    // (LIGGGHTS would create nothing there, silently) is a DemInputError naming it; nothing is
    // created then.
    void addParticles(const std::vector<coupling::Point3>& centres, double diameter, double density);

    // Advance `steps` DEM steps. `setup` runs LIGGGHTS' setup ("pre yes"): required for the
    // first run and after any fix/unfix, otherwise nothing moves; it costs 0.1-0.2 s on the
    // full bed, so the coupling loop runs without it. Throws ParticleLossError if the global
    // particle count falls below expectedParticleCount().
    void run(std::int64_t steps, bool setup);

    // Particle-loss check: the count every run() must preserve (0 = not checked).
    void setExpectedParticleCount(std::int64_t n) { expectedParticleCount_ = n; }
    std::int64_t expectedParticleCount() const { return expectedParticleCount_; }

    std::int64_t step() const;            // LIGGGHTS step counter
    double timeStep() const;              // [s]
    double simulatedTime() const;         // [s]
    std::int64_t globalParticleCount() const;  // counted now (collective over the communicator)
    std::size_t localParticleCount() const;

    // Copies this rank's particles (id, x, v, d) into `batch`, resizing it. The order is the
    // local order that setFluidForces() expects until the next run().
    void readLocalParticles(coupling::ParticleBatch& batch) const;

    // This rank's LIGGGHTS subdomain [m]. Between two re-neighbourings a local particle's centre
    // may lie outside it by up to half the neighbour skin (LIGGGHTS migrates particles only when
    // it re-neighbours).
    coupling::AxisAlignedBox subdomain() const;
    double neighbourSkin() const;  // [m]

    // Fluid forces on this rank's particles, in the order of the last readLocalParticles():
    // each DEM step LIGGGHTS adds  explicitForce + dragCoefficient (fluidVelocity - v),
    // so the drag follows the particle velocity between coupling steps (implicit drag).
    // explicitForce [N] (3 per particle; e.g. -V_p grad p), dragCoefficient [kg/s]
    // (1 per particle), fluidVelocity [m/s] (3 per particle). Requires enableFluidForces().
    void setFluidForces(const std::vector<double>& explicitForce, const std::vector<double>& dragCoefficient,
                        const std::vector<double>& fluidVelocity);
    // Registers LIGGGHTS' per-particle fluid-force fixes (couple/cfd, couple/cfd/force/implicit).
    // The next run() must use setup = true.
    void enableFluidForces();

    // Writes a LIGGGHTS restart atomically: to `<file>.tmp`, then renamed, so an interrupted
    // write never replaces a good restart.
    void writeRestart(const std::filesystem::path& file);

    MPI_Comm communicator() const { return comm_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    MPI_Comm comm_;
    std::int64_t expectedParticleCount_ = 0;
};

}  // namespace ligfoam::dem
