#include "staticMeshReconstruct.H"

#include "fvcSurfaceIntegrate.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::staticMeshReconstruct::staticMeshReconstruct(const fvMesh& mesh)
:
    mesh_(mesh),
    SfHat_(mesh.Sf()/mesh.magSf()),
    invSfSf_
    (
        IOobject
        (
            "staticMeshReconstruct::invSfSf", mesh.time().constant(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        inv(fvc::surfaceSum(SfHat_*mesh.Sf()))
    )
{
    if (mesh.moving() || mesh.topoChanging())
    {
        FatalErrorInFunction
            << "the mesh moves or changes: the cached reconstruction tensor"
            << " would be stale" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Operators  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField> Foam::staticMeshReconstruct::operator()
(
    const surfaceScalarField& ssf
) const
{
    // fvc::reconstruct's expression (fvcReconstruct.C) with the cached tensor,
    // but with the face sum named: `tensor & tmp<vector>` would write the
    // product into the tmp it is still reading (see the header).
    const volVectorField faceSum(fvc::surfaceSum(SfHat_*ssf));
    tmp<volVectorField> treconField
    (
        new volVectorField
        (
            IOobject
            (
                "volIntegrate(" + ssf.name() + ')', ssf.instance(), mesh_,
                IOobject::NO_READ, IOobject::NO_WRITE
            ),
            invSfSf_ & faceSum,
            extrapolatedCalculatedFvPatchField<vector>::typeName
        )
    );
    treconField.ref().correctBoundaryConditions();
    return treconField;
}


Foam::tmp<Foam::volVectorField> Foam::staticMeshReconstruct::operator()
(
    const tmp<surfaceScalarField>& tssf
) const
{
    tmp<volVectorField> tvf((*this)(tssf()));
    tssf.clear();
    return tvf;
}

// ************************************************************************* //
