/*---------------------------------------------------------------------------*\
Application
    ligfoamMeshInfo

Description
    Prints the global cell count, the total cell volume and the bounding box of
    a mesh, reduced over all processors. The foundation's smoke test of the
    OpenFOAM side of the ligfoam build (headers from Debian's source package,
    libraries from Debian's libopenfoam); later it checks that a case's mesh is
    the bed described by its parameters.

Usage
    ligfoamMeshInfo [-case dir] [-parallel]

    Output lines (parsed by tests):
        nCells <label>
        totalVolume <scalar>    [m^3]
        bounds (xmin ymin zmin) (xmax ymax zmax)    [m]
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "IOmanip.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Print the global cell count, total volume and bounds of the mesh"
    );
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const label nCells = returnReduce(mesh.nCells(), sumOp<label>());
    const scalar totalVolume = gSum(mesh.V());
    const boundBox bounds(mesh.points(), true);  // true: reduced over processors

    // Full precision: tests compare these numbers to 1e-12 relative.
    Info<< setprecision(16)
        << "nCells " << nCells << nl
        << "totalVolume " << totalVolume << nl
        << "bounds " << bounds.min() << ' ' << bounds.max() << nl
        << "End" << endl;

    return 0;
}
