/*---------------------------------------------------------------------------*\
  ligfoam: Li & Benyahia's (2012) partial slip for the solids velocity.
  GPL-3.0-or-later, as OpenFOAM.
-------------------------------------------------------------------------------
Class
    Foam::LiBenyahiaParticleSlipFvPatchVectorField

Description
    Johnson & Jackson's partial slip, as ligfoamJohnsonJacksonParticleSlip
    applies it (valueFraction = c/(c + deltaCoeffs),
    c = pi alpha g0 phi sqrt(3 Theta) / (6 (nu - nuFric) alphaMax)), with the
    specularity phi of each face from its slip speed |U| relative to
    sqrt(3 Theta) after Li & Benyahia (analysis/LiBenyahia.hpp) instead of a
    constant: a wall whose particles stick at low slip and slide (Coulomb
    friction mu_w) at high slip.  Its parameters are the particle-wall friction
    and restitution, which the DEM also uses, not a fitted specularity.

Usage
    \table
        Property                | Description                 | Required | Default
        wallFrictionCoefficient | mu_w, > 0                   | yes      |
        restitutionCoefficient  | e_w, 0 to 1                 | yes      |
        specularityAtZeroSlip   | phi0, 0 to 1                | no       | their fit of k
        value                   | initial patch value         | yes      |
    \endtable
    \verbatim
    frontWall
    {
        type                     ligfoamLiBenyahiaParticleSlip;
        wallFrictionCoefficient  0.577;
        restitutionCoefficient   0.9;
        value                    uniform (0 0 0);
    }
    \endverbatim
    Load with \c libs ("libligfoamTfmLiBenyahia.so"); kineticTheory only (it
    looks up gs0, nut, nuFric and Theta of the solids phase, as v1912's JJ).
    Pair it with ligfoamLiBenyahiaParticleTheta on the same patch.

SourceFiles
    LiBenyahiaParticleSlipFvPatchVectorField.C
\*---------------------------------------------------------------------------*/

#ifndef ligfoamLiBenyahiaParticleSlipFvPatchVectorField_H
#define ligfoamLiBenyahiaParticleSlipFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"
#include "LiBenyahiaWallCoefficients.H"

namespace Foam
{

class LiBenyahiaParticleSlipFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    LiBenyahiaWallCoefficients coefficients_;

public:

    TypeName("ligfoamLiBenyahiaParticleSlip");

    LiBenyahiaParticleSlipFvPatchVectorField
    (
        const fvPatch&,
        const DimensionedField<vector, volMesh>&
    );

    LiBenyahiaParticleSlipFvPatchVectorField
    (
        const fvPatch&,
        const DimensionedField<vector, volMesh>&,
        const dictionary&
    );

    LiBenyahiaParticleSlipFvPatchVectorField
    (
        const LiBenyahiaParticleSlipFvPatchVectorField&,
        const fvPatch&,
        const DimensionedField<vector, volMesh>&,
        const fvPatchFieldMapper&
    );

    LiBenyahiaParticleSlipFvPatchVectorField
    (
        const LiBenyahiaParticleSlipFvPatchVectorField&
    );

    LiBenyahiaParticleSlipFvPatchVectorField
    (
        const LiBenyahiaParticleSlipFvPatchVectorField&,
        const DimensionedField<vector, volMesh>&
    );

    virtual tmp<fvPatchVectorField> clone() const
    {
        return tmp<fvPatchVectorField>
        (
            new LiBenyahiaParticleSlipFvPatchVectorField(*this)
        );
    }

    virtual tmp<fvPatchVectorField> clone
    (
        const DimensionedField<vector, volMesh>& iF
    ) const
    {
        return tmp<fvPatchVectorField>
        (
            new LiBenyahiaParticleSlipFvPatchVectorField(*this, iF)
        );
    }

    const LiBenyahiaWallCoefficients& coefficients() const
    {
        return coefficients_;
    }

    virtual void updateCoeffs();

    virtual void write(Ostream&) const;
};

}  // namespace Foam

#endif
