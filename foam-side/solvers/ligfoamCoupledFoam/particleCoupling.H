/*---------------------------------------------------------------------------*\
Class
    Foam::particleCoupling

Description
    The one place where the gas solver and the DEM meet: owns the in-process
    LIGGGHTS session (dem::DemSession, on a duplicate of the solver's MPI
    communicator), the coupling core's view of the mesh, the particle <-> cell
    exchange and the particle snapshots.

    Parallel (-parallel): each rank holds an OpenFOAM subdomain and a LIGGGHTS
    subdomain (both split along x for the bed, docs/parallel-exchange.md; any
    decomposition is correct). coupling::DistributedExchange routes each
    particle to the ranks owning the cells its sphere overlaps and brings the
    interpolations back to its owner; serial runs use the local exchange.

    Per CFD step (t -> t + dt), called from the solver's loop:
      1. updateGasSources(): read the particles (x, v at t; v = 0 if frozen),
         exchange weights, void fraction eps = max(1 - alpha_s, minVoidFraction),
         mean particle velocity Us, per-particle drag coefficient beta_i from
         Beetstra at alpha_s(x_i) and the slip to the current gas velocity,
         and the implicit gas drag  K/rho_g  and explicit part  S/rho_g
         (gas source per volume -(K u - S)).
      2. the solver advances the gas with them;
      3. advanceParticles(): gas velocity and pressure gradient at the
         particles from the new gas fields, the momentum budget
         (sum of particle drag + sum of gas sources, printed), the fluid forces
         to LIGGGHTS (drag beta_i (u(x_i) - v) applied implicitly in v every
         DEM step, plus -V_p grad p), the DEM advance of dt (none if frozen) and
         the snapshots at their rate.

    Pressure: the solver works with the kinematic pressure without its
    hydrostatic part, p_rgh [m^2/s^2]; the particles get
        grad p [Pa/m] = rho_g (grad p_rgh + g).

SourceFiles
    particleCoupling.C
\*---------------------------------------------------------------------------*/

#ifndef particleCoupling_H
#define particleCoupling_H

#include "fvMesh.H"
#include "volFields.H"

#include <mpi.h>

#include <chrono>
#include <memory>

#include "coupling/CouplingSchedule.hpp"
#include "coupling/MeshQuery.hpp"
#include "coupling/ParticleCellExchange.hpp"
#include "coupling/ParticleExchange.hpp"
#include "coupledCheckpoint.H"
#include "couplingPropertiesReader.H"
#include "couplingTimings.H"
#include "particleForcesDump.H"
#include "particleSnapshots.H"

namespace ligfoam
{
namespace dem
{
class DemSession;
}
}

namespace Foam
{

class particleCoupling
{
    // Private data

        const fvMesh& mesh_;
        const couplingInput input_;
        //- The checkpoint this run resumes from, or null
        const std::unique_ptr<const coupledCheckpoint> resume_;
        const ::ligfoam::coupling::CouplingSchedule schedule_;
        MPI_Comm comm_;
        ::ligfoam::coupling::GridMeshQuery query_;
        std::unique_ptr<::ligfoam::dem::DemSession> dem_;
        //- Only if couplingProperties snapshotRate > 0
        std::unique_ptr<particleSnapshots> snapshots_;
        //- Local in serial runs, distributed in parallel ones
        std::unique_ptr<::ligfoam::coupling::ParticleExchange> exchange_;
        //- Diagnostic per-particle forces (particleForcesFile), or null
        std::unique_ptr<particleForcesDump> forcesDump_;
        std::int64_t demStepsPerSnapshot_;
        //- Simulated time at which this run starts [s]
        const double startTime_;
        //- DEM steps from t = 0 to startTime_ (the snapshot schedule)
        const std::int64_t demStepsAtStart_;
        //- DEM steps done by this run
        std::int64_t demStepsDone_;
        bool demSetupDone_;

        ::ligfoam::coupling::ParticleBatch particles_;
        ::ligfoam::coupling::ParticleFluidForces forces_;
        ::ligfoam::coupling::GasMomentumExchange gas_;
        std::vector<double> cellSolidsFraction_;
        // alpha_s / d_32 per cell, only for a drag law that uses d_32
        std::vector<double> cellSolidsPerDiameter_;
        //- advanceParticles' u and grad p per cell (6 values) and at the
        //  particles, kept so the storage is reused
        std::vector<double> cellRecords_, atParticles_;

        //- When checkpoints are due, the DEM restarts kept
        checkpointSchedule checkpoints_;

        //- Wall time per phase, summed over the run
        couplingTimings timings_;
        //- Exchange traffic of this rank, summed over the steps
        ::ligfoam::coupling::ExchangeTraffic traffic_;


    // Private Member Functions

        //- `file` relative to the case directory (not processorN) unless
        //  absolute, with environment variables expanded.
        fileName inCase(const fileName& file) const;
        void openDem();
        //- LocalExchange, or in parallel runs DistributedExchange
        void openExchange();
        void openSnapshots();
        void writeSnapshot();
        //- FatalError naming the first particle with a non-finite position
        //  or velocity (collective)
        void checkParticlesFinite
        (
            const ::ligfoam::coupling::ParticleBatch& batch
        ) const;
        //- Simulated time of the particles [s]
        double particleTime() const;
        std::vector<double> cellVectors(const volVectorField& f) const;

public:

    // Constructors

        //- Opens LIGGGHTS with the particles of `input` (or of the
        //  checkpoint `resume`, if not null); `cfdTimeStep` [s] must be a
        //  whole number of DEM steps.
        particleCoupling
        (
            const fvMesh& mesh,
            const couplingInput& input,
            const scalar cfdTimeStep,
            const coupledCheckpoint* resume
        );

        ~particleCoupling();


    // Member Functions

        //- Step 1 above. Returns the number of cells whose void fraction was
        //  bounded by minVoidFraction.
        label updateGasSources
        (
            const volVectorField& U,
            const volVectorField& gradP,
            volScalarField& voidfraction,
            volVectorField& Us,
            volScalarField& Ksl,
            volVectorField& dragSource
        );

        //- Step 3 above. gradP: the full pressure gradient [Pa/m].
        void advanceParticles
        (
            const volVectorField& U,
            const volVectorField& gradP
        );

        //- Whether this time's field write takes a checkpoint
        //  (checkpointSchedule::due)
        bool checkpointDue() const;

        //- The particle and coupling half of a checkpoint, after the
        //  solver wrote the fields of this time (coupledCheckpoint.H).
        void writeCheckpoint();

        //- Counts `seconds` of field writing (the solver times
        //  runTime.write()).
        void addWriteSeconds(const double seconds) { timings_.writes += seconds; }

        //- Wall-time split per CFD step, printed at the end of the run.
        void printTimings(const scalar totalSeconds) const;

        const couplingInput& input() const { return input_; }
        label nParticles() const;
};

} // End namespace Foam

#endif
