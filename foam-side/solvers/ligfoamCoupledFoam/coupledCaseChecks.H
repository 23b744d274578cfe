/*---------------------------------------------------------------------------*\
Function
    Foam::checkCoupledCase and the checks it is made of

Description
    Foam::checkGasAfterStep: the run-time guard on the gas after each step.

    The checks of a coupled case that need no LIGGGHTS: the mesh is a uniform
    Cartesian grid coinciding with the DEM box, deltaT is a whole number of
    DEM steps, the snapshot period a whole number of CFD steps, and the
    packed-bed restart exists. Each is a FatalError naming the files, the
    values given and what is allowed. The solver runs them all before
    LIGGGHTS starts; ligfoamCoupledFoam -check-only runs only them.

SourceFiles
    coupledCaseChecks.C
\*---------------------------------------------------------------------------*/

#ifndef coupledCaseChecks_H
#define coupledCaseChecks_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"

#include <cstdint>

#include "coupling/CouplingSchedule.hpp"
#include "coupling/MeshQuery.hpp"
#include "couplingPropertiesReader.H"

namespace Foam
{

//- `file` relative to the case directory (not processorN) unless absolute,
//  with environment variables expanded.
fileName inCaseDirectory(const Time& runTime, const fileName& file);

//- The mesh's bounding box must be the DEM box (0 0 0) (W H Z).
void checkMeshIsDemBox
(
    const ::ligfoam::coupling::GridMeshQuery& mesh,
    const ::ligfoam::dem::BedBox& box
);

//- DEM steps per CFD step; deltaT must be a whole number of DEM steps.
::ligfoam::coupling::CouplingSchedule checkedSchedule
(
    const scalar cfdTimeStep,
    const double demTimeStep
);

//- DEM steps between snapshots (0: none); the period must be a whole number
//  of CFD steps.
std::int64_t checkedSnapshotSteps
(
    const ::ligfoam::coupling::CouplingSettings& settings,
    const ::ligfoam::coupling::CouplingSchedule& schedule
);

//- A field read at the start (the case's initial fields, or a checkpoint's)
//  must be finite in every cell or face: a FatalError (collective) naming the
//  file, the place of the first bad value (`centres`: mesh.C() or mesh.Cf())
//  and its rank otherwise. Before LIGGGHTS sees the gas (a NaN there would
//  end the run in a floating-point trap of the drag, or spread without one).
template<class Type, template<class> class PatchField, class GeoMesh>
void checkReadFieldFinite
(
    const GeometricField<Type, PatchField, GeoMesh>& field,
    const vectorField& centres
);

//- All of the above, and the restart file (unless resuming from a checkpoint,
//  which names its own).
void checkCoupledCase
(
    const fvMesh& mesh,
    const couplingInput& input,
    const scalar cfdTimeStep,
    const bool resuming
);

//- After a CFD step, before LIGGGHTS sees the gas and before anything of the
//  step is written: U and p_rgh finite, and the interstitial Courant number
//  0.5 sum_f |phi_f| dt / (eps V) at most maxCourant in every cell. Otherwise
//  a FatalError on every rank naming the step, the time and a cell (the last
//  checkpoint stays intact).
void checkGasAfterStep
(
    const volVectorField& U,
    const volScalarField& p_rgh,
    const surfaceScalarField& phi,
    const volScalarField& voidfraction,
    const scalar maxCourant
);

} // End namespace Foam

#ifdef NoRepository
    #include "coupledCaseChecksTemplates.C"
#endif

#endif
