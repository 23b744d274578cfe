#pragma once
// An in-process LIGGGHTS 3.8 session on an MPI communicator. The LIGGGHTS headers stay in
// DemSession.cpp: users of this class see plain types only.
//
// LIGGGHTS' Error::all calls exit(): a command that LIGGGHTS rejects ends the whole process.
// Callers must check their input before it reaches command() (see the DEM issue's checks).
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "coupling/ParticleBatch.hpp"

namespace ligfoam::dem {

class DemSession {
public:
    // Opens LIGGGHTS on `comm`. Its log goes to `logFile`, its screen output to
    // `logFile` + ".screen" (never to the terminal; "-screen none" crashes fix insert/pack).
    DemSession(MPI_Comm comm, const std::filesystem::path& logFile);
    ~DemSession();
    DemSession(const DemSession&) = delete;
    DemSession& operator=(const DemSession&) = delete;

    // One LIGGGHTS input command, verbatim.
    void command(const std::string& line);

    // Advance `steps` DEM steps. `setup` runs LIGGGHTS' setup ("pre yes"): required for the
    // first run and after any fix/unfix, otherwise nothing moves; it costs 0.1-0.2 s on the
    // full bed, so the coupling loop runs without it.
    void run(std::int64_t steps, bool setup);

    std::int64_t step() const;            // LIGGGHTS step counter
    double timeStep() const;              // [s]
    double simulatedTime() const;         // [s]
    std::int64_t globalParticleCount() const;
    std::size_t localParticleCount() const;

    // Copies this rank's particles (id, x, v, d) into `batch`, resizing it.
    void readLocalParticles(coupling::ParticleBatch& batch) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ligfoam::dem
