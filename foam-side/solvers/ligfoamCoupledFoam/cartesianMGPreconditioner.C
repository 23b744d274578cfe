#include "cartesianMGPreconditioner.H"

#include "cartesianMeshQuery.H"

#include <stdexcept>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(cartesianMGLevels, 0);
    defineTypeNameAndDebug(cartesianMGPreconditioner, 0);

    lduMatrix::preconditioner::
        addsymMatrixConstructorToTable<cartesianMGPreconditioner>
        addcartesianMGPreconditionerSymMatrixConstructorToTable_;
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::fvMesh& gridMesh(const Foam::lduMatrix::solver& sol)
{
    const auto* mesh = dynamic_cast<const Foam::fvMesh*>(&sol.matrix().mesh());
    if (!mesh)
    {
        FatalErrorInFunction
            << "preconditioner cartesianMG (field " << sol.fieldName()
            << "): the matrix is not on an fvMesh" << Foam::exit(Foam::FatalError);
    }
    forAll(sol.interfaces(), patchi)
    {
        if (sol.interfaces().set(patchi))
        {
            FatalErrorInFunction
                << "preconditioner cartesianMG (field " << sol.fieldName()
                << ", system/fvSolution): the mesh has coupled patches"
                << " (processor or cyclic; patch "
                << mesh->boundaryMesh()[patchi].name() << "), and"
                << " cartesianMG is for a serial run on one Cartesian block;"
                << " use solver GAMG for this case"
                << Foam::exit(Foam::FatalError);
        }
    }
    return *mesh;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cartesianMGLevels::cartesianMGLevels(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::TopologicalMeshObject, cartesianMGLevels>(mesh)
{
    // The grid and its checks (a non-Cartesian mesh is a FatalError)
    const ligfoam::coupling::GridMeshQuery query(cartesianMeshQuery(mesh));
    const ligfoam::coupling::CartesianGrid& grid = query.grid();
    const std::vector<std::int64_t>& localCell = query.localCellMap();
    multigrid_ = std::make_unique<ligfoam::numerics::CartesianMultigrid>
    (
        std::array<int, 3>
        {
            int(grid.cells()[0]), int(grid.cells()[1]), int(grid.cells()[2])
        }
    );

    linearOfCell_.assign(mesh.nCells(), -1);
    for (std::int64_t linear = 0; linear < grid.cellCount(); ++linear)
    {
        const std::int64_t celli =
            localCell.empty() ? linear : localCell[std::size_t(linear)];
        linearOfCell_[std::size_t(celli)] = label(linear);
    }

    const labelUList& lower = mesh.lduAddr().lowerAddr();
    const labelUList& upper = mesh.lduAddr().upperAddr();
    faceLowerLinear_.resize(lower.size());
    faceAxis_.resize(lower.size());
    forAll(lower, facei)
    {
        label a = linearOfCell_[lower[facei]];
        label b = linearOfCell_[upper[facei]];
        if (a > b)
        {
            std::swap(a, b);
        }
        const auto ia = grid.cellIndices(a);
        const auto ib = grid.cellIndices(b);
        int axis = -1;
        int differing = 0;
        for (int d = 0; d < 3; ++d)
        {
            if (ia[d] != ib[d])
            {
                ++differing;
                axis = (ib[d] == ia[d] + 1) ? d : -1;
            }
        }
        if (differing != 1 || axis < 0)
        {
            FatalErrorInFunction
                << "preconditioner cartesianMG: internal face " << facei
                << " joins cells " << lower[facei] << " and " << upper[facei]
                << ", which are not neighbours on the grid"
                << exit(FatalError);
        }
        faceLowerLinear_[facei] = a;
        faceAxis_[facei] = axis;
    }
    r_.resize(std::size_t(mesh.nCells()));
    z_.resize(std::size_t(mesh.nCells()));
}


Foam::cartesianMGPreconditioner::cartesianMGPreconditioner
(
    const lduMatrix::solver& sol,
    const dictionary&
)
:
    lduMatrix::preconditioner(sol),
    levels_
    (
        // Its levels are work arrays: loaded by each solve's preconditioner
        const_cast<cartesianMGLevels&>(cartesianMGLevels::New(gridMesh(sol)))
    )
{
    levels_.load(sol.matrix());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cartesianMGLevels::load(const lduMatrix& matrix)
{
    if (!matrix.symmetric() && !matrix.diagonal())
    {
        FatalErrorInFunction
            << "preconditioner cartesianMG: the matrix is asymmetric"
            << " (cartesianMG is for the symmetric pressure equation)"
            << exit(FatalError);
    }
    ligfoam::numerics::CartesianStencil& s = multigrid_->stencil();
    const scalarField& diag = matrix.diag();
    forAll(diag, celli)
    {
        s.diag[std::size_t(linearOfCell_[celli])] = diag[celli];
    }
    if (matrix.symmetric())
    {
        const scalarField& upper = matrix.upper();
        forAll(upper, facei)
        {
            s.upper[faceAxis_[facei]][std::size_t(faceLowerLinear_[facei])] =
                upper[facei];
        }
    }
    else
    {
        for (auto& u : s.upper)
        {
            std::fill(u.begin(), u.end(), 0.0);
        }
    }
    try
    {
        multigrid_->setup();
    }
    catch (const std::domain_error& e)
    {
        FatalErrorInFunction
            << "preconditioner cartesianMG: " << e.what()
            << exit(FatalError);
    }
}


void Foam::cartesianMGLevels::precondition
(
    solveScalarField& wA,
    const solveScalarField& rA
)
{
    forAll(rA, celli)
    {
        r_[std::size_t(linearOfCell_[celli])] = rA[celli];
    }
    multigrid_->precondition(r_.data(), z_.data());
    forAll(wA, celli)
    {
        wA[celli] = z_[std::size_t(linearOfCell_[celli])];
    }
}


void Foam::cartesianMGPreconditioner::precondition
(
    solveScalarField& wA,
    const solveScalarField& rA,
    const direction
) const
{
    levels_.precondition(wA, rA);
}


// ************************************************************************* //
