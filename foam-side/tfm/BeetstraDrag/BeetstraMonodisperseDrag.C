/*---------------------------------------------------------------------------*\
  ligfoam: Beetstra drag for twoPhaseEulerFoam (OpenFOAM v1912).
  GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "BeetstraMonodisperseDrag.H"
#include "phasePair.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(BeetstraMonodisperse, 0);
    addToRunTimeSelectionTable(dragModel, BeetstraMonodisperse, dictionary);
}
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::scalar Foam::dragModels::BeetstraMonodisperse::F
(
    const scalar phi,
    const scalar Re
)
{
    const scalar eps = 1 - phi;
    const scalar eps2 = eps*eps;
    const scalar viscous = 10*phi/eps2 + eps2*(1 + 1.5*std::sqrt(phi));

    if (Re <= 0)
    {
        // Stokes limit: Re*Re^-0.343 -> 0 and the denominator -> infinity
        return viscous;
    }

    const scalar numerator = 1/eps + 3*eps*phi + 8.4*std::pow(Re, -0.343);
    const scalar denominator =
        1 + std::pow(10.0, 3*phi)*std::pow(Re, -0.5*(1 + 4*phi));

    return viscous + 0.413*Re/(24*eps2)*numerator/denominator;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModels::BeetstraMonodisperse::BeetstraMonodisperse
(
    const dictionary& dict,
    const phasePair& pair,
    const bool registerObject
)
:
    dragModel(dict, pair, registerObject),
    residualRe_("residualRe", dimless, dict)
{
    if (residualRe_.value() < 0)
    {
        FatalIOErrorInFunction(dict)
            << "drag model " << typeName << " for " << pair.name()
            << ": residualRe = " << residualRe_.value()
            << " is not allowed; it must be >= 0 (e.g. 1e-3)."
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::dragModels::BeetstraMonodisperse::CdRe() const
{
    const volScalarField eps
    (
        max(pair_.continuous(), pair_.continuous().residualAlpha())
    );
    const volScalarField Re(max(eps*pair_.Re(), residualRe_));

    tmp<volScalarField> tCdRe
    (
        new volScalarField
        (
            IOobject
            (
                IOobject::groupName("CdRe", pair_.name()),
                pair_.phase1().mesh().time().timeName(),
                pair_.phase1().mesh()
            ),
            pair_.phase1().mesh(),
            dimensionedScalar(dimless, Zero)
        )
    );
    volScalarField& CdRe = tCdRe.ref();

    // phi = 1 - eps, consistent with the bounded eps
    scalarField& CdReI = CdRe.primitiveFieldRef();
    forAll(CdReI, celli)
    {
        const scalar e = eps[celli];
        CdReI[celli] = 24*e*F(1 - e, Re[celli]);
    }

    volScalarField::Boundary& CdReB = CdRe.boundaryFieldRef();
    forAll(CdReB, patchi)
    {
        scalarField& pCdRe = CdReB[patchi];
        const scalarField& pEps = eps.boundaryField()[patchi];
        const scalarField& pRe = Re.boundaryField()[patchi];
        forAll(pCdRe, facei)
        {
            pCdRe[facei] = 24*pEps[facei]*F(1 - pEps[facei], pRe[facei]);
        }
    }

    return tCdRe;
}


// ************************************************************************* //
