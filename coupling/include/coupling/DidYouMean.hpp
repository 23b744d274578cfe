#pragma once
// "Did you mean" hints for unknown keywords in user input (case files, dictionaries, options).
#include <string>
#include <vector>

namespace ligfoam::coupling {

// The candidate closest to `given` by edit distance, if it is close enough to be a likely typo
// (distance <= max(2, length / 3)); empty otherwise.
std::string closestMatch(const std::string& given, const std::vector<std::string>& candidates);

// "unknown key 'x'; did you mean 'y'?" or "unknown key 'x'; allowed: a, b, c".
std::string unknownKeyMessage(const std::string& kind, const std::string& given,
                              const std::vector<std::string>& allowed);

}  // namespace ligfoam::coupling
