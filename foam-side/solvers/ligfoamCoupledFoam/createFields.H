Info<< "Reading constant/couplingProperties\n" << endl;
IOdictionary couplingProperties
(
    IOobject
    (
        "couplingProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);
const couplingInput couplingIn
(
    readCouplingProperties(couplingProperties)
);

if (runTime.controlDict().lookupOrDefault<Switch>("adjustTimeStep", false))
{
    FatalIOErrorInFunction(runTime.controlDict())
        << runTime.controlDict().name() << ": adjustTimeStep yes: the CFD step"
        << " must stay a whole number of DEM steps; use a fixed deltaT"
        << exit(FatalIOError);
}

// Gas properties and gravity: from couplingProperties only (gravity is the
// DEM's, along -y).
const dimensionedScalar rhoGas
(
    "rhoGas", dimDensity, couplingIn.settings.drag.gas.density
);
const dimensionedScalar nu
(
    "nu", dimViscosity,
    couplingIn.settings.drag.gas.dynamicViscosity
   /couplingIn.settings.drag.gas.density
);
const dimensionedVector g
(
    "g", dimAcceleration, vector(0, -couplingIn.dem.gravity, 0)
);

Info<< "Reading field p_rgh (kinematic, without the hydrostatic part)\n"
    << endl;
volScalarField p_rgh
(
    IOobject
    (
        "p_rgh", runTime.timeName(), mesh,
        IOobject::MUST_READ, IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U (interstitial gas velocity)\n" << endl;
volVectorField U
(
    IOobject
    (
        "U", runTime.timeName(), mesh,
        IOobject::MUST_READ, IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field voidfraction (its boundary conditions)\n" << endl;
volScalarField voidfraction
(
    IOobject
    (
        "voidfraction", runTime.timeName(), mesh,
        IOobject::MUST_READ, IOobject::AUTO_WRITE
    ),
    mesh
);

// Before anything is computed from them, and before LIGGGHTS starts
checkReadFieldFinite(p_rgh, mesh.C());
checkReadFieldFinite(U, mesh.C());
checkReadFieldFinite(voidfraction, mesh.C());

volVectorField Us
(
    IOobject
    (
        "Us", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedVector(dimVelocity, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// Implicit drag K/rho_g [1/s] and explicit drag S/rho_g [m/s^2]
volScalarField Ksl
(
    IOobject
    (
        "Ksl", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless/dimTime, Zero),
    zeroGradientFvPatchScalarField::typeName
);
// S/rho_g: the explicit part of the gas drag source -(K u - S)/rho_g
volVectorField dragSource
(
    IOobject
    (
        "dragSource", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedVector(dimAcceleration, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// g & (x - x_top): p [Pa] = rho_g (p_rgh + gh) is 0 at the top of the mesh
const scalar yTop = boundBox(mesh.points(), true).max().y();
const volScalarField gh
(
    "gh", (g & mesh.C()) - (g & dimensionedVector("top", dimLength, vector(0, yTop, 0)))
);
volScalarField p
(
    IOobject
    (
        "p", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::AUTO_WRITE
    ),
    rhoGas*(p_rgh + gh)
);
volScalarField alphaParticles
(
    IOobject
    (
        "alpha.particles", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::AUTO_WRITE
    ),
    1.0 - voidfraction
);

// fvc::reconstruct with the mesh's geometry tensor built once
const staticMeshReconstruct meshReconstruct(mesh);

// The full pressure gradient [Pa/m] the particles see, from the face
// gradients that drive the fluxes.
volVectorField gradP
(
    IOobject
    (
        "gradP", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::NO_WRITE
    ),
    rhoGas*(meshReconstruct(fvc::snGrad(p_rgh)*mesh.magSf()) + g)
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p_rgh, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p_rgh.name());

if (args.found("check-only"))
{
    checkCoupledCase(mesh, couplingIn, runTime.deltaTValue(), bool(resume));
    Info<< "ligfoamCoupledFoam -check-only: no problems (couplingProperties,"
        << " fields, mesh, time steps, restart file)\n" << endl;
    return 0;
}

Info<< "Starting LIGGGHTS\n" << endl;
particleCoupling particles
(
    mesh, couplingIn, runTime.deltaTValue(), resume.get()
);

// The void fraction of the initial particles; its old-time level is kept
// from here on (ddt(voidfraction) in the continuity equation). A resumed run
// keeps the one read from the checkpoint instead: it is the void fraction
// the last step was solved with, i.e. the old-time level of the next step.
{
    const scalarField checkpointed(voidfraction.primitiveField());
    particles.updateGasSources(U, gradP, voidfraction, Us, Ksl, dragSource);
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
