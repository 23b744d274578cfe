#pragma once
// User errors of the DEM/TFM comparison (bad input file, bad option, empty window). The message
// says where, what was given and what is allowed.
#include <stdexcept>
#include <string>

namespace ligfoam::analysis {

class CompareError : public std::runtime_error {
public:
    explicit CompareError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace ligfoam::analysis
