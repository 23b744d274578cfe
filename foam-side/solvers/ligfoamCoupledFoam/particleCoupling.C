#include "particleCoupling.H"

#include "cartesianMeshQuery.H"
#include "Time.H"
#include "IOmanip.H"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "coupling/SphereBoxVolume.hpp"
#include "dem/DemSession.hpp"
#include "dem/SnapshotWriter.hpp"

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

lc::CouplingSchedule makeSchedule(const Foam::scalar cfd, const double dem)
{
    try
    {
        return lc::makeCouplingSchedule(cfd, dem);
    }
    catch (const std::invalid_argument& e)
    {
        FatalErrorInFunction
            << "system/controlDict deltaT and constant/couplingProperties"
            << " dem.timeStep: " << e.what()
            << Foam::exit(Foam::FatalError);
    }
    return {};
}

void sumOverRanks(MPI_Comm comm, double* values, int n)
{
    MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_SUM, comm);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::particleCoupling::checkDomain() const
{
    const lc::AxisAlignedBox domain = query_.domain();
    const ld::BedBox& box = input_.dem.box;
    const double upper[3] = {box.width, box.height, box.thickness};
    for (int d = 0; d < 3; ++d)
    {
        const double tol = 1e-9*upper[d];
        if
        (
            std::abs(domain.lower[d]) > tol
         || std::abs(domain.upper[d] - upper[d]) > tol
        )
        {
            FatalErrorInFunction
                << "the mesh spans (" << domain.lower[0] << ' '
                << domain.lower[1] << ' ' << domain.lower[2] << ") ("
                << domain.upper[0] << ' ' << domain.upper[1] << ' '
                << domain.upper[2] << ") m but the DEM box of"
                << " constant/couplingProperties dem.box is (0 0 0) ("
                << upper[0] << ' ' << upper[1] << ' ' << upper[2]
                << ") m; they must coincide (the DEM walls are the mesh"
                << " boundary)"
                << exit(FatalError);
        }
    }
}


void Foam::particleCoupling::openDem()
{
    const Time& runTime = mesh_.time();
    const fileName log(runTime.path()/"log.liggghts");
    const std::string where(runTime.path()/"constant/couplingProperties");
    const lc::CouplingSettings& s = input_.settings;
    try
    {
        if (s.particleSource == lc::ParticleSource::restart)
        {
            fileName restart(s.restartFile);
            restart.expand();
            if (!restart.isAbsolute())
            {
                restart = runTime.path()/restart;
            }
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
            label id = 0;
            for (const lc::Point3& x : s.particlePositions)
            {
                ++id;
                dem_->command(fmt::format
                (
                    "create_atoms 1 single {:.17g} {:.17g} {:.17g} units box",
                    x[0], x[1], x[2]
                ));
                dem_->command(fmt::format
                (
                    "set atom {} diameter {:.17g} density {:.17g}",
                    id, input_.dem.particleDiameter, input_.dem.particleDensity
                ));
            }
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


void Foam::particleCoupling::writeSnapshot()
{
    if (!snapshots_)
    {
        return;
    }
    const Clock::time_point start = Clock::now();
    lc::ParticleBatch batch;
    dem_->readLocalParticles(batch);
    const double time =
        mesh_.time().startTime().value()
      + double(demStepsDone_)*schedule_.demTimeStep;
    snapshots_->writeFrame(time, dem_->step(), batch);
    outputSeconds_ += secondsSince(start);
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
    const scalar cfdTimeStep
)
:
    mesh_(mesh),
    input_(input),
    schedule_(makeSchedule(cfdTimeStep, input.dem.timeStep)),
    comm_(MPI_COMM_NULL),
    query_(cartesianMeshQuery(mesh)),
    demStepsPerSnapshot_(0),
    demStepsDone_(0),
    demSetupDone_(false),
    exchangeSeconds_(0),
    demSeconds_(0),
    outputSeconds_(0),
    steps_(0)
{
    if (Pstream::parRun())
    {
        // Spheres straddling a processor boundary overlap cells of two
        // ranks: their weights need a halo exchange (issue 5).
        FatalErrorInFunction
            << "ligfoamCoupledFoam runs serial for now: the particle <-> cell"
            << " exchange across processor boundaries is issue 5"
            << exit(FatalError);
    }
    checkDomain();
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);

    const lc::CouplingSettings& s = input_.settings;
    if (s.snapshotRate > 0)
    {
        try
        {
            demStepsPerSnapshot_ =
                ld::stepsBetweenSnapshots(s.snapshotRate, schedule_.demTimeStep);
        }
        catch (const std::invalid_argument& e)
        {
            FatalErrorInFunction
                << "constant/couplingProperties snapshotRate: " << e.what()
                << exit(FatalError);
        }
        if (demStepsPerSnapshot_ % schedule_.demStepsPerCfdStep != 0)
        {
            FatalErrorInFunction
                << "constant/couplingProperties snapshotRate = "
                << s.snapshotRate << " Hz is every " << demStepsPerSnapshot_
                << " DEM steps, not a whole number of CFD steps of "
                << schedule_.demStepsPerCfdStep << " DEM steps (deltaT "
                << schedule_.cfdTimeStep << " s); choose a rate whose period"
                << " is a multiple of deltaT"
                << exit(FatalError);
        }
    }

    openDem();

    Info<< "Coupling: " << nParticles() << " particles, "
        << query_.grid().cells()[0] << " x " << query_.grid().cells()[1]
        << " x " << query_.grid().cells()[2] << " grid cells, "
        << label(schedule_.demStepsPerCfdStep) << " DEM steps of "
        << schedule_.demTimeStep << " s per CFD step of "
        << schedule_.cfdTimeStep << " s"
        << (s.frozenParticles ? ", particles frozen" : "") << nl;

    if (s.snapshotRate > 0)
    {
        fileName file(s.snapshotFile);
        if (!file.isAbsolute())
        {
            file = mesh.time().path()/file;
        }
        const std::string caseJson = fmt::format
        (
            "{{\"solver\": \"ligfoamCoupledFoam\", \"case\": \"{}\", "
            "\"frozenParticles\": {}, \"cfdTimeStep\": {:.17g}, "
            "\"demTimeStep\": {:.17g}, \"particleCount\": {}, "
            "\"restitution\": {:.17g}, \"frictionCoefficient\": {:.17g}}}",
            std::string(mesh.time().path()),
            s.frozenParticles ? "true" : "false", schedule_.cfdTimeStep,
            schedule_.demTimeStep, nParticles(), input_.dem.restitution,
            input_.dem.frictionCoefficient
        );
        try
        {
            snapshots_ = std::make_unique<ld::SnapshotWriter>
            (
                comm_, std::string(file), caseJson,
                std::array<double, 3>
                {
                    input_.dem.box.width, input_.dem.box.height,
                    input_.dem.box.thickness
                }
            );
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << "particle snapshots " << file << ": " << e.what()
                << exit(FatalError);
        }
        Info<< "Coupling: particle snapshots every "
            << label(demStepsPerSnapshot_) << " DEM steps to " << file << nl;
        writeSnapshot();
    }
}


Foam::particleCoupling::~particleCoupling()
{
    snapshots_.reset();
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
    if (s.frozenParticles)
    {
        std::fill(particles_.velocity.begin(), particles_.velocity.end(), 0.0);
    }
    try
    {
        weights_ = lc::computeExchangeWeights(query_, particles_);
    }
    catch (const std::invalid_argument& e)
    {
        FatalErrorInFunction
            << "particle exchange: " << e.what() << exit(FatalError);
    }
    lc::accumulateSolidsFraction(weights_, particles_, query_, cellSolidsFraction_);
    std::vector<double> particleVelocity;
    lc::accumulateParticleVelocity(weights_, particles_, query_, particleVelocity);
    lc::computeParticleFluidForces
    (
        weights_, particles_, cellSolidsFraction_, cellVectors(U),
        cellVectors(gradP), s.drag, forces_
    );
    lc::accumulateGasMomentumExchange(weights_, particles_, forces_, query_, gas_);

    const double rhoGas = s.drag.gas.density;
    label nBounded = 0;
    scalarField& eps = voidfraction.primitiveFieldRef();
    vectorField& us = Us.primitiveFieldRef();
    scalarField& ksl = Ksl.primitiveFieldRef();
    vectorField& sd = dragSource.primitiveFieldRef();
    forAll(eps, celli)
    {
        const double e = 1.0 - cellSolidsFraction_[celli];
        if (e < s.minVoidFraction)
        {
            ++nBounded;
        }
        eps[celli] = std::max(e, s.minVoidFraction);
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

    // Particle state at the start of the step: mean velocity and position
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
    const double n = std::max(sums[0], 1.0);
    Info<< setprecision(12) << "particles t = "
        << mesh_.time().startTime().value()
         + double(demStepsDone_)*schedule_.demTimeStep
        << " meanVelocity (" << sums[1]/n << ' ' << sums[2]/n << ' '
        << sums[3]/n << ") meanPosition (" << sums[4]/n << ' ' << sums[5]/n
        << ' ' << sums[6]/n << ") boundedCells " << nBounded
        << setprecision(6) << nl;

    exchangeSeconds_ += secondsSince(start);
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
    lc::interpolateToParticles(weights_, cellVectors(U), 3, forces_.fluidVelocity);
    std::vector<double> particleGradP;
    lc::interpolateToParticles(weights_, cellVectors(gradP), 3, particleGradP);
    const std::size_t n = particles_.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const double volume = lc::sphereVolume(0.5*particles_.diameter[i]);
        for (int d = 0; d < 3; ++d)
        {
            forces_.pressureForce[3*i + d] = -volume*particleGradP[3*i + d];
        }
    }

    // Momentum budget: sum of drag on the particles and of the gas sources
    // -(K u - S) V over the cells, with the same beta, v and weights.
    double budget[7] = {0, 0, 0, 0, 0, 0, 0};
    for (std::size_t i = 0; i < n; ++i)
    {
        double magF2 = 0;
        for (int d = 0; d < 3; ++d)
        {
            const double f =
                forces_.dragCoefficient[i]
               *(forces_.fluidVelocity[3*i + d] - particles_.velocity[3*i + d]);
            budget[d] += f;
            magF2 += f*f;
        }
        budget[6] += std::sqrt(magF2);
    }
    forAll(U, celli)
    {
        const double v = query_.cellVolume(celli);
        for (direction d = 0; d < 3; ++d)
        {
            budget[3 + d] -=
                (gas_.implicitCoefficient[celli]*U[celli][d]
               - gas_.explicitSource[3*celli + d])*v;
        }
    }
    sumOverRanks(comm_, budget, 7);
    const double residual = std::sqrt
    (
        sqr(budget[0] + budget[3]) + sqr(budget[1] + budget[4])
      + sqr(budget[2] + budget[5])
    );
    Info<< setprecision(16) << "momentumBudget particles ("
        << budget[0] << ' ' << budget[1] << ' ' << budget[2] << ") gas ("
        << budget[3] << ' ' << budget[4] << ' ' << budget[5]
        << ") sumOfMagnitudes " << budget[6] << " relativeResidual "
        << (budget[6] > 0 ? residual/budget[6] : residual)
        << setprecision(6) << nl;
    exchangeSeconds_ += secondsSince(start);

    ++steps_;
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
                // from the forces of the previous setup or step).
                dem_->run(0, true);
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
        demSeconds_ += secondsSince(start);
    }
    if (demStepsPerSnapshot_ > 0 && demStepsDone_ % demStepsPerSnapshot_ == 0)
    {
        writeSnapshot();
    }
}


void Foam::particleCoupling::printTimings
(
    const scalar totalSeconds
) const
{
    const scalar steps = max(scalar(steps_), scalar(1));
    const scalar cfd =
        totalSeconds - exchangeSeconds_ - demSeconds_ - outputSeconds_;
    Info<< "timing per CFD step [ms] over " << steps_ << " steps: total "
        << 1e3*totalSeconds/steps << " cfd " << 1e3*cfd/steps
        << " dem " << 1e3*demSeconds_/steps << " exchange "
        << 1e3*exchangeSeconds_/steps << " output "
        << 1e3*outputSeconds_/steps << nl;
}

// ************************************************************************* //
