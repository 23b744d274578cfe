#include "particleSnapshots.H"

#include "error.H"

#include <exception>

#include <nlohmann/json.hpp>

#include "dem/DemParameterTable.hpp"
#include "dem/SnapshotWriter.hpp"

namespace ld = ligfoam::dem;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleSnapshots::particleSnapshots
(
    MPI_Comm comm,
    const fileName& file,
    const std::int64_t demStepsPerSnapshot,
    const std::string& caseJson,
    const std::array<double, 3>& bedSize,
    const std::int64_t resumeFrames
)
:
    demStepsPerSnapshot_(demStepsPerSnapshot)
{
    try
    {
        if (resumeFrames >= 0)
        {
            writer_ = std::make_unique<ld::SnapshotWriter>
            (
                comm, std::string(file),
                ld::SnapshotWriter::Resume{resumeFrames}
            );
        }
        else
        {
            writer_ = std::make_unique<ld::SnapshotWriter>
            (
                comm, std::string(file), caseJson, bedSize
            );
        }
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "particle snapshots " << file << ": " << e.what()
            << exit(FatalError);
    }
}


Foam::particleSnapshots::~particleSnapshots() = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleSnapshots::write
(
    const double time,
    const std::int64_t demStep,
    const ::ligfoam::coupling::ParticleBatch& local
)
{
    writer_->writeFrame(time, demStep, local);
}


std::int64_t Foam::particleSnapshots::frameCount() const
{
    return writer_->frameCount();
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::string Foam::snapshotProvenance
(
    const couplingInput& input,
    const ::ligfoam::coupling::CouplingSchedule& schedule,
    const std::int64_t particleCount,
    const fileName& casePath
)
{
    const ::ligfoam::coupling::CouplingSettings& s = input.settings;
    nlohmann::json provenance
    {
        {"solver", "ligfoamCoupledFoam"},
        {"case", std::string(casePath)},
        {"frozenParticles", bool(s.frozenParticles)},
        {"cfdTimeStep", schedule.cfdTimeStep},
        {"demTimeStep", schedule.demTimeStep},
        {"particleCount", particleCount},
        {"contactModel", ld::contactModelName(input.dem.contactModel)},
        {"restitution", input.dem.restitution},
        {"frictionCoefficient", input.dem.frictionCoefficient},
        {"wallRestitution", ld::wallRestitution(input.dem)},
        {"wallFrictionCoefficient", ld::wallFrictionCoefficient(input.dem)},
        {"particleDiameter", input.dem.particleDiameter},
        {"particleDensity", input.dem.particleDensity},
        {"gasDensity", s.drag.gas.density},
        {"gasDynamicViscosity", s.drag.gas.dynamicViscosity},
        {"dragModel", std::string(s.drag.law->name())}
    };
    if (!input.dem.sizeClasses.empty())
    {
        // a distribution: [diameter, mass fraction] per class (particleDiameter is unused)
        for (const auto& c : input.dem.sizeClasses)
        {
            provenance["sizeClasses"].push_back({c.diameter, c.massFraction});
        }
    }
    return provenance.dump();
}


// ************************************************************************* //
