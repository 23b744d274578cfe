#pragma once
// SHA-256 (FIPS 180-4) of a file, for the provenance of calibration results.
#include <string>

namespace ligfoam::analysis {

std::string sha256Hex(const std::string& bytes);       // of a string
std::string sha256OfFile(const std::string& path);     // throws CalibrationError if unreadable

}  // namespace ligfoam::analysis
