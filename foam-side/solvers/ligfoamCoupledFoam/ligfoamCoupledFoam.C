/*---------------------------------------------------------------------------*\
Application
    ligfoamCoupledFoam

Description
    Unresolved CFD-DEM of a gas-fluidized bed: incompressible, volume-averaged
    Navier-Stokes for the gas ("model A": both phases share the pressure
    gradient), coupled in-process with LIGGGHTS (docs/physics.md
    section 2):

        ddt(eps) + div(eps U) = 0
        ddt(eps U) + div(eps U U) - div(eps nu grad U)
            = -eps grad p_rgh - (K/rho_g) U + S/rho_g

    p_rgh: kinematic pressure without its hydrostatic part [m^2/s^2], i.e.
    p = rho_g (p_rgh + g & (x - x_top)) [Pa]; the particles get
    -V_p grad p with grad p = rho_g (grad p_rgh + g) [Pa/m]. The drag
    -(K u - S) [N/m^3] is implicit in U (fvm::Sp(K/rho_g)), explicit in the
    particle velocities (S = sum w beta v / V). PIMPLE (nOuterCorrectors 1:
    PISO) with the void fraction as the "density" of the continuity equation.

    Settings: constant/couplingProperties (see couplingPropertiesReader.H).
    Output: U, p_rgh, p [Pa], voidfraction, alpha.particles, Us, Ksl (K/rho_g),
    dragSource (S/rho_g), phi (superficial flux) as OpenFOAM fields; particle
    snapshots to HDF5 + XDMF.

    Parallel: decomposePar the case (simple, n (P 1 1) for the bed: LIGGGHTS
    splits along x too), then mpirun -np P ligfoamCoupledFoam -parallel.

    Checkpoints (coupledCheckpoint.H) at field writes (every one, or one per
    couplingProperties checkpointInterval); -resume continues from the last
    complete one, e.g. after the run was killed.

    Guards: a non-finite gas velocity or pressure, a non-finite particle
    position or velocity, a Courant number above couplingProperties maxCourant,
    or a lost particle stops the run with the step and the place, before
    anything of that step is written.

Usage
    ligfoamCoupledFoam [-case dir] [-parallel] [-resume] [-check-only]

    Closing line (parsed by bench/): timing per CFD step [ms] ... total cfd
    dem exchange output (particle snapshots) writes (fields) checkpoints (DEM
    restarts, manifests, the LIGGGHTS set-ups they and the start entail).

    Log lines per step (parsed by tests):
        particles t = <s> meanVelocity (..) meanPosition (..) boundedCells <n>
        momentumBudget particles (..) gas (..) sumOfMagnitudes <N>
            relativeResidual <r>
        bedPressure inlet <Pa> outlet <Pa>     (patch-averaged p)
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "constrainHbyA.H"
#include "constrainPressure.H"
#include "harmonic.H"
#include "IOmanip.H"

#include <chrono>

#include "coupledCaseChecks.H"
#include "coupledCheckpoint.H"
#include "particleCoupling.H"
#include "staticMeshReconstruct.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Coupled CFD-DEM (LIGGGHTS in-process) gas solver, model A,"
        " Beetstra drag"
    );
    argList::noFunctionObjects();
    argList::addBoolOption
    (
        "resume",
        "continue from the last complete checkpoint (checkpoint/latest.json;"
        " taken at field writes, once per couplingProperties"
        " checkpointInterval)"
    );

    argList::addBoolOption
    (
        "check-only",
        "read and check the case (couplingProperties, fields, mesh, time"
        " steps, restart file) and stop before LIGGGHTS starts"
    );

    #include "setRootCase.H"
    // LIGGGHTS needs MPI also in a serial run (OpenFOAM starts it only with
    // -parallel); OpenFOAM then finalises it at exit.
    UPstream::initNull();

    Info<< "Create time\n" << endl;
    resumableTime runTime(Time::controlDictName, args);
    std::unique_ptr<coupledCheckpoint> resume;
    if (args.found("resume"))
    {
        resume = std::make_unique<coupledCheckpoint>
        (
            readLatestCheckpoint(runTime)
        );
        runTime.resumeAt(*resume);
        Info<< "Resuming from the checkpoint at t = " << resume->timeName
            << nl << endl;
    }
    #include "createMesh.H"

    pimpleControl pimple(mesh);

    #include "createFields.H"

    if (args.found("check-only"))
    {
        checkCoupledCase(mesh, couplingIn, runTime.deltaTValue(), bool(resume));
        Info<< "ligfoamCoupledFoam -check-only: no problems (couplingProperties,"
            << " fields, mesh, time steps, restart file)\n" << endl;
        return 0;
    }

    #include "createCoupling.H"

    const auto wallStart = std::chrono::steady_clock::now();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "updateParticleFields.H"

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }
        #include "voidfractionContinuityErrs.H"

        // Before LIGGGHTS sees the new gas fields, and before anything of
        // this step is written: a bad step never replaces the last checkpoint.
        checkGasAfterStep
        (
            U, p_rgh, phi, voidfraction, couplingIn.settings.maxCourant
        );

        #include "advanceParticles.H"

        const auto writeStart = std::chrono::steady_clock::now();
        runTime.write();
        coupling.addWriteSeconds
        (
            std::chrono::duration<double>
            (
                std::chrono::steady_clock::now() - writeStart
            ).count()
        );
        if (runTime.writeTime() && coupling.checkpointDue())
        {
            coupling.writeCheckpoint();
        }
        runTime.printExecutionTime(Info);
    }

    coupling.printTimings
    (
        std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - wallStart
        ).count()
    );

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
