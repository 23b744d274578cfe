/*---------------------------------------------------------------------------*\
  ligfoam: see isothermalPhases.H. GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "isothermalPhases.H"

namespace
{

void requireIsothermal(const Foam::dictionary& pimpleDict, const Foam::rhoThermo& thermo)
{
    using namespace Foam;
    const word transport
    (
        thermo.subDict("thermoType").lookupOrDefault<word>("transport", "?")
    );
    const word eos
    (
        thermo.subDict("thermoType").lookupOrDefault<word>("equationOfState", "?")
    );
    if (!thermo.incompressible() || !thermo.isochoric() || transport != "const")
    {
        FatalIOErrorInFunction(pimpleDict)
            << "solveEnergy no needs phases whose temperature changes nothing"
            << " in the flow, but " << thermo.objectPath()
            << " has equationOfState " << eos << " and transport "
            << transport << "." << nl
            << "    Allowed: equationOfState rhoConst (constant density) with"
            << " transport const; otherwise remove solveEnergy or set it to yes."
            << exit(FatalIOError);
    }
}

} // End anonymous namespace


void Foam::ligfoam::requireIsothermalPhases
(
    const dictionary& pimpleDict,
    const rhoThermo& thermo1,
    const rhoThermo& thermo2
)
{
    requireIsothermal(pimpleDict, thermo1);
    requireIsothermal(pimpleDict, thermo2);
}
