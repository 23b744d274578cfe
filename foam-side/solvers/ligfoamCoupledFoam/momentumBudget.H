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

#include <mpi.h>

#include <cmath>

namespace Foam
{

struct momentumBudget
{
    double particleDrag[3] = {0, 0, 0};
    double gasSource[3] = {0, 0, 0};
    double sumOfMagnitudes = 0;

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
