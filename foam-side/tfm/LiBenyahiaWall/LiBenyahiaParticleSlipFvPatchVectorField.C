/*---------------------------------------------------------------------------*\
  ligfoam: Li & Benyahia's (2012) partial slip for the solids velocity.
  GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "LiBenyahiaParticleSlipFvPatchVectorField.H"
#include "solidsPhaseOfPatch.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        LiBenyahiaParticleSlipFvPatchVectorField
    );
}


// partialSlip's (patch, internalField) constructor leaves refValue unset (the
// reason for ligfoamJohnsonJacksonParticleSlip): the no-slip reference here.
Foam::LiBenyahiaParticleSlipFvPatchVectorField::
LiBenyahiaParticleSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF)
{
    refValue() = Zero;
}


Foam::LiBenyahiaParticleSlipFvPatchVectorField::
LiBenyahiaParticleSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    coefficients_(dict)
{
    refValue() = Zero;
    fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
}


Foam::LiBenyahiaParticleSlipFvPatchVectorField::
LiBenyahiaParticleSlipFvPatchVectorField
(
    const LiBenyahiaParticleSlipFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    coefficients_(ptf.coefficients_)
{}


Foam::LiBenyahiaParticleSlipFvPatchVectorField::
LiBenyahiaParticleSlipFvPatchVectorField
(
    const LiBenyahiaParticleSlipFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    coefficients_(ptf.coefficients_)
{}


Foam::LiBenyahiaParticleSlipFvPatchVectorField::
LiBenyahiaParticleSlipFvPatchVectorField
(
    const LiBenyahiaParticleSlipFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    coefficients_(ptf.coefficients_)
{}


void Foam::LiBenyahiaParticleSlipFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const phaseModel& phase = solidsPhaseOfPatch(db(), internalField().group());
    const scalarField& alpha =
        patch().lookupPatchField<volScalarField, scalar>(phase.volScalarField::name());
    const scalarField& gs0 =
        patch().lookupPatchField<volScalarField, scalar>(IOobject::groupName("gs0", phase.name()));
    const scalarField& nu =
        patch().lookupPatchField<volScalarField, scalar>(IOobject::groupName("nut", phase.name()));
    const scalarField& nuFric =
        patch().lookupPatchField<volScalarField, scalar>(IOobject::groupName("nuFric", phase.name()));
    const scalarField& Theta =
        patch().lookupPatchField<volScalarField, scalar>(IOobject::groupName("Theta", phase.name()));
    const scalar alphaMax = packingLimitOfPhase(db(), phase);

    // the slip on a stationary wall is the face's (tangential) velocity
    const scalarField phi(coefficients_.specularity(mag(*this), Theta));

    // as v1912's JJ: the kinetic part of the viscosity carries the collisional wall stress
    const scalarField c
    (
        constant::mathematical::pi*alpha*gs0*phi*sqrt(3*Theta)
       /max(6*(nu - nuFric)*alphaMax, SMALL)
    );

    valueFraction() = c/(c + patch().deltaCoeffs());

    partialSlipFvPatchVectorField::updateCoeffs();
}


void Foam::LiBenyahiaParticleSlipFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    coefficients_.write(os);
    writeEntry("value", os);
}


// ************************************************************************* //
