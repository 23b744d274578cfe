// Gas momentum (interstitial U, superficial flux phi = eps U . Sf), drag
// -(K u - S)/rho_g split into fvm::Sp(Ksl) and the explicit dragSource.
const volScalarField epsNu(voidfraction*nu);
fvVectorMatrix UEqn
(
    fvm::ddt(voidfraction, U)
  + fvm::div(phi, U)
  - fvm::laplacian(epsNu, U)
  - fvc::div(epsNu*dev2(T(fvc::grad(U))))
 ==
    dragSource
  - fvm::Sp(Ksl, U)
);

UEqn.relax();

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
      - voidfraction*meshReconstruct(fvc::snGrad(p_rgh)*mesh.magSf())
    );
}

// The pressure equation's coefficient and the void fraction's rate, the same
// for every corrector of this step (pEqn.H).
// Dp: the harmonic mean of the cells' eps^2 rAU; on the boundary that of the
// boundary cell (the half cell next to a boundary has its drag):
// fixedFluxPressure then gets the gradient of that half cell's momentum
// balance, e.g. -Ksl U/eps at the distributor below a packed bed (with HbyA = U
// there it would be 0: half the drag of the bottom half cell missing from the
// inlet pressure and from the pressure force on the particles of the bottom
// cell).
const volScalarField rAU(1.0/UEqn.A());
volScalarField Dpc("Dpc", sqr(voidfraction)*rAU);
forAll(mesh.boundary(), patchi)
{
    if (!mesh.boundary()[patchi].coupled())
    {
        Dpc.boundaryFieldRef()[patchi] =
            Dpc.boundaryField()[patchi].patchInternalField();
    }
}
const surfaceScalarField Dp("Dp", harmonic(mesh).interpolate(Dpc));
const volScalarField ddtVoidfraction(fvc::ddt(voidfraction));
