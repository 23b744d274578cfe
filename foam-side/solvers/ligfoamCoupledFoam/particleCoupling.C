#include "particleCoupling.H"
#include "momentumBudget.H"

#include "cartesianMeshQuery.H"
#include "coupledCaseChecks.H"
#include "OSspecific.H"
#include "Time.H"
#include "IOmanip.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <stdexcept>

#include "coupling/SphereBoxVolume.hpp"
#include "coupling/VoidFraction.hpp"
#include "dem/DemSession.hpp"

namespace lc = ligfoam::coupling;
namespace ld = ligfoam::dem;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Clock = std::chrono::steady_clock;

double secondsSince(const Clock::time_point& start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

void sumOverRanks(MPI_Comm comm, double* values, int n)
{
    MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_SUM, comm);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::particleCoupling::inCase(const fileName& file) const
{
    return inCaseDirectory(mesh_.time(), file);
}


void Foam::particleCoupling::checkParticlesFinite
(
    const lc::ParticleBatch& batch
) const
{
    std::int64_t badId = -1;
    for (std::size_t i = 0; i < batch.size() && badId < 0; ++i)
    {
        for (int d = 0; d < 3; ++d)
        {
            if
            (
                !std::isfinite(batch.position[3*i + d])
             || !std::isfinite(batch.velocity[3*i + d])
            )
            {
                badId = batch.id[i];
            }
        }
    }
    long long first = badId >= 0 ? badId : std::numeric_limits<long long>::max();
    MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_LONG_LONG, MPI_MIN, comm_);
    if (first != std::numeric_limits<long long>::max())
    {
        FatalErrorInFunction
            << "t = " << particleTime() << " s (DEM step " << label(dem_->step())
            << "): particle " << label(first) << " has a non-finite position"
            << " or velocity (NaN or Inf). The last checkpoint"
            << " (checkpoint/latest.json) is intact; nothing written after it"
            << " is part of it"
            << exit(FatalError);
    }
}


double Foam::particleCoupling::particleTime() const
{
    // From the absolute step count: a resumed run gives the same times
    return double(demStepsAtStart_ + demStepsDone_)*schedule_.demTimeStep;
}


bool Foam::particleCoupling::checkpointDue() const
{
    return checkpoints_.due(mesh_.time());
}


void Foam::particleCoupling::writeCheckpoint()
{
    const Clock::time_point start = Clock::now();
    const Time& runTime = mesh_.time();
    checkpoints_.taken(runTime.value());
    const fileName dir(checkpointDirectory(runTime));
    if (Pstream::master() && !isDir(dir) && !mkDir(dir))
    {
        FatalErrorInFunction
            << "cannot create the checkpoint directory " << dir
            << exit(FatalError);
    }
    {
        lc::ParticleBatch now;
        dem_->readLocalParticles(now);
        checkParticlesFinite(now);
    }
    MPI_Barrier(comm_);
    const std::string restart("dem-" + runTime.timeName() + ".restart");
    dem_->writeRestart(std::string(dir/restart));  // collective, atomic
    // Every rank has closed its fields of this time (runTime.write() came
    // first) and the restart is complete: now the manifest may name them.
    MPI_Barrier(comm_);
    if (Pstream::master())
    {
        coupledCheckpoint c;
        c.time = runTime.value();
        c.timeName = runTime.timeName();
        c.timeIndex = runTime.timeIndex();
        c.demRestart = restart;
        c.snapshotFrames = snapshots_ ? snapshots_->frameCount() : 0;
        c.nProcs = Pstream::nProcs();
        writeLatestCheckpoint(runTime, c);
        for (const std::string& old : checkpoints_.keep(restart))
        {
            rm(dir/old);
        }
    }
    // The resumed run starts LIGGGHTS afresh: a set-up (neighbour lists, the
    // spatial sort of the atoms, which orders the sums over a cell's
    // particles, forces) right after reading the restart, and another with the
    // fluid forces in place before its first DEM step. The uninterrupted run
    // does the same here and at its next DEM step, so both continue bitwise
    // alike.
    if (!input_.settings.frozenParticles)
    {
        dem_->run(0, true);
    }
    demSetupDone_ = false;
    Info<< "Coupling: checkpoint at t = " << runTime.timeName() << " ("
        << restart << ")" << nl;
    timings_.checkpoints += secondsSince(start);
}


void Foam::particleCoupling::writeSnapshot()
{
    if (!snapshots_)
    {
        return;
    }
    const Clock::time_point start = Clock::now();
    lc::ParticleBatch batch;
    dem_->readLocalParticles(batch);
    snapshots_->write(particleTime(), dem_->step(), batch);
    timings_.output += secondsSince(start);
}


std::vector<double> Foam::particleCoupling::cellVectors
(
    const volVectorField& f
) const
{
    std::vector<double> out(3*std::size_t(f.size()));
    forAll(f, celli)
    {
        for (direction d = 0; d < 3; ++d)
        {
            out[3*celli + d] = f[celli][d];
        }
    }
    return out;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleCoupling::particleCoupling
(
    const fvMesh& mesh,
    const couplingInput& input,
    const scalar cfdTimeStep,
    const coupledCheckpoint* resume
)
:
    mesh_(mesh),
    input_(input),
    resume_(resume ? std::make_unique<coupledCheckpoint>(*resume) : nullptr),
    schedule_(checkedSchedule(cfdTimeStep, input.dem.timeStep)),
    comm_(MPI_COMM_NULL),
    query_(cartesianMeshQuery(mesh)),
    demStepsPerSnapshot_(0),
    startTime_(mesh.time().value()),
    demStepsAtStart_(std::llround(startTime_/schedule_.demTimeStep)),
    demStepsDone_(0),
    demSetupDone_(false),
    checkpoints_
    (
        input.settings.checkpointInterval, startTime_, resume_.get()
    )
{
    checkCoupledCase(mesh, input, cfdTimeStep, bool(resume_));
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
    demStepsPerSnapshot_ = checkedSnapshotSteps(input_.settings, schedule_);
    const lc::CouplingSettings& s = input_.settings;

    openDem();
    openExchange();
    if (!s.particleForcesFile.empty())
    {
        forcesDump_ = std::make_unique<particleForcesDump>
        (
            inCase(s.particleForcesFile + "." + Foam::name(Pstream::myProcNo())),
            bool(resume_)
        );
    }

    Info<< "Coupling: " << nParticles() << " particles, "
        << query_.grid().cells()[0] << " x " << query_.grid().cells()[1]
        << " x " << query_.grid().cells()[2] << " grid cells, "
        << label(schedule_.demStepsPerCfdStep) << " DEM steps of "
        << schedule_.demTimeStep << " s per CFD step of "
        << schedule_.cfdTimeStep << " s"
        << (s.frozenParticles ? ", particles frozen" : "") << nl;

    openSnapshots();
}


Foam::particleCoupling::~particleCoupling()
{
    snapshots_.reset();
    exchange_.reset();
    dem_.reset();
    if (comm_ != MPI_COMM_NULL)
    {
        MPI_Comm_free(&comm_);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::particleCoupling::nParticles() const
{
    return label(dem_->globalParticleCount());
}


Foam::label Foam::particleCoupling::updateGasSources
(
    const volVectorField& U,
    const volVectorField& gradP,
    volScalarField& voidfraction,
    volVectorField& Us,
    volScalarField& Ksl,
    volVectorField& dragSource
)
{
    const Clock::time_point start = Clock::now();
    const lc::CouplingSettings& s = input_.settings;

    dem_->readLocalParticles(particles_);
    // Particle state at the start of the step: mean velocity and position.
    // Their sums are finite exactly when every position and velocity is (a
    // lost particle is LIGGGHTS' error long before a sum could overflow), so
    // the per-particle search for a non-finite one runs only then.
    double sums[7] = {double(particles_.size()), 0, 0, 0, 0, 0, 0};
    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        for (int d = 0; d < 3; ++d)
        {
            sums[1 + d] += particles_.velocity[3*i + d];
            sums[4 + d] += particles_.position[3*i + d];
        }
    }
    sumOverRanks(comm_, sums, 7);
    if (!std::all_of(sums, sums + 7, [](double v) { return std::isfinite(v); }))
    {
        checkParticlesFinite(particles_);   // collective; names the particle
    }
    if (s.frozenParticles)
    {
        std::fill(particles_.velocity.begin(), particles_.velocity.end(), 0.0);
        sums[1] = sums[2] = sums[3] = 0;
    }
    try
    {
        exchange_->route(particles_);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "particle exchange: " << e.what() << exit(FatalError);
    }
    // The particles overlapping this rank's cells, with their weights: this
    // rank's own (serial), or those routed here from their DEM owners.
    const lc::ParticleBatch& cellParticles = exchange_->routedParticles();
    const lc::ExchangeWeights& cellWeights = exchange_->routedWeights();
    std::vector<double> particleVelocity;
    lc::accumulateSolidsFractionAndVelocity
    (
        cellWeights, cellParticles, query_, cellSolidsFraction_,
        particleVelocity
    );
    if (s.drag.law->usesLocalSauterDiameter())
    {
        lc::accumulateSolidsPerDiameter
        (
            cellWeights, cellParticles, query_, cellSolidsPerDiameter_
        );
    }
    // beta, u and K, S; the pressure force on the particles comes from the
    // new gas fields (advanceParticles)
    exchange_->forces
    (
        cellSolidsFraction_, cellVectors(U), cellVectors(gradP), s.drag,
        forces_, gas_, cellSolidsPerDiameter_
    );
    if (forcesDump_)
    {
        forcesDump_->write(particleTime(), particles_, forces_);
    }

    const double rhoGas = s.drag.gas.density;
    std::vector<double> cellVoidFraction;
    label nBounded = label
    (
        lc::voidFractionFromSolids
        (
            cellSolidsFraction_, s.minVoidFraction, cellVoidFraction
        )
    );
    scalarField& eps = voidfraction.primitiveFieldRef();
    vectorField& us = Us.primitiveFieldRef();
    scalarField& ksl = Ksl.primitiveFieldRef();
    vectorField& sd = dragSource.primitiveFieldRef();
    forAll(eps, celli)
    {
        eps[celli] = cellVoidFraction[celli];
        ksl[celli] = gas_.implicitCoefficient[celli]/rhoGas;
        for (direction d = 0; d < 3; ++d)
        {
            us[celli][d] = particleVelocity[3*celli + d];
            sd[celli][d] = gas_.explicitSource[3*celli + d]/rhoGas;
        }
    }
    voidfraction.correctBoundaryConditions();
    Us.correctBoundaryConditions();
    Ksl.correctBoundaryConditions();
    dragSource.correctBoundaryConditions();
    reduce(nBounded, sumOp<label>());

    const double n = std::max(sums[0], 1.0);
    Info<< setprecision(12) << "particles t = "
        << particleTime()
        << " meanVelocity (" << sums[1]/n << ' ' << sums[2]/n << ' '
        << sums[3]/n << ") meanPosition (" << sums[4]/n << ' ' << sums[5]/n
        << ' ' << sums[6]/n << ") boundedCells " << nBounded
        << setprecision(6) << nl;

    timings_.exchange += secondsSince(start);
    return nBounded;
}


void Foam::particleCoupling::advanceParticles
(
    const volVectorField& U,
    const volVectorField& gradP
)
{
    Clock::time_point start = Clock::now();

    // u(x_i) and -V_p grad p(x_i) from the new gas fields; beta_i stays the
    // one the gas momentum equation was solved with.
    // Both fields in one record per cell: one interpolation (one message in
    // parallel).
    // Members, reused from step to step: no allocation and zero fill of 6
    // values per particle at every step.
    std::vector<double>& cellRecords = cellRecords_;
    std::vector<double>& atParticles = atParticles_;
    cellRecords.resize(6*std::size_t(U.size()));
    forAll(U, celli)
    {
        for (direction d = 0; d < 3; ++d)
        {
            cellRecords[6*celli + d] = U[celli][d];
            cellRecords[6*celli + 3 + d] = gradP[celli][d];
        }
    }
    exchange_->interpolateToOwners(cellRecords, 6, atParticles);
    traffic_ += exchange_->traffic();
    const std::size_t n = particles_.size();
    forces_.fluidVelocity.resize(3*n);
    forces_.pressureForce.resize(3*n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double volume = lc::sphereVolume(0.5*particles_.diameter[i]);
        for (int d = 0; d < 3; ++d)
        {
            forces_.fluidVelocity[3*i + d] = atParticles[6*i + d];
            forces_.pressureForce[3*i + d] = -volume*atParticles[6*i + 3 + d];
        }
    }

    // The drag's momentum budget (momentumBudget.H): the particles' drag and
    // the gas sources, from the same beta, v and weights.
    momentumBudget budget =
        momentumBudget::ofDrag(particles_, forces_, gas_, U, query_);
    budget.sumOverRanks(comm_);
    budget.print(Info);
    timings_.exchange += secondsSince(start);

    ++timings_.steps;
    if (input_.settings.frozenParticles)
    {
        demStepsDone_ += schedule_.demStepsPerCfdStep;
    }
    else
    {
        start = Clock::now();
        dem_->setFluidForces
        (
            forces_.pressureForce, forces_.dragCoefficient,
            forces_.fluidVelocity
        );
        try
        {
            if (!demSetupDone_)
            {
                // A setup with the fluid forces in place: the first half
                // step of the first run then has them (a "pre no" run starts
                // from the forces of the previous setup or step). Needed at
                // the start and after every checkpoint: counted with the
                // checkpoints, not as DEM stepping.
                const Clock::time_point setup = Clock::now();
                dem_->run(0, true);
                const double seconds = secondsSince(setup);
                timings_.checkpoints += seconds;
                timings_.dem -= seconds;
            }
            dem_->run(schedule_.demStepsPerCfdStep, false);
        }
        catch (const ld::ParticleLossError& e)
        {
            FatalErrorInFunction
                << e.what() << exit(FatalError);
        }
        demSetupDone_ = true;
        demStepsDone_ += schedule_.demStepsPerCfdStep;
        timings_.dem += secondsSince(start);
    }
    // On the absolute DEM step count since t = 0, so a resumed run keeps the
    // schedule of the uninterrupted one.
    if (snapshots_ && snapshots_->dueAt(demStepsAtStart_ + demStepsDone_))
    {
        writeSnapshot();
    }
}


void Foam::particleCoupling::printTimings
(
    const scalar totalSeconds
) const
{
    timings_.print(Info, totalSeconds);
    if (Pstream::parRun())
    {
        // each rank its own line: the traffic model of docs/parallel-exchange.md, measured
        const double n = std::max(1.0, double(timings_.steps));
        Pout<< "exchange traffic per coupling step: "
            << traffic_.copiesSent/n << " particle copies routed ("
            << traffic_.offRankCopiesSent/n << " off-rank) of "
            << label(particles_.size()) << " DEM particles; "
            << 8*traffic_.doublesSent/n << " bytes sent ("
            << 8*traffic_.offRankDoublesSent/n << " off-rank); peak memory "
            << peakMemoryMB() << " MB" << endl;
    }
}


// ************************************************************************* //
