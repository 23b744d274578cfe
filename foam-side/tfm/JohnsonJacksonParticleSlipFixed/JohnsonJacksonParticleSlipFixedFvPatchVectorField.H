/*---------------------------------------------------------------------------*\
  ligfoam: OpenFOAM v1912's JohnsonJacksonParticleSlip with refValue set.
  GPL-3.0-or-later, as OpenFOAM.
-------------------------------------------------------------------------------
Class
    Foam::JohnsonJacksonParticleSlipFixedFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    Johnson & Jackson partial slip for the particulate velocity, exactly
    OpenFOAM v1912's JohnsonJacksonParticleSlip (same dictionary, same
    valueFraction = c/(c + deltaCoeffs) with c = h_JJ), with one fix: v1912
    constructs it through partialSlip's (patch, internalField) constructor,
    which leaves refValue uninitialised, and JohnsonJacksonParticleSlip never
    sets it, so the wall value valueFraction*refValue + ... is computed from
    whatever memory held.  On the 45 x 60 x 3 bed this gave a floating point
    exception in the second time step (the same case with slip side walls
    ran); here refValue is zero, the no-slip reference of partialSlip.

Usage
    \table
        Property               | Description               | Required | Default
        specularityCoefficient | specularity, 0 to 1       | yes      |
        value                  | initial patch value       | yes      |
    \endtable

    \verbatim
    sideWalls
    {
        type                    ligfoamJohnsonJacksonParticleSlip;
        specularityCoefficient  0.005;
        value                   uniform (0 0 0);
    }
    \endverbatim

    Load with \c libs ("libligfoamTfmJohnsonJackson.so"); kineticTheory only
    (it looks up gs0, nut, nuFric of the solids phase, as the original).

SourceFiles
    JohnsonJacksonParticleSlipFixedFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef JohnsonJacksonParticleSlipFixedFvPatchVectorField_H
#define JohnsonJacksonParticleSlipFixedFvPatchVectorField_H

#include "JohnsonJacksonParticleSlipFvPatchVectorField.H"

namespace Foam
{

class JohnsonJacksonParticleSlipFixedFvPatchVectorField
:
    public JohnsonJacksonParticleSlipFvPatchVectorField
{
public:

    //- Runtime type information
    TypeName("ligfoamJohnsonJacksonParticleSlip");


    // Constructors

        //- Construct from patch and internal field
        JohnsonJacksonParticleSlipFixedFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        JohnsonJacksonParticleSlipFixedFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        JohnsonJacksonParticleSlipFixedFvPatchVectorField
        (
            const JohnsonJacksonParticleSlipFixedFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        JohnsonJacksonParticleSlipFixedFvPatchVectorField
        (
            const JohnsonJacksonParticleSlipFixedFvPatchVectorField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new JohnsonJacksonParticleSlipFixedFvPatchVectorField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        JohnsonJacksonParticleSlipFixedFvPatchVectorField
        (
            const JohnsonJacksonParticleSlipFixedFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new JohnsonJacksonParticleSlipFixedFvPatchVectorField(*this, iF)
            );
        }
};

} // End namespace Foam

#endif

// ************************************************************************* //
