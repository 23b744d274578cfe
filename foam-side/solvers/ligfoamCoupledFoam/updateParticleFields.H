// Particles at the start of the step -> void fraction (its old-time level is
// the previous step's), particle velocity and the drag of the gas equation.
{
    const label nBounded = coupling.updateGasSources
    (
        U, gradP, voidfraction, Us, Ksl, dragSource
    );
    if (nBounded > 0)
    {
        Info<< "voidfraction bounded below by minVoidFraction in "
            << nBounded << " cells" << nl;
    }
    alphaParticles = 1.0 - voidfraction;
}
