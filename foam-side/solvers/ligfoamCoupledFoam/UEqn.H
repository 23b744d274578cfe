// Gas momentum (interstitial U, superficial flux phi = eps U . Sf), drag
// -(K u - S)/rho_g split into fvm::Sp(Ksl) and the explicit dragSource.
fvVectorMatrix UEqn
(
    fvm::ddt(voidfraction, U)
  + fvm::div(phi, U)
  - fvm::laplacian(voidfraction*nu, U)
  - fvc::div(voidfraction*nu*dev2(T(fvc::grad(U))))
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
