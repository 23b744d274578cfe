/*---------------------------------------------------------------------------*\
  ligfoam: OpenFOAM v1912's JohnsonJacksonParticleSlip with refValue set.
  GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "JohnsonJacksonParticleSlipFixedFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        JohnsonJacksonParticleSlipFixedFvPatchVectorField
    );
}


Foam::JohnsonJacksonParticleSlipFixedFvPatchVectorField::
JohnsonJacksonParticleSlipFixedFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(p, iF)
{
    refValue() = Zero;
}


Foam::JohnsonJacksonParticleSlipFixedFvPatchVectorField::
JohnsonJacksonParticleSlipFixedFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(p, iF, dict)
{
    refValue() = Zero;
}


Foam::JohnsonJacksonParticleSlipFixedFvPatchVectorField::
JohnsonJacksonParticleSlipFixedFvPatchVectorField
(
    const JohnsonJacksonParticleSlipFixedFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(ptf, p, iF, mapper)
{}


Foam::JohnsonJacksonParticleSlipFixedFvPatchVectorField::
JohnsonJacksonParticleSlipFixedFvPatchVectorField
(
    const JohnsonJacksonParticleSlipFixedFvPatchVectorField& ptf
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(ptf)
{}


Foam::JohnsonJacksonParticleSlipFixedFvPatchVectorField::
JohnsonJacksonParticleSlipFixedFvPatchVectorField
(
    const JohnsonJacksonParticleSlipFixedFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(ptf, iF)
{}


// ************************************************************************* //
