/*---------------------------------------------------------------------------*\
Class
    Foam::particleSnapshots

Description
    The coupled run's particle snapshots (dem-side SnapshotWriter: HDF5 and
    its XDMF sidecar, docs/snapshot-schema.md) on their schedule: a frame
    every demStepsPerSnapshot DEM steps counted from t = 0, so a resumed run
    writes the frames of the uninterrupted one. A resumed run continues the
    file after the checkpoint's frames.

SourceFiles
    particleSnapshots.C

\*---------------------------------------------------------------------------*/

#ifndef particleSnapshots_H
#define particleSnapshots_H

#include "fileName.H"

#include <mpi.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "coupling/CouplingSchedule.hpp"
#include "coupling/ParticleBatch.hpp"
#include "couplingPropertiesReader.H"

namespace ligfoam
{
namespace dem
{
class SnapshotWriter;
}
}

namespace Foam
{

class particleSnapshots
{
    // Private data

        std::unique_ptr<::ligfoam::dem::SnapshotWriter> writer_;
        const std::int64_t demStepsPerSnapshot_;

public:

    // Constructors

        //- A new `file` (`caseJson`: the provenance of the run, `bedSize`
        //  [m]), or, with `resumeFrames` >= 0, `file` continued after that
        //  many frames. A FatalError names the file if it cannot be.
        particleSnapshots
        (
            MPI_Comm comm,
            const fileName& file,
            const std::int64_t demStepsPerSnapshot,
            const std::string& caseJson,
            const std::array<double, 3>& bedSize,
            const std::int64_t resumeFrames
        );

        ~particleSnapshots();


    // Member Functions

        //- Whether the frame of the absolute DEM step `demStep` is due
        bool dueAt(const std::int64_t demStep) const
        {
            return demStep % demStepsPerSnapshot_ == 0;
        }

        //- Appends a frame (collective: every rank, with its particles)
        void write
        (
            const double time,
            const std::int64_t demStep,
            const ::ligfoam::coupling::ParticleBatch& local
        );

        std::int64_t frameCount() const;
};


//- What the snapshots are of, for their readers (the file's case JSON): the
//  solver, the case directory `casePath`, the steps, the particles, their
//  contacts and the gas
std::string snapshotProvenance
(
    const couplingInput& input,
    const ::ligfoam::coupling::CouplingSchedule& schedule,
    const std::int64_t particleCount,
    const fileName& casePath
);

} // End namespace Foam

#endif
