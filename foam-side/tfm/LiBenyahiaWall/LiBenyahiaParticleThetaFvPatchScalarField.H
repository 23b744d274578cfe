/*---------------------------------------------------------------------------*\
  ligfoam: Li & Benyahia's (2012) granular-temperature wall condition.
  GPL-3.0-or-later, as OpenFOAM.
-------------------------------------------------------------------------------
Class
    Foam::LiBenyahiaParticleThetaFvPatchScalarField

Description
    Johnson & Jackson's flux balance for the granular temperature, as v1912's
    JohnsonJacksonParticleTheta writes it (a mixed condition: generation by
    the slip pi sqrt(3) phi alpha rho g0 sqrt(Theta) |U|^2 / (6 alphaMax)
    against dissipation pi sqrt(3) (1 - e_w^2) alpha rho g0 Theta^1.5
    / (4 alphaMax)), with the specularity phi of each face from its slip after
    Li & Benyahia (analysis/LiBenyahia.hpp), as MFIX's BC_JJ_M.  The
    dissipation keeps its form: only the specularity varies.

Usage
    The entries of ligfoamLiBenyahiaParticleSlip (wallFrictionCoefficient,
    restitutionCoefficient, optional specularityAtZeroSlip), and value; the
    same on the same patch.  Load with \c libs ("libligfoamTfmLiBenyahia.so").

SourceFiles
    LiBenyahiaParticleThetaFvPatchScalarField.C
\*---------------------------------------------------------------------------*/

#ifndef ligfoamLiBenyahiaParticleThetaFvPatchScalarField_H
#define ligfoamLiBenyahiaParticleThetaFvPatchScalarField_H

#include "mixedFvPatchFields.H"
#include "LiBenyahiaWallCoefficients.H"

namespace Foam
{

class LiBenyahiaParticleThetaFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    LiBenyahiaWallCoefficients coefficients_;

public:

    TypeName("ligfoamLiBenyahiaParticleTheta");

    LiBenyahiaParticleThetaFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&
    );

    LiBenyahiaParticleThetaFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const dictionary&
    );

    LiBenyahiaParticleThetaFvPatchScalarField
    (
        const LiBenyahiaParticleThetaFvPatchScalarField&,
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const fvPatchFieldMapper&
    );

    LiBenyahiaParticleThetaFvPatchScalarField
    (
        const LiBenyahiaParticleThetaFvPatchScalarField&
    );

    LiBenyahiaParticleThetaFvPatchScalarField
    (
        const LiBenyahiaParticleThetaFvPatchScalarField&,
        const DimensionedField<scalar, volMesh>&
    );

    virtual tmp<fvPatchScalarField> clone() const
    {
        return tmp<fvPatchScalarField>
        (
            new LiBenyahiaParticleThetaFvPatchScalarField(*this)
        );
    }

    virtual tmp<fvPatchScalarField> clone
    (
        const DimensionedField<scalar, volMesh>& iF
    ) const
    {
        return tmp<fvPatchScalarField>
        (
            new LiBenyahiaParticleThetaFvPatchScalarField(*this, iF)
        );
    }

    virtual void updateCoeffs();

    virtual void write(Ostream&) const;
};

}  // namespace Foam

#endif
