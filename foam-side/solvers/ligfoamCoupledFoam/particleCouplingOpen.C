// particleCoupling's collaborators, opened by its constructor: the LIGGGHTS
// session, the particle <-> cell exchange and the particle snapshots.

#include "particleCoupling.H"

#include "coupledCaseChecks.H"
#include "boundBox.H"

#include <algorithm>
#include <array>

#include "coupling/DistributedExchange.hpp"
#include "dem/DemSession.hpp"

namespace lc = ligfoam::coupling;
namespace ld = ligfoam::dem;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::particleCoupling::openDem()
{
    // LIGGGHTS writes its log on its rank 0 only; a resumed run keeps the
    // first run's log.
    const fileName log
    (
        inCase
        (
            resume_ ? "log.liggghts.resume-" + resume_->timeName : "log.liggghts"
        )
    );
    const std::string where(inCase("constant/couplingProperties"));
    const lc::CouplingSettings& s = input_.settings;
    try
    {
        if (resume_)
        {
            const fileName restart
            (
                checkpointDirectory(mesh_.time())/resume_->demRestart
            );
            dem_ = ld::DemSession::restartedBed
            (
                comm_, input_.dem, where, std::string(restart), std::string(log)
            );
        }
        else if (s.particleSource == lc::ParticleSource::restart)
        {
            const fileName restart(inCase(s.restartFile));
            dem_ = ld::DemSession::restartedBed
            (
                comm_, input_.dem, where, std::string(restart), std::string(log)
            );
        }
        else
        {
            dem_ = ld::DemSession::emptyBed
            (
                comm_, input_.dem, where, std::string(log)
            );
            dem_->addParticles
            (
                s.particlePositions, input_.dem.particleDiameter,
                input_.dem.particleDensity
            );
            dem_->setExpectedParticleCount(dem_->globalParticleCount());
        }
    }
    catch (const ld::DemInputError& e)
    {
        FatalErrorInFunction
            << e.what() << exit(FatalError);
    }
    if (!s.frozenParticles)
    {
        // LIGGGHTS initialises the new per-atom fluid-force properties in the
        // setup of the next run: a setup now, so the values set before the
        // first coupled run are not zeroed.
        dem_->enableFluidForces();
        dem_->run(0, true);
    }
}


void Foam::particleCoupling::openExchange()
{
    if (!Pstream::parRun())
    {
        exchange_ = std::make_unique<lc::LocalExchange>(query_);
        return;
    }
    // The exchange neighbourhood: a particle's sphere reaches at most a
    // diameter plus the skin beyond its DEM subdomain (LIGGGHTS migrates
    // particles only when it re-neighbours, i.e. before they move half the
    // skin).
    dem_->readLocalParticles(particles_);
    double maxDiameter = 0;
    for (const double d : particles_.diameter)
    {
        maxDiameter = std::max(maxDiameter, d);
    }
    MPI_Allreduce(MPI_IN_PLACE, &maxDiameter, 1, MPI_DOUBLE, MPI_MAX, comm_);
    const double reach = maxDiameter + dem_->neighbourSkin();

    const boundBox local(mesh_.points(), false);
    const lc::AxisAlignedBox cfdBox
    {
        {local.min().x(), local.min().y(), local.min().z()},
        {local.max().x(), local.max().y(), local.max().z()}
    };
    auto distributed = std::make_unique<lc::DistributedExchange>
    (
        comm_, query_, cfdBox, dem_->subdomain(), reach
    );
    label neighbours = distributed->cfdNeighbours();
    exchange_ = std::move(distributed);
    reduce(neighbours, maxOp<label>());
    Info<< "Coupling: distributed exchange over " << Pstream::nProcs()
        << " ranks, at most " << neighbours << " CFD ranks per DEM rank,"
        << " reach " << reach << " m" << nl;
}


void Foam::particleCoupling::openSnapshots()
{
    const lc::CouplingSettings& s = input_.settings;
    if (s.snapshotRate <= 0)
    {
        return;
    }
    const fileName file(inCase(s.snapshotFile));
    snapshots_ = std::make_unique<particleSnapshots>
    (
        comm_, file, demStepsPerSnapshot_,
        snapshotProvenance
        (
            input_, schedule_, nParticles(), mesh_.time().globalPath()
        ),
        std::array<double, 3>
        {
            input_.dem.box.width, input_.dem.box.height,
            input_.dem.box.thickness
        },
        resume_ ? resume_->snapshotFrames : -1
    );
    Info<< "Coupling: particle snapshots every "
        << label(demStepsPerSnapshot_) << " DEM steps to " << file;
    if (resume_)
    {
        // The frame at the checkpoint time, if one is due, was written
        // before the checkpoint.
        Info<< ", continued after frame " << resume_->snapshotFrames << nl;
    }
    else
    {
        Info<< nl;
        writeSnapshot();
    }
}


// ************************************************************************* //
