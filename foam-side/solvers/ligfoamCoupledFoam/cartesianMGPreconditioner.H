/*---------------------------------------------------------------------------*\
Class
    Foam::cartesianMGPreconditioner

Description
    Preconditioner for PCG: one structured multigrid V-cycle
    (ligfoam::numerics::CartesianMultigrid) on the solver's uniform Cartesian
    grid, for the symmetric pressure equation of ligfoamCoupledFoam.

    OpenFOAM's GAMG spends ~0.35 ms per V-cycle on the 8100 cells of the full
    bed (its general face addressing); this V-cycle runs on structured arrays.
    The grid's cell and face mapping (cartesianMeshQuery, once) and the levels
    are kept with the mesh (cartesianMGLevels); every solve loads the matrix's
    coefficients into them.

    Serial runs on an uncoupled mesh only (no processor or cyclic patches):
    FatalError otherwise, naming GAMG as the solver for those.

Usage
    In system/fvSolution:
    \verbatim
    p_rgh
    {
        solver          PCG;
        preconditioner  cartesianMG;
        tolerance       1e-10;
        relTol          0.001;
    }
    \endverbatim

SourceFiles
    cartesianMGPreconditioner.C

\*---------------------------------------------------------------------------*/

#ifndef cartesianMGPreconditioner_H
#define cartesianMGPreconditioner_H

#include "lduMatrix.H"
#include "fvMesh.H"
#include "MeshObject.H"

#include "numerics/CartesianMultigrid.hpp"

#include <memory>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class cartesianMGLevels Declaration
\*---------------------------------------------------------------------------*/

//- The grid's structure and the multigrid levels of one mesh
class cartesianMGLevels
:
    public MeshObject<fvMesh, TopologicalMeshObject, cartesianMGLevels>
{
    //- Linear grid index of each cell
    std::vector<label> linearOfCell_;

    //- Per internal face: linear index of its lower grid cell and the axis
    std::vector<label> faceLowerLinear_;
    std::vector<int> faceAxis_;

    //- The levels and work arrays (reused from solve to solve)
    std::unique_ptr<ligfoam::numerics::CartesianMultigrid> multigrid_;

    //- Cell-ordered residual and correction in grid order
    std::vector<double> r_, z_;


public:

    TypeName("cartesianMGLevels");

    explicit cartesianMGLevels(const fvMesh& mesh);

    //- Load the matrix's coefficients and build the coarse levels
    void load(const lduMatrix& matrix);

    //- wA = M^-1 rA (cell order)
    void precondition(solveScalarField& wA, const solveScalarField& rA);
};


/*---------------------------------------------------------------------------*\
                 Class cartesianMGPreconditioner Declaration
\*---------------------------------------------------------------------------*/

class cartesianMGPreconditioner
:
    public lduMatrix::preconditioner
{
    //- The mesh's levels, loaded with this solve's matrix
    cartesianMGLevels& levels_;


public:

    TypeName("cartesianMG");

    cartesianMGPreconditioner
    (
        const lduMatrix::solver& sol,
        const dictionary& solverControls
    );

    virtual ~cartesianMGPreconditioner() = default;

    virtual void precondition
    (
        solveScalarField& wA,
        const solveScalarField& rA,
        const direction cmpt = 0
    ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
