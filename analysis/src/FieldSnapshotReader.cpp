#include "analysis/FieldSnapshotReader.hpp"

#include "analysis/CompareError.hpp"
#include "coupling/FieldSnapshotSchema.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include "Hdf5Support.hpp"

#include <array>

namespace ligfoam::analysis {

namespace schema = coupling::field_schema;

namespace {

using hdf5::Handle;
using hdf5::QuietHdf5;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw CompareError(fmt::format("field snapshot file '{}': {}", path, what));
}

std::string readStringAttribute(const std::string& path, hid_t file, const char* name) {
    return hdf5::readStringAttribute(file, name, [&](const std::string& what) { fail(path, what); });
}

template <typename T, std::size_t N>
std::array<T, N> readArrayAttribute(const std::string& path, hid_t file, const char* name, hid_t memType,
                                    const char* meaning) {
    if (H5Aexists(file, name) <= 0) fail(path, fmt::format("root attribute '{}' ({}) is missing", name, meaning));
    Handle attr{H5Aopen(file, name, H5P_DEFAULT), H5Aclose};
    Handle space{H5Aget_space(attr.id), H5Sclose};
    if (H5Sget_simple_extent_npoints(space.id) != static_cast<hssize_t>(N)) {
        fail(path, fmt::format("root attribute '{}' must hold {} numbers ({})", name, N, meaning));
    }
    std::array<T, N> values{};
    H5Aread(attr.id, memType, values.data());
    return values;
}

// Opens a dataset, checks class and rank, returns its dimensions.
hid_t openDataset(const std::string& path, hid_t file, const char* name, H5T_class_t cls,
                  std::vector<hsize_t>& dims, const std::string& expected) {
    if (H5Lexists(file, name, H5P_DEFAULT) <= 0) fail(path, fmt::format("dataset '/{}' is missing", name));
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    if (set < 0) fail(path, fmt::format("'/{}' is not a dataset", name));
    Handle type{H5Dget_type(set), H5Tclose};
    Handle space{H5Dget_space(set), H5Sclose};
    const int rank = H5Sget_simple_extent_ndims(space.id);
    std::vector<hsize_t> actual(static_cast<std::size_t>(std::max(rank, 0)));
    if (rank > 0) H5Sget_simple_extent_dims(space.id, actual.data(), nullptr);
    bool ok = H5Tget_class(type.id) == cls && actual.size() == dims.size();
    for (std::size_t d = 1; ok && d < dims.size(); ++d) ok = actual[d] == dims[d];
    if (!ok) {
        std::string shape;
        for (std::size_t d = 0; d < actual.size(); ++d) shape += fmt::format("{}{}", d ? " x " : "", actual[d]);
        H5Dclose(set);
        fail(path, fmt::format("dataset '/{}' must be {} of shape {}; found {} ({})", name,
                               cls == H5T_FLOAT ? "floating-point" : "integer", expected,
                               H5Tget_class(type.id) == cls ? "the right type" : "another type", shape));
    }
    dims = actual;
    return set;
}

template <typename T>
std::vector<T> readColumn(const std::string& path, hid_t file, const char* name, H5T_class_t cls, hid_t memType) {
    std::vector<hsize_t> dims{0};
    Handle set{openDataset(path, file, name, cls, dims, "(F)"), H5Dclose};
    std::vector<T> v(dims[0]);
    if (!v.empty() && H5Dread(set.id, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
        fail(path, fmt::format("cannot read dataset '/{}'", name));
    }
    return v;
}

void readFrameRows(hid_t set, std::size_t frame, const std::vector<hsize_t>& shape, double* out) {
    Handle fileSpace{H5Dget_space(set), H5Sclose};
    std::vector<hsize_t> start(shape.size() + 1, 0), count{1};
    start[0] = frame;
    count.insert(count.end(), shape.begin(), shape.end());
    H5Sselect_hyperslab(fileSpace.id, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    Handle memSpace{H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose};
    if (H5Dread(set, H5T_NATIVE_DOUBLE, memSpace.id, fileSpace.id, H5P_DEFAULT, out) < 0) {
        throw CompareError("HDF5 read of a field frame failed");
    }
}

}  // namespace

FieldSnapshotReader::FieldSnapshotReader(const std::string& path) : path_(path) {
    QuietHdf5 quiet;
    if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "cannot be opened as an HDF5 file (missing, unreadable or not HDF5)");
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file_ < 0) fail(path, "cannot be opened as an HDF5 file");
    try {
        const std::string name = readStringAttribute(path, file_, schema::attrSchema);
        if (name != schema::schemaName) {
            fail(path, fmt::format("root attribute '{}' is '{}', expected '{}' (not a ligfoam field snapshot)",
                                   schema::attrSchema, name, schema::schemaName));
        }
        const auto version = readArrayAttribute<std::int64_t, 1>(path, file_, schema::attrVersion, H5T_NATIVE_INT64,
                                                                 "the schema version")[0];
        if (version != schema::version) {
            fail(path, fmt::format("schema_version is {}; this reader reads version {}", version, schema::version));
        }
        const auto size = readArrayAttribute<double, 3>(path, file_, schema::attrBedSize, H5T_NATIVE_DOUBLE,
                                                        "[W H Z] in m");
        bed_ = BedSize{size[0], size[1], size[2]};
        const auto cells = readArrayAttribute<std::int64_t, 3>(path, file_, schema::attrGridCells, H5T_NATIVE_INT64,
                                                               "[nx ny nz]");
        for (int d = 0; d < 3; ++d) {
            if (cells[d] < 1 || cells[d] > 100000) {
                fail(path, fmt::format("root attribute '{}' = [{} {} {}]: each must be in [1, 100000]",
                                       schema::attrGridCells, cells[0], cells[1], cells[2]));
            }
            cells_[d] = static_cast<int>(cells[d]);
        }
        if (H5Aexists(file_, schema::attrCase) > 0) caseJson_ = readStringAttribute(path, file_, schema::attrCase);

        time_ = readColumn<double>(path, file_, schema::frameTime, H5T_FLOAT, H5T_NATIVE_DOUBLE);
        step_ = readColumn<std::int64_t>(path, file_, schema::frameStep, H5T_INTEGER, H5T_NATIVE_INT64);
        if (time_.empty()) fail(path, fmt::format("no frames (/{} is empty)", schema::frameTime));
        if (step_.size() < time_.size()) {
            fail(path, fmt::format("/{} has {} rows, fewer than the {} frames of /{}", schema::frameStep, step_.size(),
                                   time_.size(), schema::frameTime));
        }
        step_.resize(time_.size());
        const hsize_t nz = cells_[2], ny = cells_[1], nx = cells_[0];
        std::vector<hsize_t> alphaDims{0, nz, ny, nx}, velocityDims{0, nz, ny, nx, 3};
        alphaSet_ = openDataset(path, file_, schema::solidsFraction, H5T_FLOAT, alphaDims,
                                fmt::format("(F x {} x {} x {})", nz, ny, nx));
        velocitySet_ = openDataset(path, file_, schema::solidsVelocity, H5T_FLOAT, velocityDims,
                                   fmt::format("(F x {} x {} x {} x 3)", nz, ny, nx));
        if (alphaDims[0] < time_.size() || velocityDims[0] < time_.size()) {
            fail(path, fmt::format("/{} lists {} frames but /{} holds {} and /{} {} (truncated file?)",
                                   schema::frameTime, time_.size(), schema::solidsFraction, alphaDims[0],
                                   schema::solidsVelocity, velocityDims[0]));
        }
    } catch (...) {
        for (hid_t set : {alphaSet_, velocitySet_}) {
            if (set >= 0) H5Dclose(set);
        }
        H5Fclose(file_);
        throw;
    }
}

FieldSnapshotReader::~FieldSnapshotReader() {
    H5Dclose(alphaSet_);
    H5Dclose(velocitySet_);
    H5Fclose(file_);
}

void FieldSnapshotReader::readFrame(std::size_t i, std::vector<double>& alpha, std::vector<double>& velocity) const {
    const std::vector<hsize_t> shape{static_cast<hsize_t>(cells_[2]), static_cast<hsize_t>(cells_[1]),
                                     static_cast<hsize_t>(cells_[0])};
    const std::size_t n = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
    alpha.resize(n);
    velocity.resize(3 * n);
    readFrameRows(alphaSet_, i, shape, alpha.data());
    std::vector<hsize_t> vshape = shape;
    vshape.push_back(3);
    readFrameRows(velocitySet_, i, vshape, velocity.data());
}

}  // namespace ligfoam::analysis
