#include "coupling/DidYouMean.hpp"

#include <algorithm>
#include <cctype>

namespace ligfoam::coupling {

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}
}  // namespace

std::string closestMatch(const std::string& given, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t bestDistance = std::max<std::size_t>(2, given.size() / 3) + 1;
    for (const auto& c : candidates) {
        const std::size_t d = editDistance(given, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

std::string unknownKeyMessage(const std::string& kind, const std::string& given,
                              const std::vector<std::string>& allowed) {
    const std::string hint = closestMatch(given, allowed);
    if (!hint.empty()) return "unknown " + kind + " '" + given + "'; did you mean '" + hint + "'?";
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    return "unknown " + kind + " '" + given + "'; allowed: " + list;
}

}  // namespace ligfoam::coupling
