#include "coupledCaseChecks.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

template<class Type, template<class> class PatchField, class GeoMesh>
void Foam::checkReadFieldFinite
(
    const GeometricField<Type, PatchField, GeoMesh>& field,
    const vectorField& centres
)
{
    const Field<Type>& values = field.primitiveField();
    label badCell = -1;   // cell or face
    forAll(values, celli)
    {
        for (direction d = 0; d < pTraits<Type>::nComponents; ++d)
        {
            if (!std::isfinite(component(values[celli], d)))
            {
                badCell = celli;
            }
        }
        if (badCell >= 0)
        {
            break;
        }
    }
    // The lowest rank with a bad cell reports its centre to all.
    const label reporter = returnReduce
    (
        badCell >= 0 ? Pstream::myProcNo() : Pstream::nProcs(),
        minOp<label>()
    );
    if (reporter == Pstream::nProcs())
    {
        return;
    }
    const bool mine = reporter == Pstream::myProcNo();
    const vector centre = returnReduce
    (
        mine ? centres[badCell] : vector::zero, sumOp<vector>()
    );
    FatalErrorInFunction
        << field.time().timeName()/field.name() << ": not finite (NaN or Inf)"
        << " at " << centre << " (rank " << reporter << "). The"
        << " fields the run starts from (the case's, or a checkpoint's) are"
        << " damaged; nothing was run or written"
        << exit(FatalError);
}


// ************************************************************************* //
