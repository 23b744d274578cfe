// String attributes of every HDF5 string type, written through the HDF5 C API as other tools
// write them (h5py: variable-length UTF-8 for a Python str, fixed-length null-padded for numpy
// bytes), read back by the snapshot readers' helper.
#include "Hdf5Support.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace {

using namespace ligfoam::analysis;

struct StringKind {
    const char* name;
    bool variable;
    H5T_str_t pad;
    H5T_cset_t cset;
};

void writeAttribute(hid_t file, const StringKind& k, const std::string& value) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_cset(type, k.cset);
    const hid_t space = H5Screate(H5S_SCALAR);
    if (k.variable) {
        H5Tset_size(type, H5T_VARIABLE);
        H5Tset_strpad(type, k.pad);
        const hid_t attr = H5Acreate2(file, k.name, type, space, H5P_DEFAULT, H5P_DEFAULT);
        const char* data = value.c_str();
        H5Awrite(attr, type, &data);
        H5Aclose(attr);
    } else {
        // padded types hold exactly the characters; a terminated one needs room for the 0
        std::string stored = value;
        if (k.pad == H5T_STR_NULLTERM) stored.push_back('\0');
        if (k.pad == H5T_STR_SPACEPAD) stored += "   ";   // as Fortran pads
        H5Tset_size(type, stored.size());
        H5Tset_strpad(type, k.pad);
        const hid_t attr = H5Acreate2(file, k.name, type, space, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(attr, type, stored.data());
        H5Aclose(attr);
    }
    H5Sclose(space);
    H5Tclose(type);
}

TEST(Hdf5StringAttribute, EveryStringTypeReadsBackWhole) {
    const std::string path = std::string(LIGFOAM_TEST_OUTPUT_DIR) + "/string_attributes.h5";
    const StringKind kinds[] = {
        {"vlenAscii", true, H5T_STR_NULLTERM, H5T_CSET_ASCII},
        {"vlenUtf8", true, H5T_STR_NULLTERM, H5T_CSET_UTF8},   // h5py's str
        {"fixedNullTermAscii", false, H5T_STR_NULLTERM, H5T_CSET_ASCII},
        {"fixedNullPadAscii", false, H5T_STR_NULLPAD, H5T_CSET_ASCII},   // numpy bytes via h5py
        {"fixedNullPadUtf8", false, H5T_STR_NULLPAD, H5T_CSET_UTF8},
        {"fixedSpacePadAscii", false, H5T_STR_SPACEPAD, H5T_CSET_ASCII},
    };
    const std::string value = "ligfoam-particles";
    const std::string utf8 = "\xce\xb1_s = 0.6";   // "α_s = 0.6"
    {
        const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(file, 0);
        for (const StringKind& k : kinds) writeAttribute(file, k, k.cset == H5T_CSET_UTF8 ? utf8 : value);
        H5Fclose(file);
    }
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const auto fail = [](const std::string& what) -> void { throw std::runtime_error(what); };
    for (const StringKind& k : kinds) {
        std::string got;
        EXPECT_NO_THROW(got = hdf5::readStringAttribute(file, k.name, fail)) << k.name;
        EXPECT_EQ(got, k.cset == H5T_CSET_UTF8 ? utf8 : value) << k.name;
    }
    H5Fclose(file);
}

}  // namespace
