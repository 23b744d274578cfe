// The coupling with LIGGGHTS (after -check-only has returned): the DEM session
// and its exchange, the initial void fraction and the face flux from it.
Info<< "Starting LIGGGHTS\n" << endl;
particleCoupling coupling
(
    mesh, couplingIn, runTime.deltaTValue(), resume.get()
);

// The void fraction of the initial particles; its old-time level is kept
// from here on (ddt(voidfraction) in the continuity equation). A resumed run
// keeps the one read from the checkpoint instead: it is the void fraction
// the last step was solved with, i.e. the old-time level of the next step.
{
    const scalarField checkpointed(voidfraction.primitiveField());
    coupling.updateGasSources(U, gradP, voidfraction, Us, Ksl, dragSource);
    if (resume)
    {
        voidfraction.primitiveFieldRef() = checkpointed;
        voidfraction.correctBoundaryConditions();
    }
}
alphaParticles = 1.0 - voidfraction;
voidfraction.oldTime();

if
(
    runTime.writeFormat() == IOstream::ASCII
 && IOstream::defaultPrecision() < 17
)
{
    WarningInFunction
        << "system/controlDict writeFormat ascii with writePrecision "
        << label(IOstream::defaultPrecision()) << ": a run resumed from a"
        << " checkpoint starts from fields rounded to that many digits (use"
        << " writeFormat binary for an exact resume)" << nl << endl;
}

Info<< "Reading/calculating face flux field phi (superficial: eps U)\n"
    << endl;
surfaceScalarField phi
(
    IOobject
    (
        "phi", runTime.timeName(), mesh,
        IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
    ),
    fvc::interpolate(voidfraction)*fvc::flux(U)
);
checkReadFieldFinite(phi, mesh.Cf());

const label inletPatch = mesh.boundaryMesh().findPatchID("inlet");
const label outletPatch = mesh.boundaryMesh().findPatchID("outlet");
