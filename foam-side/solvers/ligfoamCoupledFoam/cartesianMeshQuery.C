#include "cartesianMeshQuery.H"

#include "boundBox.H"
#include "volFields.H"

#include <cmath>
#include <cstdint>
#include <vector>

// * * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

namespace
{

Foam::boundBox cellBox(const Foam::fvMesh& mesh, const Foam::label celli)
{
    return Foam::boundBox(mesh.points(), mesh.cellPoints()[celli], false);
}

} // End anonymous namespace


ligfoam::coupling::GridMeshQuery Foam::cartesianMeshQuery
(
    const fvMesh& mesh,
    const scalar tolerance
)
{
    const boundBox bounds(mesh.points(), true);  // global
    const vector span = bounds.span();

    // The spacing: the smallest cell extent per axis over all ranks (a
    // non-uniform grid then fails the per-cell check below on some rank).
    vector spacing(GREAT, GREAT, GREAT);
    forAll(mesh.cells(), celli)
    {
        spacing = min(spacing, cellBox(mesh, celli).span());
    }
    reduce(spacing, minOp<vector>());

    std::array<std::int64_t, 3> n{};
    for (direction d = 0; d < 3; ++d)
    {
        const scalar cells = span[d]/spacing[d];
        n[d] = std::llround(cells);
        if (n[d] < 1 || mag(cells - n[d]) > tolerance*cells)
        {
            FatalErrorInFunction
                << "mesh " << mesh.time().path()
                << " is not a uniform Cartesian grid: the domain "
                << bounds << " spans " << span[d] << " m along axis "
                << label(d) << ", which is " << cells
                << " of its smallest cell extent " << spacing[d]
                << " m, not a whole number"
                << " (ligfoamCoupledFoam needs a single-block blockMesh"
                << " with simpleGrading (1 1 1))"
                << exit(FatalError);
        }
        spacing[d] = span[d]/scalar(n[d]);
    }
    const label nGlobal = returnReduce(mesh.nCells(), sumOp<label>());
    if (std::int64_t(nGlobal) != n[0]*n[1]*n[2])
    {
        FatalErrorInFunction
            << "mesh " << mesh.time().path()
            << " is not a uniform Cartesian grid: it has " << nGlobal
            << " cells, a grid of its bounds " << bounds << " and spacing "
            << spacing << " m has " << n[0] << " x " << n[1] << " x "
            << n[2] << " = " << n[0]*n[1]*n[2]
            << exit(FatalError);
    }

    ligfoam::coupling::CartesianGrid grid
    (
        {bounds.min().x(), bounds.min().y(), bounds.min().z()},
        {bounds.max().x(), bounds.max().y(), bounds.max().z()},
        n
    );
    const scalar cellVolume = grid.cellVolume();

    std::vector<std::int64_t> localCell(std::size_t(grid.cellCount()), -1);
    forAll(mesh.cells(), celli)
    {
        const boundBox box(cellBox(mesh, celli));
        const vector extent = box.span();
        std::array<std::int64_t, 3> ijk{};
        bool onLattice = true;
        for (direction d = 0; d < 3; ++d)
        {
            const scalar index = (box.min()[d] - bounds.min()[d])/spacing[d];
            ijk[d] = std::llround(index);
            onLattice = onLattice
                && mag(extent[d] - spacing[d]) <= tolerance*spacing[d]
                && mag(index - ijk[d]) <= tolerance*max(scalar(1), index);
        }
        // A cell with the right bounding box is that box only if it fills it.
        const bool filled =
            mag(mesh.V()[celli] - cellVolume) <= tolerance*cellVolume
         && mesh.cells()[celli].size() == 6
         && mesh.cellPoints()[celli].size() == 8;
        if (!onLattice || !filled)
        {
            FatalErrorInFunction
                << "mesh " << mesh.time().path()
                << " is not an axis-aligned uniform Cartesian grid: cell "
                << celli << " (centre " << mesh.C()[celli] << ") has"
                << " bounding box " << box << ", volume " << mesh.V()[celli]
                << " m^3, " << mesh.cells()[celli].size() << " faces and "
                << mesh.cellPoints()[celli].size() << " points; every cell"
                << " must be an axis-aligned box of " << spacing
                << " m (volume " << cellVolume << " m^3, 6 faces, 8 points)"
                << " on the lattice from " << bounds.min()
                << exit(FatalError);
        }
        const std::int64_t linear = grid.linearIndex(ijk[0], ijk[1], ijk[2]);
        if (localCell[std::size_t(linear)] >= 0)
        {
            FatalErrorInFunction
                << "mesh " << mesh.time().path() << ": cells "
                << localCell[std::size_t(linear)] << " and " << celli
                << " occupy the same grid cell (" << label(ijk[0]) << ' '
                << label(ijk[1]) << ' ' << label(ijk[2]) << ')'
                << exit(FatalError);
        }
        localCell[std::size_t(linear)] = celli;
    }

    return ligfoam::coupling::GridMeshQuery(grid, std::move(localCell));
}

// ************************************************************************* //
