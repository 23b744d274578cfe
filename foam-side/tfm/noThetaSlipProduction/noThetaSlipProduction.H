/*---------------------------------------------------------------------------*\
  ligfoam: an fvOption for twoPhaseEulerFoam (v1912) that takes the mean-slip production of
  granular temperature out of the kinetic theory's Theta equation.
  GPL-3.0-or-later, as OpenFOAM.

  v1912's kineticTheoryModel adds J2 = beta^2 d |U_s - U_g|^2 / (4 alpha rho sqrt(pi Theta)) to
  the Theta equation as the implicit source Sp(J2/(Theta + ThetaSmall)) Theta: Koch's (1990)
  production by the mean slip of particles in a Stokes-flow suspension. MFIX's Syamlal-O'Brien
  model (the paper's TFM) has no such term. This option adds the same term with the opposite
  sign, from the same fields at the same call (the Theta equation's own fvOptions), so the
  equation is v1912's without J2.

  Dictionary (system/fvOptions):
      noSlipProduction
      {
          type            ligfoamNoThetaSlipProduction;
          phase           particles;       // the phase with the kinetic theory
          residualAlpha   1e-4;            // its kineticTheoryCoeffs residualAlpha
      }
\*---------------------------------------------------------------------------*/
#ifndef ligfoamNoThetaSlipProduction_H
#define ligfoamNoThetaSlipProduction_H

#include "fvOption.H"

namespace Foam
{
namespace fv
{

class ligfoamNoThetaSlipProduction
:
    public option
{
    word phaseName_;
    scalar residualAlpha_;

public:

    TypeName("ligfoamNoThetaSlipProduction");

    ligfoamNoThetaSlipProduction
    (
        const word& name,
        const word& modelType,
        const dictionary& dict,
        const fvMesh& mesh
    );

    //- The Theta equation's source: minus v1912's J2 term
    virtual void addSup
    (
        const volScalarField& alpha,
        const volScalarField& rho,
        fvMatrix<scalar>& eqn,
        const label fieldi
    );

    virtual bool read(const dictionary& dict);
};

} // End namespace fv
} // End namespace Foam

#endif
