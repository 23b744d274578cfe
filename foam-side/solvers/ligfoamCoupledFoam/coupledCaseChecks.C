#include "coupledCaseChecks.H"

#include "OSspecific.H"
#include "Time.H"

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

// ************************************************************************* //
