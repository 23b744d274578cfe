#pragma once
// Writing the root attributes of the snapshot files (ParticleSnapshotSchema.hpp,
// FieldSnapshotSchema.hpp): one string, scalar and array writer for every writer of them.
// Header-only and for targets that link HDF5 (serial or MPI); the coupling library itself does not.
#include <hdf5.h>

#include <string>

namespace ligfoam::coupling::hdf5 {

// A NUL-terminated fixed-length string attribute. False if HDF5 refused a step.
inline bool writeStringAttribute(hid_t object, const char* name, const std::string& value) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size() + 1);
    H5Tset_strpad(type, H5T_STR_NULLTERM);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    const bool ok = attr >= 0 && H5Awrite(attr, type, value.c_str()) >= 0;
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    return ok;
}

// A one-dimensional attribute of `count` values (`memType` in memory, `fileType` in the file),
// or a scalar one with `count` 0.
inline bool writeNumberAttribute(hid_t object, const char* name, hid_t fileType, hid_t memType, const void* values,
                                 hsize_t count) {
    const hid_t space = count == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr);
    const hid_t attr = H5Acreate2(object, name, fileType, space, H5P_DEFAULT, H5P_DEFAULT);
    const bool ok = attr >= 0 && H5Awrite(attr, memType, values) >= 0;
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    return ok;
}

}  // namespace ligfoam::coupling::hdf5
