// Continuity error of the volume-averaged equation, ddt(eps) + div(phi), after
// the step's last pressure corrector (the log's "time step continuity errors")
{
    const volScalarField contErr(fvc::ddt(voidfraction) + fvc::div(phi));
    const scalar sumLocalContErr =
        runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value();
    Info<< "time step continuity errors (eps): sum local = "
        << sumLocalContErr << endl;
}
