#include "coupledCaseChecks.H"

#include "OSspecific.H"
#include "Time.H"
#include "fvcSurfaceIntegrate.H"

#include <cmath>
#include <stdexcept>

#include "cartesianMeshQuery.H"
#include "dem/SnapshotWriter.hpp"

namespace lc = ligfoam::coupling;
namespace ld = ligfoam::dem;

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

Foam::fileName Foam::inCaseDirectory(const Time& runTime, const fileName& file)
{
    fileName f(file);
    f.expand();
    // globalPath: the case, also when this rank runs in processorN
    return f.isAbsolute() ? f : runTime.globalPath()/f;
}


void Foam::checkMeshIsDemBox
(
    const lc::GridMeshQuery& mesh,
    const ld::BedBox& box
)
{
    const lc::AxisAlignedBox domain = mesh.domain();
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


lc::CouplingSchedule Foam::checkedSchedule
(
    const scalar cfdTimeStep,
    const double demTimeStep
)
{
    try
    {
        return lc::makeCouplingSchedule(cfdTimeStep, demTimeStep);
    }
    catch (const std::invalid_argument& e)
    {
        FatalErrorInFunction
            << "system/controlDict deltaT and constant/couplingProperties"
            << " dem.timeStep: " << e.what()
            << exit(FatalError);
    }
    return {};
}


std::int64_t Foam::checkedSnapshotSteps
(
    const lc::CouplingSettings& s,
    const lc::CouplingSchedule& schedule
)
{
    if (!(s.snapshotRate > 0))
    {
        return 0;
    }
    std::int64_t steps = 0;
    try
    {
        steps = ld::stepsBetweenSnapshots(s.snapshotRate, schedule.demTimeStep);
    }
    catch (const std::invalid_argument& e)
    {
        FatalErrorInFunction
            << "constant/couplingProperties snapshotRate: " << e.what()
            << exit(FatalError);
    }
    if (steps % schedule.demStepsPerCfdStep != 0)
    {
        FatalErrorInFunction
            << "constant/couplingProperties snapshotRate = "
            << s.snapshotRate << " Hz is every " << steps
            << " DEM steps, not a whole number of CFD steps of "
            << schedule.demStepsPerCfdStep << " DEM steps (deltaT "
            << schedule.cfdTimeStep << " s); choose a rate whose period"
            << " is a multiple of deltaT"
            << exit(FatalError);
    }
    return steps;
}


void Foam::checkCoupledCase
(
    const fvMesh& mesh,
    const couplingInput& input,
    const scalar cfdTimeStep,
    const bool resuming
)
{
    checkMeshIsDemBox(cartesianMeshQuery(mesh), input.dem.box);
    checkedSnapshotSteps
    (
        input.settings, checkedSchedule(cfdTimeStep, input.dem.timeStep)
    );
    const lc::CouplingSettings& s = input.settings;
    if (!resuming && s.particleSource == lc::ParticleSource::restart)
    {
        const fileName restart(inCaseDirectory(mesh.time(), s.restartFile));
        if (!isFile(restart))
        {
            FatalErrorInFunction
                << "constant/couplingProperties restartFile: the restart file "
                << restart
                << " does not exist (make a packed bed with ligfoam pack-bed)"
                << exit(FatalError);
        }
    }
}

void Foam::checkGasAfterStep
(
    const volVectorField& U,
    const volScalarField& p_rgh,
    const surfaceScalarField& phi,
    const volScalarField& voidfraction,
    const scalar maxCourant
)
{
    const fvMesh& mesh = U.mesh();
    const Time& runTime = mesh.time();
    label badCell = -1;
    forAll(U, celli)
    {
        const vector& u = U[celli];
        if
        (
            !std::isfinite(u.x()) || !std::isfinite(u.y())
         || !std::isfinite(u.z()) || !std::isfinite(p_rgh[celli])
        )
        {
            badCell = celli;
            break;
        }
    }
    // Interstitial Courant number 0.5 sum_f |phi_f| dt / (eps V) per cell
    const scalarField courant
    (
        0.5*fvc::surfaceSum(mag(phi))().primitiveField()*runTime.deltaTValue()
       /(mesh.V().field()*voidfraction.primitiveField())
    );
    label worstCell = -1;
    scalar worst = -1;
    forAll(courant, celli)
    {
        if (courant[celli] > worst)
        {
            worst = courant[celli];
            worstCell = celli;
        }
    }

    // The rank of the first failure reports its cell centre to all.
    const bool nonFinite = badCell >= 0;
    const bool tooFast = worst > maxCourant;
    const label reporter = returnReduce
    (
        (nonFinite || tooFast) ? Pstream::myProcNo() : Pstream::nProcs(),
        minOp<label>()
    );
    if (reporter < Pstream::nProcs())
    {
        const bool mine = reporter == Pstream::myProcNo();
        const label at = mine ? (nonFinite ? badCell : worstCell) : -1;
        const vector centre = returnReduce
        (
            mine ? mesh.C()[at] : vector::zero, sumOp<vector>()
        );
        const bool anyNonFinite = returnReduce(nonFinite, orOp<bool>());
        const scalar globalWorst = returnReduce(worst, maxOp<scalar>());
        FatalErrorInFunction
            << "step " << runTime.timeIndex() << " (t = " << runTime.timeName()
            << " s): "
            << (
                   anyNonFinite
                 ? "the gas velocity or pressure is not finite (NaN or Inf)"
                 : "the gas Courant number exceeds maxCourant"
               )
            << " in the cell at " << centre << " (rank " << reporter << ')';
        if (!anyNonFinite)
        {
            FatalError
                << ": Courant " << globalWorst << " > maxCourant "
                << maxCourant << " (constant/couplingProperties); reduce"
                << " deltaT (a whole number of DEM steps)";
        }
        FatalError
            << ". Nothing of this step was written; the last checkpoint"
            << " (checkpoint/latest.json) is intact"
            << exit(FatalError);
    }
}


// ************************************************************************* //
