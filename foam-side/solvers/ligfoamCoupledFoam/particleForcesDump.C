#include "particleForcesDump.H"

#include "error.H"

#include <fmt/format.h>

#include <string>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleForcesDump::particleForcesDump
(
    const fileName& file,
    const bool resume
)
:
    out_(file, resume ? std::ios::app : std::ios::trunc)
{
    if (!out_)
    {
        FatalErrorInFunction
            << "constant/couplingProperties particleForcesFile: cannot write "
            << file << exit(FatalError);
    }
    out_ << "# t [s], id, beta [kg/s], drag beta (u(x) - v) [N]\n";
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleForcesDump::write
(
    const double t,
    const ::ligfoam::coupling::ParticleBatch& particles,
    const ::ligfoam::coupling::ParticleFluidForces& forces
)
{
    std::string out;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const double beta = forces.dragCoefficient[i];
        out += fmt::format("{:.9g} {} {:.17g}", t, particles.id[i], beta);
        for (int d = 0; d < 3; ++d)
        {
            out += fmt::format
            (
                " {:.17g}",
                beta
               *(forces.fluidVelocity[3*i + d] - particles.velocity[3*i + d])
            );
        }
        out += '\n';
    }
    out_ << out << std::flush;
}


// ************************************************************************* //
