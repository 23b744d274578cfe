/*---------------------------------------------------------------------------*\
  ligfoam: HDF5 field snapshots of a TFM run for the DEM/TFM comparison.
  Built against OpenFOAM v1912 (www.openfoam.com); GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "fieldSnapshots.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "Pstream.H"
#include "OSspecific.H"

#include "coupling/FieldSnapshotSchema.hpp"
#include "coupling/Hdf5Attributes.hpp"

#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(fieldSnapshots, 0);
    addToRunTimeSelectionTable(functionObject, fieldSnapshots, dictionary);
}
}

namespace
{

namespace schema = ligfoam::coupling::field_schema;

//- The nominal cell size [m]: 3.333 mm, so that n = round(L/cell) gives the
//  45 x 60 x 3 grid of cases/tfm (round(0.2/3.3e-3) would be 61)
constexpr double nominalCellSize = 0.01/3.0;

//- The root attributes, written by coupling/Hdf5Attributes.hpp; a refused one ends the run
void writeStringAttribute(hid_t object, const char* name, const std::string& value)
{
    if (!ligfoam::coupling::hdf5::writeStringAttribute(object, name, value))
    {
        FatalErrorInFunction
            << "cannot write the HDF5 attribute " << name << Foam::exit(Foam::FatalError);
    }
}

template<class T>
void writeArrayAttribute
(
    hid_t object, const char* name, hid_t fileType, hid_t memType,
    const std::vector<T>& values
)
{
    if
    (
        !ligfoam::coupling::hdf5::writeNumberAttribute
        (
            object, name, fileType, memType, values.data(), values.size()
        )
    )
    {
        FatalErrorInFunction
            << "cannot write the HDF5 attribute " << name << Foam::exit(Foam::FatalError);
    }
}

//- An extendible dataset of frames of shape `frame`, chunked one frame a chunk
hid_t createFrameDataset
(
    hid_t file, const char* name, hid_t type, const std::vector<hsize_t>& frame
)
{
    std::vector<hsize_t> dims{0}, maxDims{H5S_UNLIMITED}, chunk{1};
    for (const hsize_t d : frame)
    {
        dims.push_back(d);
        maxDims.push_back(d);
        chunk.push_back(d);
    }
    const int rank = static_cast<int>(dims.size());
    const hid_t space = H5Screate_simple(rank, dims.data(), maxDims.data());
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(props, rank, chunk.data());
    const hid_t set = H5Dcreate2(file, name, type, space, H5P_DEFAULT, props, H5P_DEFAULT);
    H5Pclose(props);
    H5Sclose(space);
    return set;
}

//- Append one row (frame) of `frame` shape to an extendible dataset
void appendRow
(
    hid_t set, hid_t memType, hsize_t row, const std::vector<hsize_t>& frame,
    const void* data
)
{
    std::vector<hsize_t> dims{row + 1}, start{row}, count{1};
    for (const hsize_t d : frame)
    {
        dims.push_back(d);
        start.push_back(0);
        count.push_back(d);
    }
    const int rank = static_cast<int>(dims.size());
    H5Dset_extent(set, dims.data());
    const hid_t fileSpace = H5Dget_space(set);
    H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    const hid_t memSpace = H5Screate_simple(rank, count.data(), nullptr);
    H5Dwrite(set, memType, memSpace, fileSpace, H5P_DEFAULT, data);
    H5Sclose(memSpace);
    H5Sclose(fileSpace);
}

//- Open an existing frame dataset and cut it to `frames` frames
hid_t openFrameDataset(hid_t file, const char* name, hsize_t frames)
{
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    if (set < 0)
    {
        return set;
    }
    const hid_t space = H5Dget_space(set);
    std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    dims[0] = std::min(dims[0], frames);
    H5Dset_extent(set, dims.data());
    return set;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::fieldSnapshots::mapCells()
{
    const vector dx
    (
        bedSize_.x()/nx_, bedSize_.y()/ny_, bedSize_.z()/nz_
    );
    const vectorField& C = mesh_.C();
    const scalarField& V = mesh_.V();
    const scalar cellVolume = dx.x()*dx.y()*dx.z();
    constexpr scalar tol = 1e-6;   // of a cell: blockMesh points are exact to round-off

    localGridIndex_.setSize(C.size());
    forAll(C, celli)
    {
        label index[3];
        for (direction d = 0; d < 3; ++d)
        {
            const scalar q = C[celli][d]/dx[d] - 0.5;
            const scalar nearest = std::round(q);
            const label n = (d == 0 ? nx_ : d == 1 ? ny_ : nz_);
            if (std::abs(q - nearest) > tol || nearest < 0 || nearest >= n)
            {
                FatalErrorInFunction
                    << "function object " << name() << ": cell " << celli
                    << " centre " << C[celli] << " is not the centre of a cell of the "
                    << nx_ << " x " << ny_ << " x " << nz_ << " grid on bedSize "
                    << bedSize_ << " (allowed: a mesh that is this grid; set "
                    << "'cells' and 'bedSize' to match the mesh)" << exit(FatalError);
            }
            index[d] = label(nearest);
        }
        if (std::abs(V[celli] - cellVolume) > tol*cellVolume)
        {
            FatalErrorInFunction
                << "function object " << name() << ": cell " << celli << " volume "
                << V[celli] << " m^3 differs from the grid cell's " << cellVolume
                << " m^3 (allowed: a mesh that is the grid)" << exit(FatalError);
        }
        localGridIndex_[celli] = (index[2]*ny_ + index[1])*nx_ + index[0];
    }

    gridIndexByProc_.setSize(Pstream::nProcs());
    gridIndexByProc_[Pstream::myProcNo()] = localGridIndex_;
    Pstream::gatherList(gridIndexByProc_);

    if (Pstream::master())
    {
        labelList hits(nx_*ny_*nz_, 0);
        for (const labelList& indices : gridIndexByProc_)
        {
            for (const label i : indices)
            {
                ++hits[i];
            }
        }
        forAll(hits, i)
        {
            if (hits[i] != 1)
            {
                FatalErrorInFunction
                    << "function object " << name() << ": grid cell (ix iy iz) = ("
                    << i % nx_ << ' ' << (i/nx_) % ny_ << ' ' << i/(nx_*ny_)
                    << ") holds " << hits[i] << " mesh cells (allowed: exactly 1)"
                    << exit(FatalError);
            }
        }
    }
}


std::string Foam::functionObjects::fieldSnapshots::makeCaseJson
(
    const dictionary& dict
) const
{
    nlohmann::json j;
    j["source"] = "TFM";
    j["solver"] =
        time_.controlDict().lookupOrDefault<word>("application", "unknown");
    j["caseName"] = std::string(time_.globalCaseName());
    j["alphaField"] = std::string(alphaName_);
    j["velocityField"] = std::string(UName_);
    if (!ThetaName_.empty())
    {
        j["granularTemperatureField"] = std::string(ThetaName_);
    }

    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
    nlohmann::json patches = nlohmann::json::object();
    const label nPatches = mesh_.boundaryMesh().nNonProcessor();
    for (label patchi = 0; patchi < nPatches; ++patchi)
    {
        patches[std::string(mesh_.boundary()[patchi].name())] =
            std::string(U.boundaryField()[patchi].type());
    }
    j["velocityPatchTypes"] = patches;

    if (dict.found("caseInfo"))
    {
        for (const entry& e : dict.subDict("caseInfo"))
        {
            ITstream& is = e.stream();
            token t(is);
            const std::string key(e.keyword());
            if (t.isNumber())
            {
                j[key] = t.number();
            }
            else if (t.isWord())
            {
                j[key] = std::string(t.wordToken());
            }
            else if (t.isString())
            {
                j[key] = std::string(t.stringToken());
            }
            else
            {
                FatalIOErrorInFunction(dict)
                    << "function object " << name() << ": caseInfo entry '" << key
                    << "' is not a word, string or number (allowed: those)"
                    << exit(FatalIOError);
            }
        }
    }
    return j.dump();
}


void Foam::functionObjects::fieldSnapshots::createFile()
{
    if (isFile(file_) && !overwrite_)
    {
        FatalErrorInFunction
            << "function object " << name() << ": file " << file_
            << " exists (remove it or set 'overwrite true')" << exit(FatalError);
    }
    mkDir(file_.path());
    fileId_ = H5Fcreate(file_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (fileId_ < 0)
    {
        FatalErrorInFunction
            << "function object " << name() << ": cannot create HDF5 file "
            << file_ << exit(FatalError);
    }
    writeStringAttribute(fileId_, schema::attrSchema, schema::schemaName);
    writeArrayAttribute<std::int64_t>
    (
        fileId_, schema::attrVersion, H5T_STD_I64LE, H5T_NATIVE_INT64,
        {schema::version}
    );
    writeStringAttribute(fileId_, schema::attrUnits, schema::unitsJson);
    writeStringAttribute(fileId_, schema::attrCase, caseJson_);
    writeArrayAttribute<double>
    (
        fileId_, schema::attrBedSize, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
        {bedSize_.x(), bedSize_.y(), bedSize_.z()}
    );
    writeArrayAttribute<std::int64_t>
    (
        fileId_, schema::attrGridCells, H5T_STD_I64LE, H5T_NATIVE_INT64,
        {nx_, ny_, nz_}
    );

    H5Gclose(H5Gcreate2(fileId_, schema::framesGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Gclose(H5Gcreate2(fileId_, schema::fieldsGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    const std::vector<hsize_t> grid{hsize_t(nz_), hsize_t(ny_), hsize_t(nx_)};
    alphaSet_ = createFrameDataset(fileId_, schema::solidsFraction, H5T_IEEE_F64LE, grid);
    velocitySet_ = createFrameDataset
    (
        fileId_, schema::solidsVelocity, H5T_IEEE_F64LE,
        {hsize_t(nz_), hsize_t(ny_), hsize_t(nx_), 3}
    );
    if (!ThetaName_.empty())
    {
        ThetaSet_ = createFrameDataset(fileId_, schema::granularTemperature, H5T_IEEE_F64LE, grid);
    }
    timeSet_ = createFrameDataset(fileId_, schema::frameTime, H5T_IEEE_F64LE, {});
    stepSet_ = createFrameDataset(fileId_, schema::frameStep, H5T_STD_I64LE, {});
    H5Fflush(fileId_, H5F_SCOPE_GLOBAL);
}


void Foam::functionObjects::fieldSnapshots::resumeFile()
{
    fileId_ = H5Fopen(file_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (fileId_ < 0)
    {
        FatalErrorInFunction
            << "function object " << name() << ": resume: cannot open " << file_
            << " with HDF5 (damaged?); it is left as it is" << exit(FatalError);
    }
    std::vector<std::int64_t> cells(3, 0);
    const hid_t attr = H5Aopen(fileId_, schema::attrGridCells, H5P_DEFAULT);
    if (attr < 0 || H5Aread(attr, H5T_NATIVE_INT64, cells.data()) < 0
     || cells != std::vector<std::int64_t>{nx_, ny_, nz_})
    {
        FatalErrorInFunction
            << "function object " << name() << ": resume: " << file_ << " holds a grid of "
            << cells[0] << " x " << cells[1] << " x " << cells[2] << " cells, this run writes "
            << nx_ << " x " << ny_ << " x " << nz_ << " (a file of another case?); it is left as it is"
            << exit(FatalError);
    }
    H5Aclose(attr);

    // /frames/time is written last per frame: its rows are the complete frames.
    // Keep those up to the start time (half a step of round-off).
    timeSet_ = openFrameDataset(fileId_, schema::frameTime, H5S_UNLIMITED);
    const hid_t space = H5Dget_space(timeSet_);
    hsize_t written = 0;
    H5Sget_simple_extent_dims(space, &written, nullptr);
    H5Sclose(space);
    std::vector<double> times(written);
    if (written)
    {
        H5Dread(timeSet_, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times.data());
    }
    const double startTime = time_.value() + 0.5*time_.deltaTValue();
    hsize_t keep = 0;
    while (keep < written && times[keep] <= startTime)
    {
        ++keep;
    }
    H5Dclose(timeSet_);
    timeSet_ = openFrameDataset(fileId_, schema::frameTime, keep);
    stepSet_ = openFrameDataset(fileId_, schema::frameStep, keep);
    alphaSet_ = openFrameDataset(fileId_, schema::solidsFraction, keep);
    velocitySet_ = openFrameDataset(fileId_, schema::solidsVelocity, keep);
    if (timeSet_ < 0 || stepSet_ < 0 || alphaSet_ < 0 || velocitySet_ < 0)
    {
        FatalErrorInFunction
            << "function object " << name() << ": resume: " << file_
            << " lacks a frame dataset of the schema; it is left as it is" << exit(FatalError);
    }
    if (!ThetaName_.empty())
    {
        if (H5Lexists(fileId_, schema::granularTemperature, H5P_DEFAULT) <= 0)
        {
            FatalErrorInFunction
                << "function object " << name() << ": resume: " << file_ << " was written without "
                << schema::granularTemperature << " (its " << label(keep) << " frames have no Theta);"
                << " resume it without granularTemperature, or start the run anew; it is left as it is"
                << exit(FatalError);
        }
        ThetaSet_ = openFrameDataset(fileId_, schema::granularTemperature, keep);
    }
    H5Fflush(fileId_, H5F_SCOPE_GLOBAL);
    frames_ = keep;
    Info<< type() << ' ' << name() << ": resuming " << file_ << " after frame " << label(keep)
        << " (t <= " << time_.value() << "), " << label(written - keep) << " later frame(s) dropped"
        << nl << endl;
}


void Foam::functionObjects::fieldSnapshots::closeFile()
{
    for (std::int64_t* id : {&alphaSet_, &velocitySet_, &ThetaSet_, &timeSet_, &stepSet_})
    {
        if (*id >= 0)
        {
            H5Dclose(*id);
            *id = -1;
        }
    }
    if (fileId_ >= 0)
    {
        H5Fclose(fileId_);
        fileId_ = -1;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::fieldSnapshots::fieldSnapshots
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    alphaName_("alpha.particles"),
    UName_("U.particles"),
    ThetaName_(),
    file_("fieldSnapshots.h5"),
    bedSize_(Zero),
    nx_(0),
    ny_(0),
    nz_(0),
    overwrite_(false),
    resume_(false),
    fileId_(-1),
    alphaSet_(-1),
    velocitySet_(-1),
    ThetaSet_(-1),
    timeSet_(-1),
    stepSet_(-1),
    frames_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::functionObjects::fieldSnapshots::~fieldSnapshots()
{
    closeFile();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::fieldSnapshots::read(const dictionary& dict)
{
    if (fileId_ >= 0 || localGridIndex_.size())
    {
        return true;   // the grid and the file are fixed once frames are written
    }
    fvMeshFunctionObject::read(dict);
    alphaName_ = dict.lookupOrDefault<word>("alpha", "alpha.particles");
    UName_ = dict.lookupOrDefault<word>("U", "U.particles");
    ThetaName_ = dict.lookupOrDefault<word>("granularTemperature", word::null);
    file_ = dict.lookupOrDefault<fileName>("file", "fieldSnapshots.h5");
    file_.expand();
    if (!file_.isAbsolute())
    {
        file_ = time_.globalPath()/file_;
    }
    overwrite_ = dict.lookupOrDefault<bool>("overwrite", false);
    resume_ = dict.lookupOrDefault<bool>("resume", false);
    if (overwrite_ && resume_)
    {
        FatalIOErrorInFunction(dict)
            << "function object " << name() << ": overwrite and resume are both set"
            << " (allowed: at most one)" << exit(FatalIOError);
    }

    const boundBox& bb = mesh_.bounds();
    bedSize_ = dict.lookupOrDefault<vector>("bedSize", bb.max());
    if (mag(bb.min()) > 1e-9*mag(bb.max()))
    {
        FatalIOErrorInFunction(dict)
            << "function object " << name() << ": mesh bounds start at " << bb.min()
            << " (allowed: the bed grid starts at the origin)" << exit(FatalIOError);
    }
    for (direction d = 0; d < 3; ++d)
    {
        if (!(bedSize_[d] > 0))
        {
            FatalIOErrorInFunction(dict)
                << "function object " << name() << ": bedSize " << bedSize_
                << " (allowed: three positive lengths in m)" << exit(FatalIOError);
        }
    }
    if (dict.found("cells"))
    {
        const labelList cells(dict.get<labelList>("cells"));
        if (cells.size() != 3 || min(cells) < 1)
        {
            FatalIOErrorInFunction(dict)
                << "function object " << name() << ": cells " << cells
                << " (allowed: (nx ny nz), each >= 1)" << exit(FatalIOError);
        }
        nx_ = cells[0];
        ny_ = cells[1];
        nz_ = cells[2];
    }
    else
    {
        nx_ = max(label(1), label(std::round(bedSize_.x()/nominalCellSize)));
        ny_ = max(label(1), label(std::round(bedSize_.y()/nominalCellSize)));
        nz_ = max(label(1), label(std::round(bedSize_.z()/nominalCellSize)));
    }
    if (functionObject::postProcess)
    {
        // -postProcess constructs the function objects before it reads the fields: the file
        // is opened at the first write
        dict_ = dict;
        return true;
    }
    return open(dict);
}


bool Foam::functionObjects::fieldSnapshots::open(const dictionary& dict)
{
    if (!mesh_.foundObject<volScalarField>(alphaName_))
    {
        FatalIOErrorInFunction(dict)
            << "function object " << name() << ": no field '" << alphaName_
            << "' (set 'alpha' to the solids volume fraction field)" << exit(FatalIOError);
    }
    if (!mesh_.foundObject<volVectorField>(UName_))
    {
        FatalIOErrorInFunction(dict)
            << "function object " << name() << ": no field '" << UName_
            << "' (set 'U' to the solids velocity field)" << exit(FatalIOError);
    }

    if (!ThetaName_.empty() && !mesh_.foundObject<volScalarField>(ThetaName_))
    {
        FatalIOErrorInFunction(dict)
            << "function object " << name() << ": no field '" << ThetaName_
            << "' (granularTemperature: the kinetic theory's Theta, e.g. Theta.particles; "
            << "leave it out for a run without one)" << exit(FatalIOError);
    }

    caseJson_ = makeCaseJson(dict);
    mapCells();
    if (Pstream::master())
    {
        if (resume_ && isFile(file_))
        {
            resumeFile();
        }
        else
        {
            createFile();
        }
    }
    Info<< type() << ' ' << name() << ": " << alphaName_ << ", " << UName_;
    if (!ThetaName_.empty())
    {
        Info<< ", " << ThetaName_;
    }
    Info<< " on " << nx_ << " x " << ny_ << " x " << nz_ << " cells into " << file_
        << nl << endl;
    return true;
}


bool Foam::functionObjects::fieldSnapshots::execute()
{
    return true;
}


bool Foam::functionObjects::fieldSnapshots::write()
{
    if (functionObject::postProcess && localGridIndex_.empty())
    {
        open(dict_);
    }
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>(alphaName_);
    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);

    List<scalarField> alphaByProc(Pstream::nProcs());
    List<vectorField> UByProc(Pstream::nProcs());
    List<scalarField> ThetaByProc(Pstream::nProcs());
    alphaByProc[Pstream::myProcNo()] = alpha.primitiveField();
    UByProc[Pstream::myProcNo()] = U.primitiveField();
    if (!ThetaName_.empty())
    {
        ThetaByProc[Pstream::myProcNo()] =
            mesh_.lookupObject<volScalarField>(ThetaName_).primitiveField();
    }
    Pstream::gatherList(alphaByProc);
    Pstream::gatherList(UByProc);
    if (!ThetaName_.empty())
    {
        Pstream::gatherList(ThetaByProc);
    }

    if (Pstream::master())
    {
        const label nCells = nx_*ny_*nz_;
        std::vector<double> alphaGrid(nCells), UGrid(3*nCells), ThetaGrid(ThetaName_.empty() ? 0 : nCells);
        forAll(gridIndexByProc_, proci)
        {
            const labelList& indices = gridIndexByProc_[proci];
            forAll(indices, i)
            {
                const label g = indices[i];
                alphaGrid[g] = alphaByProc[proci][i];
                if (!ThetaGrid.empty())
                {
                    ThetaGrid[g] = ThetaByProc[proci][i];
                }
                for (direction d = 0; d < 3; ++d)
                {
                    UGrid[3*g + d] = UByProc[proci][i][d];
                }
            }
        }
        const std::vector<hsize_t> grid{hsize_t(nz_), hsize_t(ny_), hsize_t(nx_)};
        const std::vector<hsize_t> vgrid{hsize_t(nz_), hsize_t(ny_), hsize_t(nx_), 3};
        const hsize_t row = frames_;
        appendRow(alphaSet_, H5T_NATIVE_DOUBLE, row, grid, alphaGrid.data());
        appendRow(velocitySet_, H5T_NATIVE_DOUBLE, row, vgrid, UGrid.data());
        if (!ThetaGrid.empty())
        {
            appendRow(ThetaSet_, H5T_NATIVE_DOUBLE, row, grid, ThetaGrid.data());
        }
        const std::int64_t step = time_.timeIndex();
        const double t = time_.value();
        appendRow(stepSet_, H5T_NATIVE_INT64, row, {}, &step);
        appendRow(timeSet_, H5T_NATIVE_DOUBLE, row, {}, &t);   // last: the frame is now in
        H5Fflush(fileId_, H5F_SCOPE_GLOBAL);
    }
    ++frames_;
    Log << type() << ' ' << name() << ": frame " << frames_ << " at t = "
        << time_.value() << nl << endl;
    return true;
}


// ************************************************************************* //
