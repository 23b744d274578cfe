/*---------------------------------------------------------------------------*\
Class
    Foam::particleForcesDump

Description
    The per-particle drag of every coupling step as text, one file per rank
    (couplingProperties particleForcesFile): t [s], id, beta [kg/s] and the
    drag beta (u(x_i) - v_i) [N], at full precision, for the checks that
    compare ranks and runs particle by particle.

SourceFiles
    particleForcesDump.C

\*---------------------------------------------------------------------------*/

#ifndef particleForcesDump_H
#define particleForcesDump_H

#include "fileName.H"

#include <fstream>

#include "coupling/ParticleBatch.hpp"
#include "coupling/ParticleCellExchange.hpp"

namespace Foam
{

class particleForcesDump
{
    std::ofstream out_;

public:

    //- Opens `file`: appended to when `resume` (a resumed run continues
    //  it), otherwise new. A FatalError names the file if it cannot be.
    particleForcesDump(const fileName& file, const bool resume);

    //- The lines of this rank's particles at time t [s]
    void write
    (
        const double t,
        const ::ligfoam::coupling::ParticleBatch& particles,
        const ::ligfoam::coupling::ParticleFluidForces& forces
    );
};

} // End namespace Foam

#endif
