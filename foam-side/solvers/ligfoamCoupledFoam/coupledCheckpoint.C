#include "coupledCheckpoint.H"

#include "OSspecific.H"
#include "Pstream.H"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

Foam::fileName Foam::checkpointDirectory(const Time& runTime)
{
    return runTime.globalPath()/"checkpoint";
}


Foam::coupledCheckpoint Foam::readLatestCheckpoint(const Time& runTime)
{
    const fileName file(checkpointDirectory(runTime)/"latest.json");
    std::ifstream in(file);
    if (!in)
    {
        FatalErrorInFunction
            << "-resume: no checkpoint " << file << " (a run takes one at"
            << " field writes, once per couplingProperties checkpointInterval"
            << " or at every write if it is 0, and at its last step; without"
            << " one, start the run again without -resume)"
            << exit(FatalError);
    }
    coupledCheckpoint c;
    try
    {
        const nlohmann::json j = nlohmann::json::parse(in);
        c.time = j.at("time").get<double>();
        c.timeName = word(j.at("timeName").get<std::string>());
        c.timeIndex = label(j.at("timeIndex").get<long long>());
        c.demRestart = j.at("demRestart").get<std::string>();
        c.snapshotFrames = j.at("snapshotFrames").get<std::int64_t>();
        c.nProcs = label(j.at("nProcs").get<long long>());
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "-resume: checkpoint " << file << " is not readable: "
            << e.what() << exit(FatalError);
    }
    if (c.nProcs != Pstream::nProcs())
    {
        FatalErrorInFunction
            << "-resume: the checkpoint " << file << " at t = " << c.timeName
            << " was written by " << c.nProcs << " ranks, this run has "
            << Pstream::nProcs() << "; resume with mpirun -np " << c.nProcs
            << (c.nProcs > 1 ? " ... -parallel" : " (serial)")
            << " (the fields are decomposed for it)" << exit(FatalError);
    }
    return c;
}


void Foam::writeLatestCheckpoint(const Time& runTime, const coupledCheckpoint& c)
{
    const fileName dir(checkpointDirectory(runTime));
    const nlohmann::json j =
    {
        {"time", c.time}, {"timeName", std::string(c.timeName)},
        {"timeIndex", c.timeIndex}, {"demRestart", c.demRestart},
        {"snapshotFrames", c.snapshotFrames}, {"nProcs", c.nProcs}
    };
    const std::string tmp(dir/"latest.json.tmp");
    {
        std::ofstream out(tmp);
        out << j.dump(2) << '\n';
        out.flush();
        if (!out)
        {
            FatalErrorInFunction
                << "cannot write the checkpoint " << tmp << exit(FatalError);
        }
    }
    if (std::rename(tmp.c_str(), std::string(dir/"latest.json").c_str()) != 0)
    {
        FatalErrorInFunction
            << "cannot rename " << tmp << " to latest.json" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::resumableTime::resumeAt(const coupledCheckpoint& c)
{
    setTime(instant(c.time, c.timeName), c.timeIndex);
    startTimeIndex_ = c.timeIndex;
    // The write index the uninterrupted run had reached at this time
    writeTimeIndex_ = label
    (
        ((value() - startTime_) + 0.5*deltaT_)/writeInterval_
    );
}

Foam::checkpointSchedule::checkpointSchedule
(
    const double interval,
    const double startTime,
    const coupledCheckpoint* resume
)
:
    interval_(interval),
    lastTime_(startTime)
{
    if (resume)
    {
        kept_.push_back(resume->demRestart);
    }
}


bool Foam::checkpointSchedule::due(const Time& runTime) const
{
    // Half a step of margin against the round-off of the accumulated time
    const double halfStep = 0.5*runTime.deltaTValue();
    const double t = runTime.value();
    const bool last = t > runTime.endTime().value() - halfStep;
    if (interval_ <= 0 || last)
    {
        return true;
    }
    return
        std::floor((t + halfStep)/interval_)
      > std::floor((lastTime_ + halfStep)/interval_);
}


std::vector<std::string> Foam::checkpointSchedule::keep
(
    const std::string& restart
)
{
    kept_.push_back(restart);
    std::vector<std::string> dropped;
    while (kept_.size() > 2)
    {
        dropped.push_back(kept_.front());
        kept_.pop_front();
    }
    return dropped;
}


// ************************************************************************* //
