/*---------------------------------------------------------------------------*\
  ligfoam: the check behind ligfoamTwoPhaseEulerFoam's `solveEnergy no`.
  GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#ifndef ligfoamIsothermalPhases_H
#define ligfoamIsothermalPhases_H

#include "rhoThermo.H"

namespace Foam
{
namespace ligfoam
{

// FatalIOError (naming pimpleDict, the phase, its thermophysicalProperties and
// what it has) unless T cannot change the flow: the phase's density constant
// (isochoric, psi = 0) and its transport `const` (mu and kappa fixed).
void requireIsothermalPhases
(
    const dictionary& pimpleDict,
    const rhoThermo& thermo1,
    const rhoThermo& thermo2
);

} // End namespace ligfoam
} // End namespace Foam

#endif
