/*---------------------------------------------------------------------------*\
  ligfoam: Li & Benyahia's (2012) granular-temperature wall condition.
  GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "LiBenyahiaParticleThetaFvPatchScalarField.H"
#include "solidsPhaseOfPatch.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        LiBenyahiaParticleThetaFvPatchScalarField
    );
}


Foam::LiBenyahiaParticleThetaFvPatchScalarField::
LiBenyahiaParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF)
{}


Foam::LiBenyahiaParticleThetaFvPatchScalarField::
LiBenyahiaParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    coefficients_(dict)
{
    fvPatchScalarField::operator=(scalarField("value", dict, p.size()));
    refValue() = *this;
    refGrad() = Zero;
    valueFraction() = Zero;
}


Foam::LiBenyahiaParticleThetaFvPatchScalarField::
LiBenyahiaParticleThetaFvPatchScalarField
(
    const LiBenyahiaParticleThetaFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    coefficients_(ptf.coefficients_)
{}


Foam::LiBenyahiaParticleThetaFvPatchScalarField::
LiBenyahiaParticleThetaFvPatchScalarField
(
    const LiBenyahiaParticleThetaFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    coefficients_(ptf.coefficients_)
{}


Foam::LiBenyahiaParticleThetaFvPatchScalarField::
LiBenyahiaParticleThetaFvPatchScalarField
(
    const LiBenyahiaParticleThetaFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    coefficients_(ptf.coefficients_)
{}


void Foam::LiBenyahiaParticleThetaFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const phaseModel& phase = solidsPhaseOfPatch(db(), internalField().group());
    const scalarField& alpha =
        patch().lookupPatchField<volScalarField, scalar>(phase.volScalarField::name());
    const vectorField& U =
        patch().lookupPatchField<volVectorField, vector>(IOobject::groupName("U", phase.name()));
    const scalarField& gs0 =
        patch().lookupPatchField<volScalarField, scalar>(IOobject::groupName("gs0", phase.name()));
    const scalarField& kappa =
        patch().lookupPatchField<volScalarField, scalar>(IOobject::groupName("kappa", phase.name()));
    const scalarField Theta(patchInternalField());
    const scalar alphaMax = packingLimitOfPhase(db(), phase);

    const scalarField magSqrU(magSqr(U));
    const scalarField phi(coefficients_.specularity(sqrt(magSqrU), Theta));
    const scalar pi = constant::mathematical::pi;
    const scalar ew = coefficients_.wallRestitution;

    if (ew < 1)
    {
        // Theta at which the slip's generation balances the collisions' dissipation
        refValue() = (2.0/3.0)*phi*magSqrU/(1 - sqr(ew));
        refGrad() = Zero;
        const scalarField c
        (
            pi*alpha*gs0*(1 - sqr(ew))*sqrt(3*Theta)/max(4*kappa*alphaMax, SMALL)
        );
        valueFraction() = c/(c + patch().deltaCoeffs());
    }
    else
    {
        // elastic wall: no dissipation, the generation is a fixed flux
        refValue() = Zero;
        refGrad() =
            pos0(alpha - SMALL)*pi*phi*alpha*gs0*sqrt(3*Theta)*magSqrU
           /max(6*kappa*alphaMax, SMALL);
        valueFraction() = Zero;
    }

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::LiBenyahiaParticleThetaFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    coefficients_.write(os);
    writeEntry("value", os);
}


// ************************************************************************* //
