/*---------------------------------------------------------------------------*\
Class
    Foam::coupledCheckpoint

Description
    The checkpoint of a coupled run: everything needed to continue it after a
    crash (even kill -9) as if it had not stopped.

    A checkpoint is taken at field writes (controlDict writeInterval): at
    every one with couplingProperties checkpointInterval 0, else at the first
    write at or past each multiple of checkpointInterval, and at the last
    step (checkpointSchedule::due):
      - the gas: the OpenFOAM time directory itself (U, p_rgh, phi and
        voidfraction, which at that moment holds the previous step's void
        fraction: the old-time level the next step needs);
      - the particles: a LIGGGHTS restart, checkpoint/dem-<time>.restart
        (written to .tmp, then renamed);
      - the coupling: the time, time index and the number of particle
        snapshot frames written, in checkpoint/latest.json.
    latest.json is written last, to a temporary file renamed over the old
    one, so it always names a complete checkpoint: files written after it
    (a half-written time directory, frames past it) are ignored or dropped
    on resume. The two newest DEM restarts are kept.

    Resume: ligfoamCoupledFoam -resume continues from latest.json. With the
    same number of ranks the resumed run is bitwise the uninterrupted one:
    the uninterrupted run also re-runs the LIGGGHTS set-up after each
    checkpoint, as the resumed run must, and binary fields are exact (ascii
    fields are rounded to writePrecision digits, which the solver warns
    about).

SourceFiles
    coupledCheckpoint.C
\*---------------------------------------------------------------------------*/

#ifndef coupledCheckpoint_H
#define coupledCheckpoint_H

#include "Time.H"

#include <deque>

#include <cstdint>
#include <string>
#include <vector>

namespace Foam
{

struct coupledCheckpoint
{
    scalar time = 0;
    word timeName;
    label timeIndex = 0;
    //- File name in the checkpoint directory
    std::string demRestart;
    std::int64_t snapshotFrames = 0;
    label nProcs = 1;
};

//- <case>/checkpoint
fileName checkpointDirectory(const Time& runTime);

//- The last complete checkpoint of the case; FatalError naming the file if
//  there is none, it is unreadable, or it was written by another number of
//  ranks.
coupledCheckpoint readLatestCheckpoint(const Time& runTime);

//- Master only: writes latest.json atomically (temporary file, rename).
void writeLatestCheckpoint(const Time& runTime, const coupledCheckpoint& c);


//- When checkpoints are taken, and which DEM restarts are kept (the two
//  newest: latest.json names the newer, the older covers a stop while the
//  newer is written).
class checkpointSchedule
{
    // Private data

        //- couplingProperties checkpointInterval [s] (0: at every write)
        const double interval_;
        //- Time [s] of the last checkpoint, or of the start (fresh or
        //  resumed)
        double lastTime_;
        //- DEM restarts of the checkpoints kept (master)
        std::deque<std::string> kept_;

public:

        //- From `startTime`, or from the checkpoint `resume` (if not null),
        //  whose restart is then the first kept
        checkpointSchedule
        (
            const double interval,
            const double startTime,
            const coupledCheckpoint* resume
        );

        //- Whether this time's field write takes a checkpoint: every write
        //  (interval 0), the first write at or past the next multiple of the
        //  interval (on t from 0, so a resumed run keeps the schedule), and
        //  the last step's write.
        bool due(const Time& runTime) const;

        //- A checkpoint is being taken at `t` (every rank)
        void taken(const double t) { lastTime_ = t; }

        //- Master: `restart` was written; the restarts no longer kept
        std::vector<std::string> keep(const std::string& restart);
};


//- Time with one addition: continuing at a checkpoint. The write schedule
//  stays that of the original start time, so the resumed run writes (and
//  checkpoints) at the same times as an uninterrupted one would.
class resumableTime
:
    public Time
{
public:

    using Time::Time;

    void resumeAt(const coupledCheckpoint& c);
};

} // End namespace Foam

#endif
