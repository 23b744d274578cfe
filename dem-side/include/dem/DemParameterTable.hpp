#pragma once
// The one table of DEM parameter keys: names as users write them (in a case's couplingProperties
// `dem` dictionary, a JSON file or ligfoam options), units and descriptions. Every reader maps
// key/value pairs through it, so unknown keys, missing values and range checks behave alike.
#include <string>
#include <utility>
#include <vector>

#include "dem/DemParameters.hpp"

namespace ligfoam::dem {

struct DemParameterKey {
    const char* name;
    const char* unit;
    const char* description;
    double (*get)(const DemParameters&);
    void (*set)(DemParameters&, double);
};

const std::vector<DemParameterKey>& demParameterKeys();

// Applies `values` over `p` (its defaults stay for keys not given). Returns every problem:
// unknown keys (with a "did you mean") and non-integral counts and seeds, which are not applied,
// followed by checkDemParameters() of the result.
// The contact law by name ("hooke/stiffness", "hertz") into p.contactModel; the problem, with a
// hint, if the name is not one of them. Apply it before the numbers: their checks depend on it.
std::vector<std::string> applyContactModel(const std::string& name, const std::string& where, DemParameters& p);
const char* contactModelName(ContactModel model);
// Every contact law's name, the paper's first (ligfoam-dem-check --list-contact-models prints them
// for the launcher, which keeps no copy).
std::vector<std::string> contactModelNames();

std::vector<std::string> applyDemParameters(const std::vector<std::pair<std::string, double>>& values,
                                            const std::string& where, DemParameters& p);

}  // namespace ligfoam::dem
