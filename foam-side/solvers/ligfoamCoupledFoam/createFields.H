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
