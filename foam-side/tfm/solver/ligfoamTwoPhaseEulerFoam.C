/*---------------------------------------------------------------------------*\
  ligfoam: v1912's twoPhaseEulerFoam (Copyright (C) 2011-2017 OpenFOAM
  Foundation), built from its own sources, with one switch added:

    PIMPLE { solveEnergy no; }

  skips the two phases' energy equations (EEqns.H). That is exact, not an
  approximation, where T feeds back into nothing: both phases at constant
  density (rhoConst: psi = 0, so p and rho do not depend on T) with constant
  transport (mu independent of T). Those are checked at start-up, and any other
  thermo is refused. The default (yes) is the stock solver's loop.
  GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "twoPhaseSystem.H"
#include "PhaseCompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "fixedValueFvsPatchFields.H"
#include "isothermalPhases.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "v1912's twoPhaseEulerFoam, with PIMPLE's solveEnergy switch"
        " (no: the energy equations skipped, for phases whose T feeds back"
        " into nothing)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "createFieldRefs.H"
    #include "createTimeControls.H"
    #include "CourantNos.H"
    #include "setInitialDeltaT.H"

    bool faceMomentum
    (
        pimple.dict().lookupOrDefault("faceMomentum", false)
    );

    bool implicitPhasePressure
    (
        mesh.solverDict(alpha1.name()).lookupOrDefault
        (
            "implicitPhasePressure", false
        )
    );

    const bool solveEnergy
    (
        pimple.dict().lookupOrDefault<Switch>("solveEnergy", true)
    );
    if (!solveEnergy)
    {
        Foam::ligfoam::requireIsothermalPhases(pimple.dict(), thermo1, thermo2);
        Info<< "solveEnergy no: the energy equations are skipped (both phases"
            << " rhoConst with const transport: T feeds back into nothing)"
            << nl << endl;
    }

    #include "pUf/createDDtU.H"
    #include "pU/createDDtU.H"

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNos.H"
        #include "setDeltaT.H"

        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            fluid.solve();
            fluid.correct();

            #include "contErrs.H"

            if (faceMomentum)
            {
                #include "pUf/UEqns.H"
                if (solveEnergy)
                {
                    #include "EEqns.H"
                }
                #include "pUf/pEqn.H"
                #include "pUf/DDtU.H"
            }
            else
            {
                #include "pU/UEqns.H"
                if (solveEnergy)
                {
                    #include "EEqns.H"
                }
                #include "pU/pEqn.H"
                #include "pU/DDtU.H"
            }

            if (pimple.turbCorr())
            {
                fluid.correctTurbulence();
            }
        }

        #include "write.H"

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
