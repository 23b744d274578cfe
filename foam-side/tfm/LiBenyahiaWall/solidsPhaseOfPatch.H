/*---------------------------------------------------------------------------*\
  ligfoam: the solids phase of a kinetic-theory wall patch and its packing
  limit, as v1912's Johnson & Jackson patches look them up (once for both
  Li & Benyahia patches).  GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#ifndef ligfoamSolidsPhaseOfPatch_H
#define ligfoamSolidsPhaseOfPatch_H

#include "twoPhaseSystem.H"
#include "IOdictionary.H"

namespace Foam
{

// The phase whose field the patch belongs to (U.particles -> particles).
inline const phaseModel& solidsPhaseOfPatch
(
    const objectRegistry& db,
    const word& group
)
{
    const twoPhaseSystem& fluid =
        db.lookupObject<twoPhaseSystem>("phaseProperties");
    return fluid.phase1().name() == group ? fluid.phase1() : fluid.phase2();
}

// alphaMax of the phase's kineticTheoryCoeffs.
inline scalar packingLimitOfPhase
(
    const objectRegistry& db,
    const phaseModel& phase
)
{
    return db.lookupObject<IOdictionary>
    (
        IOobject::groupName("turbulenceProperties", phase.name())
    ).subDict("RAS").subDict("kineticTheoryCoeffs").get<scalar>("alphaMax");
}

}  // namespace Foam

#endif
