#include "analysis/SnapshotReader.hpp"

#include "analysis/CalibrationError.hpp"
#include "coupling/ParticleSnapshotSchema.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include "Hdf5Support.hpp"

#include <algorithm>
#include <array>

namespace ligfoam::analysis {

namespace schema = coupling::snapshot_schema;

namespace {

using hdf5::Handle;
using hdf5::QuietHdf5;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw CalibrationError(fmt::format("snapshot file '{}': {}", path, what));
}

std::string readStringAttribute(const std::string& path, hid_t file, const char* name) {
    return hdf5::readStringAttribute(file, name, [&](const std::string& what) { fail(path, what); });
}

// Opens a dataset and checks its class, rank and second dimension; returns rows.
hid_t openDataset(const std::string& path, hid_t file, const char* name, H5T_class_t cls, int rank,
                  hsize_t columns, hsize_t& rows, hid_t access = H5P_DEFAULT) {
    if (H5Lexists(file, name, H5P_DEFAULT) <= 0) {
        fail(path, fmt::format("dataset '/{}' is missing (the schema needs it)", name));
    }
    const hid_t set = H5Dopen2(file, name, access);
    if (set < 0) fail(path, fmt::format("'/{}' is not a dataset", name));
    Handle type{H5Dget_type(set), H5Tclose};
    Handle space{H5Dget_space(set), H5Sclose};
    const int actualRank = H5Sget_simple_extent_ndims(space.id);
    std::array<hsize_t, 2> dims{0, 0};
    if (actualRank >= 1 && actualRank <= 2) H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
    const char* clsName = cls == H5T_FLOAT ? "floating-point" : "integer";
    if (H5Tget_class(type.id) != cls || actualRank != rank || (rank == 2 && dims[1] != columns)) {
        H5Dclose(set);
        fail(path, fmt::format("dataset '/{}' must be {} with shape {}; found rank {}{}", name, clsName,
                               rank == 2 ? fmt::format("(N x {})", columns) : std::string("(N)"), actualRank,
                               actualRank == 2 ? fmt::format(" ({} x {})", dims[0], dims[1])
                                               : fmt::format(" ({})", dims[0])));
    }
    rows = dims[0];
    return set;
}

template <typename T>
std::vector<T> readColumn(const std::string& path, hid_t file, const char* name, H5T_class_t cls, hid_t memType) {
    hsize_t rows = 0;
    Handle set{openDataset(path, file, name, cls, 1, 1, rows), H5Dclose};
    std::vector<T> v(rows);
    if (rows > 0 && H5Dread(set.id, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
        fail(path, fmt::format("cannot read dataset '/{}'", name));
    }
    return v;
}

void readRows(hid_t set, std::int64_t offset, std::int64_t count, hsize_t columns, double* out) {
    Handle fileSpace{H5Dget_space(set), H5Sclose};
    const hsize_t start[2] = {static_cast<hsize_t>(offset), 0};
    const hsize_t extent[2] = {static_cast<hsize_t>(count), columns};
    H5Sselect_hyperslab(fileSpace.id, H5S_SELECT_SET, start, nullptr, extent, nullptr);
    const int rank = columns == 1 ? 1 : 2;
    Handle memSpace{H5Screate_simple(rank, extent, nullptr), H5Sclose};
    if (H5Dread(set, H5T_NATIVE_DOUBLE, memSpace.id, fileSpace.id, H5P_DEFAULT, out) < 0) {
        throw CalibrationError("HDF5 read of particle rows failed");
    }
}

}  // namespace

SnapshotReader::SnapshotReader(const std::string& path) : path_(path) {
    QuietHdf5 quiet;
    if (H5Fis_hdf5(path.c_str()) <= 0) {
        fail(path, "cannot be opened as an HDF5 file (missing, unreadable or not HDF5)");
    }
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file_ < 0) fail(path, "cannot be opened as an HDF5 file");
    try {
        const std::string name = readStringAttribute(path, file_, schema::attrSchema);
        if (name != schema::schemaName) {
            fail(path, fmt::format("root attribute '{}' is '{}', expected '{}' (not a ligfoam particle snapshot)",
                                   schema::attrSchema, name, schema::schemaName));
        }
        if (H5Aexists(file_, schema::attrVersion) <= 0) {
            fail(path, fmt::format("root attribute '{}' is missing", schema::attrVersion));
        }
        std::int64_t version = 0;
        {
            Handle attr{H5Aopen(file_, schema::attrVersion, H5P_DEFAULT), H5Aclose};
            H5Aread(attr.id, H5T_NATIVE_INT64, &version);
        }
        if (version != schema::version) {
            fail(path, fmt::format("schema_version is {}; this reader reads version {}", version, schema::version));
        }
        if (H5Aexists(file_, schema::attrBedSize) <= 0) {
            fail(path, fmt::format("root attribute '{}' ([W H Z] in m) is missing", schema::attrBedSize));
        }
        {
            Handle attr{H5Aopen(file_, schema::attrBedSize, H5P_DEFAULT), H5Aclose};
            Handle space{H5Aget_space(attr.id), H5Sclose};
            if (H5Sget_simple_extent_npoints(space.id) != 3) {
                fail(path, fmt::format("root attribute '{}' must hold 3 numbers [W H Z]", schema::attrBedSize));
            }
            std::array<double, 3> size{};
            H5Aread(attr.id, H5T_NATIVE_DOUBLE, size.data());
            bed_ = BedSize{size[0], size[1], size[2]};
        }
        if (H5Aexists(file_, schema::attrCase) > 0) caseJson_ = readStringAttribute(path, file_, schema::attrCase);

        const auto time = readColumn<double>(path, file_, schema::frameTime, H5T_FLOAT, H5T_NATIVE_DOUBLE);
        const auto step = readColumn<std::int64_t>(path, file_, schema::frameStep, H5T_INTEGER, H5T_NATIVE_INT64);
        const auto offset = readColumn<std::int64_t>(path, file_, schema::frameOffset, H5T_INTEGER, H5T_NATIVE_INT64);
        const auto count = readColumn<std::int64_t>(path, file_, schema::frameCount, H5T_INTEGER, H5T_NATIVE_INT64);
        if (step.size() != time.size() || offset.size() != time.size() || count.size() != time.size()) {
            fail(path, fmt::format("inconsistent frame table: /{} has {} rows, /{} {}, /{} {}, /{} {}",
                                   schema::frameTime, time.size(), schema::frameStep, step.size(),
                                   schema::frameOffset, offset.size(), schema::frameCount, count.size()));
        }
        if (time.empty()) fail(path, "no frames (the frame table /frames is empty)");

        hsize_t rows[4] = {0, 0, 0, 0};
        // No chunk cache for the particle rows: each frame is read once, front to back, so a
        // cache only adds a copy (chunk -> cache -> buffer) and a fresh allocation per chunk (page
        // faults); uncached, HDF5 reads the rows straight into the frame buffer. The full-bed
        // read-only rate rises from about 5.7e7 to 7e7 particle-frames/s (bench/). Compressed
        // chunks would be decompressed again by the frame that shares them; the writers do not
        // compress.
        Handle access{H5Pcreate(H5P_DATASET_ACCESS), H5Pclose};
        H5Pset_chunk_cache(access.id, 0, 0, 1.0);
        positionSet_ = openDataset(path, file_, schema::particlePosition, H5T_FLOAT, 2, 3, rows[0], access.id);
        velocitySet_ = openDataset(path, file_, schema::particleVelocity, H5T_FLOAT, 2, 3, rows[1], access.id);
        diameterSet_ = openDataset(path, file_, schema::particleDiameter, H5T_FLOAT, 1, 1, rows[2], access.id);
        Handle ids{openDataset(path, file_, schema::particleId, H5T_INTEGER, 1, 1, rows[3]), H5Dclose};
        const hsize_t shortest = std::min({rows[0], rows[1], rows[2], rows[3]});
        rows_ = static_cast<std::int64_t>(shortest);
        for (std::size_t f = 0; f < time.size(); ++f) {
            if (offset[f] < 0 || count[f] < 0) {
                fail(path, fmt::format("frame {}: offset {} and count {} must be >= 0", f, offset[f], count[f]));
            }
            if (offset[f] + count[f] > rows_) {
                fail(path, fmt::format("frame {} (t = {} s) needs particle rows [{}, {}) but the shortest /particles "
                                       "dataset has {} rows (truncated file?)",
                                       f, time[f], offset[f], offset[f] + count[f], rows_));
            }
            frames_.push_back(FrameRecord{time[f], step[f], offset[f], count[f]});
        }
    } catch (...) {
        for (hid_t set : {positionSet_, velocitySet_, diameterSet_}) {
            if (set >= 0) H5Dclose(set);
        }
        H5Fclose(file_);
        throw;
    }
}

SnapshotReader::~SnapshotReader() {
    H5Dclose(positionSet_);
    H5Dclose(velocitySet_);
    H5Dclose(diameterSet_);
    H5Fclose(file_);
}

void SnapshotReader::readFrame(std::size_t i, ParticleFrameBuffer& buffer) const {
    const FrameRecord& f = frames_.at(i);
    const auto n = static_cast<std::size_t>(f.count);
    buffer.position.resize(3 * n);
    buffer.velocity.resize(3 * n);
    buffer.diameter.resize(n);
    if (n == 0) return;
    readRows(positionSet_, f.offset, f.count, 3, buffer.position.data());
    readRows(velocitySet_, f.offset, f.count, 3, buffer.velocity.data());
    readRows(diameterSet_, f.offset, f.count, 1, buffer.diameter.data());
}

}  // namespace ligfoam::analysis
