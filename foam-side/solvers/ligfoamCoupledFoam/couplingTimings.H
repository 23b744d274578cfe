/*---------------------------------------------------------------------------*\
Struct
    Foam::couplingTimings

Description
    Wall time [s] per phase of the coupled steps, summed over the run, and
    its split per CFD step printed at the end: exchange (weights, void
    fraction, forces, budget), dem (the LIGGGHTS substeps), output (particle
    snapshots), writes (field writes) and checkpoints (with the LIGGGHTS
    set-ups each checkpoint and the start entail); cfd is what is left.

\*---------------------------------------------------------------------------*/

#ifndef couplingTimings_H
#define couplingTimings_H

#include "Ostream.H"
#include "label.H"
#include "scalar.H"

#include <fstream>
#include <string>

namespace Foam
{

struct couplingTimings
{
    double exchange = 0;
    double dem = 0;
    double output = 0;
    double writes = 0;
    double checkpoints = 0;
    label steps = 0;

    //- "timing per CFD step [ms] over N steps: total .. cfd .. dem .."
    void print(Ostream& os, const scalar totalSeconds) const
    {
        const scalar n = max(scalar(steps), scalar(1));
        const scalar cfd =
            totalSeconds - exchange - dem - output - writes - checkpoints;
        os  << "timing per CFD step [ms] over " << steps << " steps: total "
            << 1e3*totalSeconds/n << " cfd " << 1e3*cfd/n
            << " dem " << 1e3*dem/n << " exchange " << 1e3*exchange/n
            << " output " << 1e3*output/n << " writes " << 1e3*writes/n
            << " checkpoints " << 1e3*checkpoints/n << nl;
    }
};


//- This process's peak resident memory [MB] (VmHWM, Linux), -1 if unknown
inline double peakMemoryMB()
{
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
    {
        if (line.rfind("VmHWM:", 0) == 0)
        {
            return std::stod(line.substr(6))/1024.0;
        }
    }
    return -1;
}

} // End namespace Foam

#endif
