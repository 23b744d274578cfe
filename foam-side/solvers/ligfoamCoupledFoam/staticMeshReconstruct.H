/*---------------------------------------------------------------------------*\
Class
    Foam::staticMeshReconstruct

Description
    fvc::reconstruct of a face flux field for a mesh that does not move: the
    cell tensor inv(sum_f Sf Sf/|Sf|) that fvc::reconstruct builds, inverts
    and throws away at every call is built once (three calls per CFD step:
    momentum predictor, U from the fluxes, the particles' pressure gradient;
    about 3 ms per step on the full bed of 8100 cells).

    Unlike OpenFOAM v1912's fvc::reconstruct it is exact for a uniform field
    on any mesh. There, inv(...) & surfaceSum(...) hands the product the sum's
    tmp to write into, and the field loop's __restrict__ pointers
    (ListLoopM.H) let the compiler overwrite a component before the next one
    reads it: off-diagonal terms then multiply the result instead of the sum
    (docs/coupled-solver.md, "U from the fluxes").

SourceFiles
    staticMeshReconstruct.C
\*---------------------------------------------------------------------------*/

#ifndef staticMeshReconstruct_H
#define staticMeshReconstruct_H

#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

class staticMeshReconstruct
{
    const fvMesh& mesh_;

    //- Sf/|Sf|
    const surfaceVectorField SfHat_;

    //- inv(surfaceSum(SfHat Sf)) [1/m^2]
    const volTensorField invSfSf_;

public:

    explicit staticMeshReconstruct(const fvMesh& mesh);

    //- fvc::reconstruct(ssf): the cell vector whose face projections best
    //  fit ssf (e.g. U from the flux phi)
    tmp<volVectorField> operator()(const surfaceScalarField& ssf) const;
    tmp<volVectorField> operator()(const tmp<surfaceScalarField>& tssf) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
