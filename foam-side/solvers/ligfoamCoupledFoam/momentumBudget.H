/*---------------------------------------------------------------------------*\
Struct
    Foam::momentumBudget

Description
    The drag's momentum budget of a coupling step: the drag on the particles
    sum_i F_d,i and the gas sources sum_c -(K u - S)_c V_c [N], built from the
    same beta, v and weights, so they cancel to round-off; sumOfMagnitudes
    sum_i |F_d,i| is the scale of the residual. Summed over the ranks in one
    reduction, printed as the "momentumBudget" line the validation reads.

\*---------------------------------------------------------------------------*/

#ifndef momentumBudget_H
#define momentumBudget_H

#include "Ostream.H"
#include "IOmanip.H"
#include "volFields.H"

#include <mpi.h>

#include <cmath>

#include "coupling/MeshQuery.hpp"
#include "coupling/ParticleBatch.hpp"
#include "coupling/ParticleCellExchange.hpp"

namespace Foam
{

struct momentumBudget
{
    double particleDrag[3] = {0, 0, 0};
    double gasSource[3] = {0, 0, 0};
    double sumOfMagnitudes = 0;

    //- This rank's budget: the drag beta_i (u(x_i) - v_i) of its DEM
    //  particles, and the gas sources of its cells at gas velocity U
    static momentumBudget ofDrag
    (
        const ::ligfoam::coupling::ParticleBatch& particles,
        const ::ligfoam::coupling::ParticleFluidForces& forces,
        const ::ligfoam::coupling::GasMomentumExchange& gas,
        const volVectorField& U,
        const ::ligfoam::coupling::MeshQuery& mesh
    )
    {
        momentumBudget budget;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            double magF2 = 0;
            for (int d = 0; d < 3; ++d)
            {
                const double f =
                    forces.dragCoefficient[i]
                   *(forces.fluidVelocity[3*i + d] - particles.velocity[3*i + d]);
                budget.particleDrag[d] += f;
                magF2 += f*f;
            }
            budget.sumOfMagnitudes += std::sqrt(magF2);
        }
        forAll(U, celli)
        {
            const double v = mesh.cellVolume(celli);
            for (direction d = 0; d < 3; ++d)
            {
                budget.gasSource[d] -=
                    (gas.implicitCoefficient[celli]*U[celli][d]
                   - gas.explicitSource[3*celli + d])*v;
            }
        }
        return budget;
    }

    //- Sum over the ranks of `comm` (one reduction of the 7 numbers)
    void sumOverRanks(MPI_Comm comm)
    {
        double all[7] =
        {
            particleDrag[0], particleDrag[1], particleDrag[2],
            gasSource[0], gasSource[1], gasSource[2], sumOfMagnitudes
        };
        MPI_Allreduce(MPI_IN_PLACE, all, 7, MPI_DOUBLE, MPI_SUM, comm);
        for (int d = 0; d < 3; ++d)
        {
            particleDrag[d] = all[d];
            gasSource[d] = all[3 + d];
        }
        sumOfMagnitudes = all[6];
    }

    //- |particles + gas| / sumOfMagnitudes (|particles + gas| if no drag)
    double relativeResidual() const
    {
        const double residual = std::sqrt
        (
            sqr(particleDrag[0] + gasSource[0])
          + sqr(particleDrag[1] + gasSource[1])
          + sqr(particleDrag[2] + gasSource[2])
        );
        return sumOfMagnitudes > 0 ? residual/sumOfMagnitudes : residual;
    }

    void print(Ostream& os) const
    {
        os  << setprecision(16) << "momentumBudget particles ("
            << particleDrag[0] << ' ' << particleDrag[1] << ' '
            << particleDrag[2] << ") gas (" << gasSource[0] << ' '
            << gasSource[1] << ' ' << gasSource[2]
            << ") sumOfMagnitudes " << sumOfMagnitudes << " relativeResidual "
            << relativeResidual() << setprecision(6) << nl;
    }
};

} // End namespace Foam

#endif
