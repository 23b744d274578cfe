// Run-time guards on the gas after the step: non-finite U or p_rgh, and the
// interstitial Courant number against couplingProperties maxCourant. Both stop
// the run (every rank) naming the step, the time and a cell where it failed.
{
    label badCell = -1;
    forAll(U, celli)
    {
        const vector& u = U[celli];
        if
        (
            !std::isfinite(u.x()) || !std::isfinite(u.y())
         || !std::isfinite(u.z()) || !std::isfinite(p_rgh[celli])
        )
        {
            badCell = celli;
            break;
        }
    }
    // Interstitial Courant number 0.5 sum_f |phi_f| dt / (eps V) per cell
    const scalarField courant
    (
        0.5*fvc::surfaceSum(mag(phi))().primitiveField()*runTime.deltaTValue()
       /(mesh.V().field()*voidfraction.primitiveField())
    );
    label worstCell = -1;
    scalar worst = -1;
    forAll(courant, celli)
    {
        if (courant[celli] > worst)
        {
            worst = courant[celli];
            worstCell = celli;
        }
    }
    const scalar maxCourant = couplingIn.settings.maxCourant;

    // The rank of the first failure reports its cell centre to all.
    const bool nonFinite = badCell >= 0;
    const bool tooFast = worst > maxCourant;
    const label reporter = returnReduce
    (
        (nonFinite || tooFast) ? Pstream::myProcNo() : Pstream::nProcs(),
        minOp<label>()
    );
    if (reporter < Pstream::nProcs())
    {
        const bool mine = reporter == Pstream::myProcNo();
        const label at = mine ? (nonFinite ? badCell : worstCell) : -1;
        const vector centre = returnReduce
        (
            mine ? mesh.C()[at] : vector::zero, sumOp<vector>()
        );
        const bool anyNonFinite = returnReduce(nonFinite, orOp<bool>());
        const scalar globalWorst = returnReduce(worst, maxOp<scalar>());
        FatalErrorInFunction
            << "step " << runTime.timeIndex() << " (t = " << runTime.timeName()
            << " s): "
            << (
                   anyNonFinite
                 ? "the gas velocity or pressure is not finite (NaN or Inf)"
                 : "the gas Courant number exceeds maxCourant"
               )
            << " in the cell at " << centre << " (rank " << reporter << ')';
        if (!anyNonFinite)
        {
            FatalError
                << ": Courant " << globalWorst << " > maxCourant "
                << maxCourant << " (constant/couplingProperties); reduce"
                << " deltaT (a whole number of DEM steps)";
        }
        FatalError
            << ". Nothing of this step was written; the last checkpoint"
            << " (checkpoint/latest.json) is intact"
            << exit(FatalError);
    }
}
