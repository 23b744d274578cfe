#include "SnapshotTestWriter.hpp"

#include "coupling/Hdf5Attributes.hpp"
#include "coupling/ParticleSnapshotSchema.hpp"

#include <hdf5.h>

#include <stdexcept>

namespace ligfoam::analysis::testing {

namespace schema = coupling::snapshot_schema;

namespace {

void check(bool ok, const char* what) {
    if (!ok) throw std::runtime_error(std::string("SnapshotTestWriter: ") + what);
}

void check(herr_t status, const char* what) { check(status >= 0, what); }

void writeStringAttribute(hid_t file, const char* name, const std::string& value) {
    check(coupling::hdf5::writeStringAttribute(file, name, value), name);
}

void writeNumberAttribute(hid_t file, const char* name, hid_t fileType, hid_t memType, const void* values,
                          hsize_t count) {
    check(coupling::hdf5::writeNumberAttribute(file, name, fileType, memType, values, count), name);
}

void createExtendible(hid_t file, const char* name, hid_t type, hsize_t columns, hsize_t chunkRows) {
    const int rank = columns == 1 ? 1 : 2;
    const hsize_t dims[2] = {0, columns};
    const hsize_t maxDims[2] = {H5S_UNLIMITED, columns};
    const hsize_t chunk[2] = {chunkRows, columns};
    const hid_t space = H5Screate_simple(rank, dims, maxDims);
    const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(plist, rank, chunk);
    const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    const hid_t set = H5Dcreate2(file, name, type, space, lcpl, plist, H5P_DEFAULT);
    if (set < 0) throw std::runtime_error(std::string("SnapshotTestWriter: cannot create ") + name);
    H5Dclose(set);
    H5Pclose(lcpl);
    H5Pclose(plist);
    H5Sclose(space);
}

void appendRows(hid_t file, const char* name, hid_t memType, const void* data, hsize_t oldRows, hsize_t rows,
                hsize_t columns) {
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    const hsize_t newDims[2] = {oldRows + rows, columns};
    check(H5Dset_extent(set, newDims), name);
    if (rows > 0) {
        const hid_t fileSpace = H5Dget_space(set);
        const hsize_t start[2] = {oldRows, 0};
        const hsize_t count[2] = {rows, columns};
        H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start, nullptr, count, nullptr);
        const hid_t memSpace = H5Screate_simple(columns == 1 ? 1 : 2, count, nullptr);
        check(H5Dwrite(set, memType, memSpace, fileSpace, H5P_DEFAULT, data), name);
        H5Sclose(memSpace);
        H5Sclose(fileSpace);
    }
    H5Dclose(set);
}

void shrink(hid_t file, const char* name, hsize_t rows, hsize_t columns) {
    if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return;
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    const hsize_t dims[2] = {rows, columns};
    check(H5Dset_extent(set, dims), name);
    H5Dclose(set);
}

}  // namespace

SnapshotTestWriter::SnapshotTestWriter(const std::string& path, const BedSize& bed, SnapshotFaults faults)
    : faults_(std::move(faults)) {
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) throw std::runtime_error("SnapshotTestWriter: cannot create " + path);
    writeStringAttribute(file_, schema::attrSchema,
                         faults_.schemaName.empty() ? std::string(schema::schemaName) : faults_.schemaName);
    const std::int64_t version = faults_.version < 0 ? schema::version : faults_.version;
    writeNumberAttribute(file_, schema::attrVersion, H5T_STD_I64LE, H5T_NATIVE_INT64, &version, 0);
    writeStringAttribute(file_, schema::attrUnits, schema::unitsJson);
    writeStringAttribute(file_, schema::attrCase, R"({"case":"synthetic","restitution":0.9})");
    const double size[3] = {bed.width, bed.height, bed.thickness};
    writeNumberAttribute(file_, schema::attrBedSize, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, size, 3);
    const struct {
        const char* name;
        hid_t type;
        hsize_t columns;
        hsize_t chunk;
    } sets[] = {{schema::frameTime, H5T_IEEE_F64LE, 1, 1024},         {schema::frameStep, H5T_STD_I64LE, 1, 1024},
                {schema::frameOffset, H5T_STD_I64LE, 1, 1024},        {schema::frameCount, H5T_STD_I64LE, 1, 1024},
                {schema::particleId, H5T_STD_I64LE, 1, 65536},        {schema::particlePosition, H5T_IEEE_F64LE, 3, 21846},
                {schema::particleVelocity, H5T_IEEE_F64LE, 3, 21846}, {schema::particleDiameter, H5T_IEEE_F64LE, 1, 65536}};
    for (const auto& s : sets) {
        if (faults_.omitDataset == s.name) continue;
        createExtendible(file_, s.name, s.type, s.columns, s.chunk);
    }
}

void SnapshotTestWriter::append(const SnapshotFrame& frame) {
    const auto n = static_cast<hsize_t>(frame.diameter.size());
    if (frame.position.size() != 3 * n || frame.velocity.size() != 3 * n) {
        throw std::invalid_argument("SnapshotTestWriter::append: position/velocity must be 3 x diameter.size()");
    }
    std::vector<std::int64_t> ids(n);
    for (auto& id : ids) id = nextId_++;
    const auto old = static_cast<hsize_t>(rows_);
    auto put = [&](const char* name, hid_t type, const void* data, hsize_t oldRows, hsize_t rows, hsize_t cols) {
        if (faults_.omitDataset != name) appendRows(file_, name, type, data, oldRows, rows, cols);
    };
    put(schema::particleId, H5T_NATIVE_INT64, ids.data(), old, n, 1);
    put(schema::particlePosition, H5T_NATIVE_DOUBLE, frame.position.data(), old, n, 3);
    put(schema::particleVelocity, H5T_NATIVE_DOUBLE, frame.velocity.data(), old, n, 3);
    put(schema::particleDiameter, H5T_NATIVE_DOUBLE, frame.diameter.data(), old, n, 1);
    const auto f = static_cast<hsize_t>(frames_);
    const std::int64_t offset = rows_, count = static_cast<std::int64_t>(n);
    put(schema::frameTime, H5T_NATIVE_DOUBLE, &frame.time, f, 1, 1);
    put(schema::frameStep, H5T_NATIVE_INT64, &frame.step, f, 1, 1);
    put(schema::frameOffset, H5T_NATIVE_INT64, &offset, f, 1, 1);
    put(schema::frameCount, H5T_NATIVE_INT64, &count, f, 1, 1);
    rows_ += count;
    ++frames_;
    H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

SnapshotTestWriter::~SnapshotTestWriter() {
    if (faults_.dropParticleRows > 0) {
        const auto rows = static_cast<hsize_t>(std::max<std::int64_t>(0, rows_ - faults_.dropParticleRows));
        shrink(file_, schema::particleId, rows, 1);
        shrink(file_, schema::particlePosition, rows, 3);
        shrink(file_, schema::particleVelocity, rows, 3);
        shrink(file_, schema::particleDiameter, rows, 1);
    }
    if (faults_.dropLastFrameTimeRow && frames_ > 0) {
        shrink(file_, schema::frameTime, static_cast<hsize_t>(frames_ - 1), 1);
    }
    H5Fclose(file_);
}

}  // namespace ligfoam::analysis::testing
