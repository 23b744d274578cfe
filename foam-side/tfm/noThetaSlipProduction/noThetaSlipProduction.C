/*---------------------------------------------------------------------------*\
  ligfoam: see noThetaSlipProduction.H. GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "noThetaSlipProduction.H"
#include "addToRunTimeSelectionTable.H"
#include "dragModel.H"
#include "fvmSup.H"
#include "mathematicalConstants.H"
#include "twoPhaseSystem.H"

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(ligfoamNoThetaSlipProduction, 0);
    addToRunTimeSelectionTable(option, ligfoamNoThetaSlipProduction, dictionary);
}
}


Foam::fv::ligfoamNoThetaSlipProduction::ligfoamNoThetaSlipProduction
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, dict, mesh),
    phaseName_(coeffs_.get<word>("phase")),
    residualAlpha_(coeffs_.get<scalar>("residualAlpha"))
{
    fieldNames_.setSize(1, IOobject::groupName("Theta", phaseName_));
    applied_.setSize(1, false);
}


void Foam::fv::ligfoamNoThetaSlipProduction::addSup
(
    const volScalarField& alpha,
    const volScalarField& rho,
    fvMatrix<scalar>& eqn,
    const label
)
{
    // kineticTheoryModel::correct()'s J2, term for term (its ThetaSmall is 1e-6)
    const twoPhaseSystem& fluid = mesh_.lookupObject<twoPhaseSystem>("phaseProperties");
    const phaseModel& phase = fluid.phase1().name() == phaseName_ ? fluid.phase1() : fluid.phase2();
    if (phase.name() != phaseName_)
    {
        FatalErrorInFunction
            << "fvOption " << name_ << ": phase " << phaseName_ << " is not one of "
            << fluid.phase1().name() << " and " << fluid.phase2().name() << exit(FatalError);
    }
    const volScalarField& Theta = eqn.psi();
    const scalar sqrtPi = sqrt(constant::mathematical::pi);
    const dimensionedScalar ThetaSmall("ThetaSmall", Theta.dimensions(), 1.0e-6);
    const dimensionedScalar ThetaSmallSqrt(sqrt(ThetaSmall));
    const volScalarField beta
    (
        fluid.lookupSubModel<dragModel>(phase, fluid.otherPhase(phase)).K()
    );
    const tmp<volScalarField> tda(phase.d());
    const volScalarField J2
    (
        0.25*sqr(beta)*tda()*magSqr(phase.U() - fluid.otherPhase(phase).U())
       /(
           max(alpha, residualAlpha_)*rho
          *sqrtPi*(sqrt(Theta) + ThetaSmallSqrt)
        )
    );
    eqn -= fvm::Sp(J2/(Theta + ThetaSmall), Theta);
}


bool Foam::fv::ligfoamNoThetaSlipProduction::read(const dictionary& dict)
{
    if (option::read(dict))
    {
        phaseName_ = coeffs_.get<word>("phase");
        residualAlpha_ = coeffs_.get<scalar>("residualAlpha");
        return true;
    }
    return false;
}
