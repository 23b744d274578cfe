#pragma once
// HDF5 helpers shared by the snapshot readers (SnapshotReader, FieldSnapshotReader): RAII
// handles, silencing HDF5's own error printing, and string attributes of either string kind.
// Internal to analysis/src. `fail(what)` is the reader's own error (never returns).
#include <fmt/format.h>
#include <hdf5.h>

#include <string>

namespace ligfoam::analysis::hdf5 {

// Silences HDF5's error stack printing while it lives: the readers report errors themselves.
struct QuietHdf5 {
    H5E_auto2_t function = nullptr;
    void* data = nullptr;
    QuietHdf5() {
        H5Eget_auto2(H5E_DEFAULT, &function, &data);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, function, data); }
    QuietHdf5(const QuietHdf5&) = delete;
    QuietHdf5& operator=(const QuietHdf5&) = delete;
};

struct Handle {  // closes an HDF5 id with the matching function
    hid_t id;
    herr_t (*close)(hid_t);
    ~Handle() {
        if (id >= 0) close(id);
    }
};

// A root string attribute of any HDF5 string type: variable-length or fixed-length, null-
// terminated, null-padded or space-padded, ASCII or UTF-8 (h5py writes a Python str as a
// variable-length UTF-8 string). The memory type takes the file type's character set and padding,
// since HDF5 converts neither between the two character sets nor a padded string to a terminated
// one of the same size without losing its last character.
template <class Fail>
std::string readStringAttribute(hid_t file, const char* name, Fail&& fail) {
    if (H5Aexists(file, name) <= 0) fail(fmt::format("root attribute '{}' is missing", name));
    Handle attr{H5Aopen(file, name, H5P_DEFAULT), H5Aclose};
    Handle type{H5Aget_type(attr.id), H5Tclose};
    if (H5Tget_class(type.id) != H5T_STRING) fail(fmt::format("root attribute '{}' is not a string", name));
    Handle memType{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_cset(memType.id, H5Tget_cset(type.id));
    if (H5Tis_variable_str(type.id) > 0) {
        H5Tset_size(memType.id, H5T_VARIABLE);
        char* value = nullptr;
        if (H5Aread(attr.id, memType.id, &value) < 0) fail(fmt::format("cannot read attribute '{}'", name));
        std::string s = value ? value : "";
        Handle space{H5Aget_space(attr.id), H5Sclose};
        H5Dvlen_reclaim(memType.id, space.id, H5P_DEFAULT, &value);
        return s;
    }
    const std::size_t size = H5Tget_size(type.id);
    const H5T_str_t pad = H5Tget_strpad(type.id);
    std::string s(size, '\0');
    H5Tset_size(memType.id, size);
    H5Tset_strpad(memType.id, pad);
    if (H5Aread(attr.id, memType.id, s.data()) < 0) fail(fmt::format("cannot read attribute '{}'", name));
    s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
    if (pad == H5T_STR_SPACEPAD) s.erase(s.find_last_not_of(' ') + 1);
    return s;
}

}  // namespace ligfoam::analysis::hdf5
