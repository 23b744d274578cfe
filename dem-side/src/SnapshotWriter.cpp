#include "dem/SnapshotWriter.hpp"

#include <hdf5.h>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "coupling/Hdf5Attributes.hpp"
#include "coupling/ParticleSnapshotSchema.hpp"

namespace ligfoam::dem {

namespace schema = coupling::snapshot_schema;
namespace hdf5 = coupling::hdf5;

namespace {

// Rows per chunk: 16384 particles (128 kB of doubles per column) — a full-bed frame is ~4
// chunks, and a frame table chunk holds 1024 frames.
constexpr hsize_t particleChunk = 16384;
constexpr hsize_t frameChunk = 1024;

void check(herr_t status, const char* what, const std::filesystem::path& file) {
    if (status < 0) throw std::runtime_error(fmt::format("HDF5: {} failed for '{}'", what, file.string()));
}

hid_t checkId(hid_t id, const char* what, const std::filesystem::path& file) {
    if (id < 0) throw std::runtime_error(fmt::format("HDF5: {} failed for '{}'", what, file.string()));
    return id;
}

void createExtendable(hid_t file, const char* name, hid_t type, int columns, hsize_t chunk,
                      const std::filesystem::path& path) {
    const hsize_t dims[2] = {0, static_cast<hsize_t>(columns)};
    const hsize_t maxDims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(columns)};
    const hsize_t chunkDims[2] = {chunk, static_cast<hsize_t>(columns)};
    const int rank = columns > 1 ? 2 : 1;
    hid_t space = checkId(H5Screate_simple(rank, dims, maxDims), "H5Screate_simple", path);
    hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(props, rank, chunkDims);
    hid_t set = checkId(H5Dcreate2(file, name, type, space, H5P_DEFAULT, props, H5P_DEFAULT), name, path);
    H5Dclose(set);
    H5Pclose(props);
    H5Sclose(space);
}

// Grows dataset `name` to `newRows` and writes `count` rows at `start` from `data` (collective;
// a rank with count = 0 takes part with an empty selection).
void appendRows(hid_t file, const char* name, hid_t memType, int columns, hsize_t newRows, hsize_t start,
                hsize_t count, const void* data, const std::filesystem::path& path) {
    hid_t set = checkId(H5Dopen2(file, name, H5P_DEFAULT), name, path);
    const hsize_t newDims[2] = {newRows, static_cast<hsize_t>(columns)};
    check(H5Dset_extent(set, newDims), "H5Dset_extent", path);
    hid_t fileSpace = H5Dget_space(set);
    const int rank = columns > 1 ? 2 : 1;
    const hsize_t offset[2] = {start, 0};
    const hsize_t extent[2] = {count, static_cast<hsize_t>(columns)};
    if (count > 0) {
        H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, offset, nullptr, extent, nullptr);
    } else {
        H5Sselect_none(fileSpace);
    }
    hid_t memSpace = H5Screate_simple(rank, extent, nullptr);
    if (count == 0) H5Sselect_none(memSpace);
    hid_t transfer = H5Pcreate(H5P_DATASET_XFER);
    H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
    check(H5Dwrite(set, memType, memSpace, fileSpace, transfer, data), name, path);
    H5Pclose(transfer);
    H5Sclose(memSpace);
    H5Sclose(fileSpace);
    H5Dclose(set);
}

std::string readStringAttribute(hid_t object, const char* name) {
    if (H5Aexists(object, name) <= 0) return {};
    hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
    hid_t type = H5Aget_type(attr);
    std::string value(H5Tget_size(type), '\0');
    hid_t memType = H5Tcopy(H5T_C_S1);
    H5Tset_size(memType, value.size());
    H5Aread(attr, memType, value.data());
    H5Tclose(memType);
    H5Tclose(type);
    H5Aclose(attr);
    return value.c_str();  // up to the terminating NUL
}

template <class T>
std::vector<T> readColumn(hid_t file, const char* name, hid_t memType, const std::filesystem::path& path) {
    hid_t set = checkId(H5Dopen2(file, name, H5P_DEFAULT), name, path);
    hid_t space = H5Dget_space(set);
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    std::vector<T> values(dims[0]);
    if (dims[0] > 0) check(H5Dread(set, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), name, path);
    H5Sclose(space);
    H5Dclose(set);
    return values;
}

void shrink(hid_t file, const char* name, int columns, hsize_t rows, const std::filesystem::path& path) {
    hid_t set = checkId(H5Dopen2(file, name, H5P_DEFAULT), name, path);
    const hsize_t dims[2] = {rows, static_cast<hsize_t>(columns)};
    check(H5Dset_extent(set, dims), "H5Dset_extent", path);
    H5Dclose(set);
}

}  // namespace

std::int64_t stepsBetweenSnapshots(double rateHz, double timeStep) {
    if (!(rateHz > 0) || !(timeStep > 0)) {
        throw std::invalid_argument(fmt::format(
            "snapshot rate {} Hz with DEM step {} s: both must be > 0", rateHz, timeStep));
    }
    const double steps = 1.0 / (rateHz * timeStep);
    const double whole = std::round(steps);
    if (whole < 1 || std::abs(steps - whole) > 1e-9 * steps) {
        throw std::invalid_argument(fmt::format(
            "snapshot rate {} Hz with DEM step {} s: the interval is {:.6g} DEM steps; it must be a whole "
            "number >= 1 (e.g. 50 Hz with dt = 4e-6 s is 5000 steps)", rateHz, timeStep, steps));
    }
    return static_cast<std::int64_t>(whole);
}

SnapshotWriter::SnapshotWriter(MPI_Comm comm, const std::filesystem::path& file, const std::string& caseJson,
                               const std::array<double, 3>& bedSize)
    : comm_(comm), file_(file), xdmf_(std::filesystem::path(file).replace_extension(".xdmf")) {
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    int exists = rank == 0 ? std::filesystem::exists(file_) : 0;
    MPI_Bcast(&exists, 1, MPI_INT, 0, comm_);
    if (exists) {
        throw std::runtime_error(fmt::format(
            "snapshot file '{}' exists already; ligfoam never overwrites output (choose a new run "
            "directory or remove it)", file_.string()));
    }
    hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_mpio(access, comm_, MPI_INFO_NULL);
    hid_t id = checkId(H5Fcreate(file_.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, access), "H5Fcreate", file_);
    H5Pclose(access);
    fileId_ = id;

    const std::int64_t version = schema::version;
    const bool attributes =
        hdf5::writeStringAttribute(id, schema::attrSchema, schema::schemaName) &&
        hdf5::writeNumberAttribute(id, schema::attrVersion, H5T_STD_I64LE, H5T_NATIVE_INT64, &version, 0) &&
        hdf5::writeNumberAttribute(id, schema::attrBedSize, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, bedSize.data(), 3) &&
        hdf5::writeStringAttribute(id, schema::attrUnits, schema::unitsJson) &&
        hdf5::writeStringAttribute(id, schema::attrCase, caseJson);
    if (!attributes) throw std::runtime_error(fmt::format("HDF5: writing the root attributes failed for '{}'", file_.string()));
    H5Gclose(checkId(H5Gcreate2(id, schema::framesGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "frames", file_));
    H5Gclose(checkId(H5Gcreate2(id, schema::particlesGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "particles", file_));
    createExtendable(id, schema::frameTime, H5T_IEEE_F64LE, 1, frameChunk, file_);
    createExtendable(id, schema::frameStep, H5T_STD_I64LE, 1, frameChunk, file_);
    createExtendable(id, schema::frameOffset, H5T_STD_I64LE, 1, frameChunk, file_);
    createExtendable(id, schema::frameCount, H5T_STD_I64LE, 1, frameChunk, file_);
    createExtendable(id, schema::particleId, H5T_STD_I64LE, 1, particleChunk, file_);
    createExtendable(id, schema::particlePosition, H5T_IEEE_F64LE, 3, particleChunk, file_);
    createExtendable(id, schema::particleVelocity, H5T_IEEE_F64LE, 3, particleChunk, file_);
    createExtendable(id, schema::particleDiameter, H5T_IEEE_F64LE, 1, particleChunk, file_);
    check(H5Fflush(id, H5F_SCOPE_GLOBAL), "H5Fflush", file_);
    if (rank == 0) writeXdmfHeader();
}

SnapshotWriter::SnapshotWriter(MPI_Comm comm, const std::filesystem::path& file, Resume resume)
    : comm_(comm), file_(file), xdmf_(std::filesystem::path(file).replace_extension(".xdmf")) {
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    int exists = rank == 0 ? std::filesystem::is_regular_file(file_) : 0;
    MPI_Bcast(&exists, 1, MPI_INT, 0, comm_);
    if (!exists) {
        throw std::runtime_error(fmt::format("resuming the particle snapshots: '{}' does not exist (the "
                                             "checkpoint says it holds {} frames)", file_.string(),
                                             resume.keepFrames));
    }
    H5E_auto2_t handler = nullptr;
    void* handlerData = nullptr;
    H5Eget_auto2(H5E_DEFAULT, &handler, &handlerData);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // a damaged file is reported below, not on stderr
    hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_mpio(access, comm_, MPI_INFO_NULL);
    const hid_t id = H5Fopen(file_.c_str(), H5F_ACC_RDWR, access);
    H5Pclose(access);
    H5Eset_auto2(H5E_DEFAULT, handler, handlerData);
    if (id < 0) {
        throw std::runtime_error(fmt::format("resuming the particle snapshots: '{}' cannot be opened by HDF5 "
                                             "(damaged?); it is left as it is", file_.string()));
    }
    fileId_ = id;
    const std::string name = readStringAttribute(id, schema::attrSchema);
    if (name != schema::schemaName) {
        throw std::runtime_error(fmt::format("resuming the particle snapshots: '{}' has schema '{}', expected "
                                             "'{}'; it is left as it is", file_.string(), name, schema::schemaName));
    }
    const auto times = readColumn<double>(id, schema::frameTime, H5T_NATIVE_DOUBLE, file_);
    const auto offsets = readColumn<std::int64_t>(id, schema::frameOffset, H5T_NATIVE_INT64, file_);
    const auto counts = readColumn<std::int64_t>(id, schema::frameCount, H5T_NATIVE_INT64, file_);
    const auto keep = resume.keepFrames;
    if (keep < 0 || static_cast<std::size_t>(keep) > counts.size() || offsets.size() != counts.size() ||
        times.size() < counts.size()) {
        throw std::runtime_error(fmt::format(
            "resuming the particle snapshots: '{}' holds {} complete frames, the checkpoint needs the first {}; "
            "it is left as it is", file_.string(), counts.size(), keep));
    }
    frames_ = keep;
    rows_ = keep > 0 ? offsets[static_cast<std::size_t>(keep - 1)] + counts[static_cast<std::size_t>(keep - 1)] : 0;
    // Frames written after the checkpoint are dropped: the resumed run writes them again.
    for (const char* frameSet : {schema::frameTime, schema::frameStep, schema::frameOffset, schema::frameCount}) {
        shrink(id, frameSet, 1, static_cast<hsize_t>(frames_), file_);
    }
    shrink(id, schema::particleId, 1, static_cast<hsize_t>(rows_), file_);
    shrink(id, schema::particlePosition, 3, static_cast<hsize_t>(rows_), file_);
    shrink(id, schema::particleVelocity, 3, static_cast<hsize_t>(rows_), file_);
    shrink(id, schema::particleDiameter, 1, static_cast<hsize_t>(rows_), file_);
    check(H5Fflush(id, H5F_SCOPE_GLOBAL), "H5Fflush", file_);
    if (rank == 0) {
        writeXdmfHeader();
        const std::int64_t total = frames_;
        for (frames_ = 0; frames_ < total; ++frames_) {
            const auto f = static_cast<std::size_t>(frames_);
            appendXdmfFrame(times[f], offsets[f], counts[f]);
        }
    }
    frames_ = keep;
}

SnapshotWriter::~SnapshotWriter() {
    if (fileId_ >= 0) H5Fclose(static_cast<hid_t>(fileId_));
}

void SnapshotWriter::writeFrame(double time, std::int64_t step, const coupling::ParticleBatch& local) {
    const hid_t id = static_cast<hid_t>(fileId_);
    long long n = static_cast<long long>(local.size()), before = 0, total = 0;
    MPI_Exscan(&n, &before, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    if (rank == 0) before = 0;  // MPI_Exscan leaves rank 0's result undefined

    // Particle rows first, the frame-table row last: a frame exists only once complete.
    const auto newRows = static_cast<hsize_t>(rows_ + total);
    const auto start = static_cast<hsize_t>(rows_ + before);
    const auto count = static_cast<hsize_t>(n);
    appendRows(id, schema::particleId, H5T_NATIVE_INT64, 1, newRows, start, count, local.id.data(), file_);
    appendRows(id, schema::particlePosition, H5T_NATIVE_DOUBLE, 3, newRows, start, count, local.position.data(), file_);
    appendRows(id, schema::particleVelocity, H5T_NATIVE_DOUBLE, 3, newRows, start, count, local.velocity.data(), file_);
    appendRows(id, schema::particleDiameter, H5T_NATIVE_DOUBLE, 1, newRows, start, count, local.diameter.data(), file_);

    const auto frameRows = static_cast<hsize_t>(frames_ + 1);
    const auto frameStart = static_cast<hsize_t>(frames_);
    const hsize_t mine = rank == 0 ? 1 : 0;
    const std::int64_t offset = rows_, frameTotal = total;
    appendRows(id, schema::frameTime, H5T_NATIVE_DOUBLE, 1, frameRows, frameStart, mine, &time, file_);
    appendRows(id, schema::frameStep, H5T_NATIVE_INT64, 1, frameRows, frameStart, mine, &step, file_);
    appendRows(id, schema::frameOffset, H5T_NATIVE_INT64, 1, frameRows, frameStart, mine, &offset, file_);
    appendRows(id, schema::frameCount, H5T_NATIVE_INT64, 1, frameRows, frameStart, mine, &frameTotal, file_);
    check(H5Fflush(id, H5F_SCOPE_GLOBAL), "H5Fflush", file_);

    if (rank == 0) appendXdmfFrame(time, offset, frameTotal);
    rows_ += total;
    ++frames_;
}

namespace {
constexpr const char* xdmfFooter = "</Grid>\n</Domain>\n</Xdmf>\n";

// One HyperSlab DataItem: rows [offset, offset + count) of `dataset`. The referenced dataset is
// declared with the rows that existed when the frame was written (offset + count), so an entry
// never changes once written and the sidecar grows by appending.
std::string hyperSlab(const std::string& h5, const char* dataset, bool integer, int columns,
                      std::int64_t offset, std::int64_t count) {
    const bool matrix = columns > 1;
    const std::string dims = matrix ? fmt::format("{} {}", count, columns) : fmt::format("{}", count);
    const std::string rows = matrix ? fmt::format("{} {}", offset + count, columns) : fmt::format("{}", offset + count);
    const std::string selection = matrix ? fmt::format("{} 0 1 1 {} {}", offset, count, columns)
                                         : fmt::format("{} 1 {}", offset, count);
    return fmt::format(
        "<DataItem ItemType=\"HyperSlab\" Dimensions=\"{}\">"
        "<DataItem Dimensions=\"3 {}\" Format=\"XML\">{}</DataItem>"
        "<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"8\" Format=\"HDF\">{}:/{}</DataItem>"
        "</DataItem>",
        dims, matrix ? 2 : 1, selection, rows, integer ? "Int" : "Float", h5, dataset);
}
}  // namespace

void SnapshotWriter::writeXdmfHeader() const {
    std::ofstream out(xdmf_);
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n<Domain>\n"
        << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" << xdmfFooter;
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", xdmf_.string()));
}

void SnapshotWriter::appendXdmfFrame(double time, std::int64_t offset, std::int64_t count) const {
    const std::string h5 = file_.filename().string();
    std::fstream out(xdmf_, std::ios::in | std::ios::out);
    out.seekp(-static_cast<std::streamoff>(std::char_traits<char>::length(xdmfFooter)), std::ios::end);
    out << fmt::format("<Grid Name=\"frame{}\" GridType=\"Uniform\">\n<Time Value=\"{:.17g}\"/>\n", frames_, time)
        << fmt::format("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\"/>\n", count)
        << "<Geometry GeometryType=\"XYZ\">"
        << hyperSlab(h5, schema::particlePosition, false, 3, offset, count) << "</Geometry>\n"
        << "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"
        << hyperSlab(h5, schema::particleVelocity, false, 3, offset, count) << "</Attribute>\n"
        << "<Attribute Name=\"diameter\" AttributeType=\"Scalar\" Center=\"Node\">"
        << hyperSlab(h5, schema::particleDiameter, false, 1, offset, count) << "</Attribute>\n"
        << "<Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">"
        << hyperSlab(h5, schema::particleId, true, 1, offset, count) << "</Attribute>\n</Grid>\n"
        << xdmfFooter;
    if (!out) throw std::runtime_error(fmt::format("cannot append to '{}'", xdmf_.string()));
}

}  // namespace ligfoam::dem
