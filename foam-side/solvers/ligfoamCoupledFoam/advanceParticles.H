// New gas fields -> forces on the particles; the DEM advances one CFD step.
p = rhoGas*(p_rgh + gh);
gradP = rhoGas*(meshReconstruct(fvc::snGrad(p_rgh)*mesh.magSf()) + g);
coupling.advanceParticles(U, gradP);
if (inletPatch >= 0 && outletPatch >= 0)
{
    const scalarField& pIn = p.boundaryField()[inletPatch];
    const scalarField& pOut = p.boundaryField()[outletPatch];
    const scalarField& aIn = mesh.magSf().boundaryField()[inletPatch];
    const scalarField& aOut = mesh.magSf().boundaryField()[outletPatch];
    Info<< setprecision(12) << "bedPressure inlet "
        << gSum(pIn*aIn)/gSum(aIn) << " outlet " << gSum(pOut*aOut)/gSum(aOut)
        << setprecision(6) << nl;
}
