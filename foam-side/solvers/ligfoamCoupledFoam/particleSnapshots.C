#include "particleSnapshots.H"

#include "error.H"

#include <exception>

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


// ************************************************************************* //
