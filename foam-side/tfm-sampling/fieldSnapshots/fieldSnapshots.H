/*---------------------------------------------------------------------------*\
  ligfoam: HDF5 field snapshots of a TFM run for the DEM/TFM comparison.
  Built against OpenFOAM v1912 (www.openfoam.com); GPL-3.0-or-later, as OpenFOAM.
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::fieldSnapshots

Group
    grpUtilitiesFunctionObjects

Description
    Writes the solids volume fraction and the solids velocity of every cell,
    on the bed's Cartesian grid (nx x ny x nz cells of W/nx x H/ny x Z/nz),
    into one HDF5 file with ligfoam's field-snapshot schema
    (coupling/FieldSnapshotSchema.hpp, docs/field-snapshot-schema.md): root
    attributes schema, schema_version, units (JSON), case (JSON), bed_size,
    grid_cells; /frames/time, /frames/step; /fields/alpha_s (F x nz x ny x nx)
    and /fields/velocity (F x nz x ny x nx x 3), and with granularTemperature
    /fields/Theta (F x nz x ny x nx).  One frame per write of this
    function object: with writeControl adjustableRunTime the solver's time
    step is adjusted to land on every frame time (50 Hz: writeInterval 0.02).

    The mesh must be the grid: every cell centre at the centre of a distinct
    grid cell (tolerance 1e-6 of a cell) and every grid cell covered; the
    blockMesh of cases/tfm is.  Anything else is a fatal error naming the
    function object, the cell and its centre.

    Parallel runs: each rank maps its cells to grid indices once; per frame
    the master gathers the cell values (8100 cells x 4 doubles = 260 kB on
    the paper's grid) and writes the frame alone with the serial HDF5 API.
    The file is flushed after every frame; a frame is in the file once its
    /frames/time row is written, after its fields.  An existing file is an
    error unless overwrite or resume is set.

    Resume (a run restarted from its latest time directory): the existing
    file is opened, its grid must be this one, and the frames after the
    start time are dropped (written after the last field write, they are
    written again); frames are then appended.  Without a file it is created.
    A file written without Theta is not resumed with granularTemperature
    (its earlier frames would have none): a fatal error says so.

Usage
    \table
        Property  | Description                                | Required | Default
        type      | ligfoamFieldSnapshots                      | yes      |
        libs      | ("libligfoamTfmSampling.so")               | yes      |
        alpha     | solids volume fraction field               | no       | alpha.particles
        U         | solids velocity field                      | no       | U.particles
        granularTemperature | the kinetic theory's Theta field  | no       | none
        file      | output file (relative: to the case dir)    | no       | fieldSnapshots.h5
        bedSize   | (W H Z) of the grid [m]                    | no       | mesh bounds
        cells     | (nx ny nz) of the grid                     | no       | round(size/3.333e-3)
        caseInfo  | dictionary of words/numbers for case JSON  | no       | {}
        overwrite | replace an existing file                   | no       | false
        resume    | continue an existing file at the start time | no       | false
        writeControl / writeInterval | when frames are taken   | no       | timeStep / 1
    \endtable

    Example (cases/tfm/add_field_snapshots.py writes it as system/fieldSnapshots):
    \verbatim
    fieldSnapshots
    {
        type            ligfoamFieldSnapshots;
        libs            ("libligfoamTfmSampling.so");
        writeControl    adjustableRunTime;
        writeInterval   0.02;
        file            "fieldSnapshots.h5";
        caseInfo        { variant newBC; }
    }
    \endverbatim

SourceFiles
    fieldSnapshots.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_fieldSnapshots_H
#define functionObjects_fieldSnapshots_H

#include "fvMeshFunctionObject.H"
#include "labelList.H"
#include "vector.H"

#include <cstdint>
#include <string>

namespace Foam
{
namespace functionObjects
{

class fieldSnapshots
:
    public fvMeshFunctionObject
{
    // Private data

        word alphaName_;
        word UName_;
        //- Theta's field, or empty: no /fields/Theta
        word ThetaName_;
        fileName file_;
        vector bedSize_;
        label nx_, ny_, nz_;
        bool overwrite_;
        bool resume_;
        std::string caseJson_;

        //- -postProcess: the dictionary, for the open at the first write
        dictionary dict_;

        //- Grid index of each local cell
        labelList localGridIndex_;

        //- Master: the processors' grid indices (gathered once)
        List<labelList> gridIndexByProc_;

        //- Master: HDF5 ids (hid_t) of the open file and its datasets
        std::int64_t fileId_;
        std::int64_t alphaSet_, velocitySet_, ThetaSet_, timeSet_, stepSet_;
        label frames_;


    // Private Member Functions

        //- The fields checked, the case JSON, the cell map and the file
        //  (created or resumed)
        bool open(const dictionary& dict);

        //- Grid and mesh checks, cell-to-grid map, gathered on the master
        void mapCells();

        //- The case JSON (solver, fields, patch types of U, caseInfo)
        std::string makeCaseJson(const dictionary& dict) const;

        //- Master: create the file, its attributes and datasets
        void createFile();

        //- Master: open the existing file and drop its frames after the
        //  start time
        void resumeFile();

        void closeFile();

        fieldSnapshots(const fieldSnapshots&) = delete;
        void operator=(const fieldSnapshots&) = delete;


public:

    TypeName("ligfoamFieldSnapshots");


    // Constructors

        fieldSnapshots
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor: closes the file
    virtual ~fieldSnapshots();


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Nothing (frames are taken at writes)
        virtual bool execute();

        //- Gather and append one frame
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif
