/*---------------------------------------------------------------------------*\
Function
    Foam::cartesianMeshQuery

Description
    The coupling core's view of an fvMesh (coupling::GridMeshQuery): the mesh
    must be an axis-aligned uniform Cartesian grid (blockMesh of one hex block,
    possibly decomposed). Every local cell is checked to be a box of the common
    spacing sitting on the lattice of the global bounding box; the result maps
    each grid cell (i + nx (j + ny k)) to this rank's local cell, -1 where the
    cell belongs to another rank, so the same exchange code works on each
    subdomain of a decomposed mesh.

    A mesh that is not such a grid is a user error (FatalError) naming the
    first cell that failed and what failed.

SourceFiles
    cartesianMeshQuery.C
\*---------------------------------------------------------------------------*/

#ifndef cartesianMeshQuery_H
#define cartesianMeshQuery_H

#include "fvMesh.H"

#include "coupling/MeshQuery.hpp"

namespace Foam
{

//- The grid behind `mesh` with the grid -> local cell map; FatalError if the
//  mesh is not an axis-aligned uniform Cartesian grid (relative tolerance
//  `tolerance` on lengths and volumes: 1e-6, as blockMesh writes points with
//  10 significant digits in ascii).
ligfoam::coupling::GridMeshQuery cartesianMeshQuery
(
    const fvMesh& mesh,
    const scalar tolerance = 1e-6
);

} // End namespace Foam

#endif
