// Pressure equation: continuity with the void fraction as "density",
//     ddt(eps) + div(phi) = 0,    phi = Dp ((H/eps)_f . Sf - snGrad(p_rgh) |Sf|),
// from the cell relation  eps U = eps^2 rAU (H/eps - grad p_rgh),  H = UEqn.H().
// Dp (UEqn.H: the same for every corrector) is the harmonic mean of the cells'
// eps^2 rAU and H/eps is interpolated linearly: between two cells of different
// drag (the bed surface) this gives the series resistance of the two half
// cells, so a 1D fixed bed has exactly the pressure drop of its cells' drag
// (linear means of eps, rAU eps and HbyA, as rhoPimpleFoam interpolates rho,
// underestimate it: docs/coupled-solver.md).
volVectorField Hbyeps("Hbyeps", UEqn.H()/voidfraction);

// On the boundary, H/eps is that of the boundary cell, as Dp (UEqn.H).
forAll(mesh.boundary(), patchi)
{
    if (!mesh.boundary()[patchi].coupled())
    {
        Hbyeps.boundaryFieldRef()[patchi] =
            Hbyeps.boundaryField()[patchi].patchInternalField();
    }
}
surfaceScalarField phiHbyA("phiHbyA", Dp*fvc::flux(Hbyeps));

// fixedFluxPressure: the boundary gradient that gives the boundary flux
constrainPressure(p_rgh, voidfraction, U, phiHbyA, Dp);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(Dp, p_rgh)
     ==
        fvc::div(phiHbyA) + ddtVoidfraction
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
    }
}

// The cell velocity from the fluxes, U = reconstruct(phi)/eps, rather than
// HbyA - rAU eps grad(p_rgh): with drag, rAU eps changes by orders of
// magnitude across the bed surface and the cell-averaged face gradients give
// cell velocities that violate continuity there (in a 1D fixed bed U = U_s/eps
// exactly; the momentum form is too low in the top bed cell). The
// particles' drag uses this U.
U = meshReconstruct(phi)/voidfraction;
U.correctBoundaryConditions();
