#pragma once
// User errors of the calibration (bad input file, bad option, too little data). The message
// says where, what was given and what is allowed.
#include <stdexcept>
#include <string>

namespace ligfoam::analysis {

class CalibrationError : public std::runtime_error {
public:
    explicit CalibrationError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace ligfoam::analysis
