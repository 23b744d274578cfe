/*---------------------------------------------------------------------------*\
Application
    ligfoamReconstructTest

Description
    staticMeshReconstruct (the coupled solver's U = reconstruct(phi)/eps and
    pressure gradient) against the exact answer on a skewed, graded mesh:

      -check uniform   the flux U0 . Sf of a uniform velocity reconstructs to
                       U0 in every cell and on every boundary face, for U0
                       along an axis and oblique, within 1e-12 |U0|; the
                       tmp<> overload gives the same field bit for bit

    For a uniform field the reconstruction is exact algebra,
    inv(sum n Sf) (sum n Sf) U0 = U0, so only round-off in forming and
    inverting a well-conditioned 3 x 3 tensor separates them (5e-16 to 7e-16
    measured). OpenFOAM's own fvc::reconstruct is printed beside it for the
    record: as Debian builds v1912 it is wrong here by 2e4 to 4e4 |U0|
    (staticMeshReconstruct.H says why). Prints "PASS uniform" or "FAIL ..."
    lines; exit status 1 on failure.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "staticMeshReconstruct.H"

using namespace Foam;

namespace
{

//- max over cells and boundary faces of |R - U0| / |U0|
scalar worstRelativeError(const volVectorField& R, const vector& U0)
{
    scalar worst = 0;
    forAll(R, celli)
    {
        worst = max(worst, mag(R[celli] - U0));
    }
    for (const fvPatchVectorField& pf : R.boundaryField())
    {
        forAll(pf, facei)
        {
            worst = max(worst, mag(pf[facei] - U0));
        }
    }
    return worst/mag(U0);
}

bool sameBits(const volVectorField& a, const volVectorField& b)
{
    forAll(a, celli)
    {
        if (a[celli] != b[celli]) return false;
    }
    return true;
}

} // namespace


int main(int argc, char *argv[])
{
    argList::addOption("check", "name", "uniform");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word check(args.get<word>("check"));
    if (check != "uniform")
    {
        FatalErrorInFunction
            << "-check " << check << ": unknown; allowed: uniform" << exit(FatalError);
    }

    const staticMeshReconstruct meshReconstruct(mesh);
    const scalar tolerance = 1e-12;
    bool ok = true;
    Sout.precision(3);
    for (const vector& U0 : {vector(1.24, 0, 0), vector(0, 1.24, 0), vector(0.3, 1.24, -0.7)})
    {
        const surfaceScalarField phi("phi", dimensionedVector("U0", dimVelocity, U0) & mesh.Sf());
        const volVectorField R(meshReconstruct(phi));
        const volVectorField Rtmp(meshReconstruct(tmp<surfaceScalarField>::New(phi)));
        const scalar err = worstRelativeError(R, U0);
        const scalar errOpenFOAM = worstRelativeError(volVectorField(fvc::reconstruct(phi)), U0);
        Sout<< "uniform: U0 " << U0 << ": max |R - U0|/|U0| " << err
            << " (tolerance " << tolerance << "); OpenFOAM's fvc::reconstruct "
            << errOpenFOAM << endl;
        if (!(err <= tolerance))
        {
            Sout<< "FAIL uniform: U0 " << U0 << " reconstructs with error " << err
                << " > " << tolerance << endl;
            ok = false;
        }
        if (!sameBits(R, Rtmp))
        {
            Sout<< "FAIL uniform: the tmp<> overload differs from the reference one" << endl;
            ok = false;
        }
    }
    if (ok)
    {
        Sout<< "PASS uniform" << endl;
    }
    return ok ? 0 : 1;
}

// ************************************************************************* //
