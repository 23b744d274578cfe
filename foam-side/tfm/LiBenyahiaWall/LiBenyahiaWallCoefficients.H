/*---------------------------------------------------------------------------*\
  ligfoam: the dictionary entries of the Li & Benyahia (2012) wall patches,
  read and checked once for both (the solids slip and the granular
  temperature).  GPL-3.0-or-later, as OpenFOAM.

  Entries:
    wallFrictionCoefficient  mu_w, particle-wall friction (> 0)       required
    restitutionCoefficient   e_w, particle-wall restitution (0 to 1)  required
    specularityAtZeroSlip    phi0 (0 to 1]; 0 or absent: the fit of k optional
  The maths: analysis/LiBenyahia.hpp.
\*---------------------------------------------------------------------------*/

#ifndef ligfoamLiBenyahiaWallCoefficients_H
#define ligfoamLiBenyahiaWallCoefficients_H

#include "dictionary.H"
#include "error.H"
#include "analysis/LiBenyahia.hpp"

#include <stdexcept>

namespace Foam
{

struct LiBenyahiaWallCoefficients
{
    scalar wallFriction = 0;
    scalar wallRestitution = 0;
    scalar givenSpecularityAtZeroSlip = 0;   // 0: from the fit
    ligfoam::analysis::LiBenyahiaWall wall;

    LiBenyahiaWallCoefficients() = default;

    explicit LiBenyahiaWallCoefficients(const dictionary& dict)
    :
        wallFriction(dict.get<scalar>("wallFrictionCoefficient")),
        wallRestitution(dict.get<scalar>("restitutionCoefficient")),
        givenSpecularityAtZeroSlip
        (
            dict.getOrDefault<scalar>("specularityAtZeroSlip", 0)
        )
    {
        try
        {
            wall = ligfoam::analysis::liBenyahiaWall
            (
                wallFriction, wallRestitution, givenSpecularityAtZeroSlip
            );
        }
        catch (const std::invalid_argument& e)
        {
            FatalIOErrorInFunction(dict)
                << "Li & Benyahia wall: " << e.what()
                << " (entries wallFrictionCoefficient, restitutionCoefficient"
                << ", specularityAtZeroSlip)" << exit(FatalIOError);
        }
    }

    // at full precision: a restart reads these back, and should go on with the same wall
    void write(Ostream& os) const
    {
        const int precision = os.precision(17);
        os.writeEntry("wallFrictionCoefficient", wallFriction);
        os.writeEntry("restitutionCoefficient", wallRestitution);
        if (givenSpecularityAtZeroSlip > 0)
        {
            os.writeEntry("specularityAtZeroSlip", givenSpecularityAtZeroSlip);
        }
        os.precision(precision);
    }

    // phi of each face for its slip speed and granular temperature
    tmp<scalarField> specularity
    (
        const scalarField& slipSpeed,
        const scalarField& Theta
    ) const
    {
        tmp<scalarField> tphi(new scalarField(slipSpeed.size()));
        scalarField& phi = tphi.ref();
        forAll(phi, facei)
        {
            phi[facei] = ligfoam::analysis::liBenyahiaSpecularity
            (
                slipSpeed[facei], Theta[facei], wall
            );
        }
        return tphi;
    }
};

}  // namespace Foam

#endif
