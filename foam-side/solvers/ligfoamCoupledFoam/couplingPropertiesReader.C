#include "couplingPropertiesReader.H"

#include "IOstreams.H"
#include "Switch.H"
#include "vectorList.H"

#include "coupling/DragLaw.hpp"
#include "dem/DemParameterTable.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
namespace lc = ligfoam::coupling;
namespace ld = ligfoam::dem;

// Every problem of the file, reported together at the end (a user fixes them
// in one go, not one run per mistake).
class problemList
{
    std::vector<std::string> items_;

public:

    //- Appends one problem; `write` streams its text.
    template<class Writer>
    void add(const Writer& write)
    {
        OStringStream os;
        write(os);
        items_.push_back(os.str());
    }

    void add(const std::string& text)
    {
        items_.push_back(text);
    }

    //- FatalIOError listing every problem, if any.
    void raise(const dictionary& dict) const
    {
        if (items_.empty())
        {
            return;
        }
        FatalIOErrorInFunction(dict)
            << dict.name() << ": " << label(items_.size()) << " problem"
            << (items_.size() > 1 ? "s" : "") << ':';
        for (const std::string& item : items_)
        {
            FatalIOError << nl << "    " << item.c_str();
        }
        FatalIOError << exit(FatalIOError);
    }
};

// Every key of `dict` must be one of `known`.
void checkKeys
(
    const dictionary& dict,
    const std::vector<std::string>& known,
    problemList& problems
)
{
    for (const word& key : dict.toc())
    {
        bool found = false;
        for (const std::string& k : known)
        {
            found = found || (k == key);
        }
        if (found)
        {
            continue;
        }
        const std::string hint = lc::closestMatch(key, known);
        OStringStream allowed;
        for (const std::string& k : known)
        {
            allowed << ' ' << k.c_str();
        }
        problems.add([&](Ostream& os)
        {
            os  << "unknown key '" << key << "' in " << dict.name()
                << (hint.empty() ? std::string() : "; did you mean '" + hint + "'?").c_str()
                << " (allowed keys:" << allowed.str().c_str() << ')';
        });
    }
}

scalar readKey(const dictionary& dict, const word& key, const scalar deflt)
{
    return dict.found(key) ? dict.get<scalar>(key) : deflt;
}

// The dem sub-dictionary through the one DEM key table (dem-side's
// DemParameterTable: names, unknown-key hints, whole-number and range
// checks), with the box's three lengths in their own sub-dictionary.
void readDemParameters
(
    const dictionary& dict,
    ld::DemParameters& p,
    problemList& problems
)
{
    const std::vector<std::string> boxKeys{"width", "height", "thickness"};
    std::vector<std::pair<std::string, double>> values;
    for (const word& key : dict.toc())
    {
        const bool isBoxLength =
            std::find(boxKeys.begin(), boxKeys.end(), key) != boxKeys.end();
        if (key == "box")
        {
            if (!dict.isDict("box"))
            {
                problems.add
                (
                    std::string(dict.name()) + ": box must be a sub-dictionary"
                    " { width W; height H; thickness Z; } [m]"
                );
                continue;
            }
            const dictionary& box = dict.subDict("box");
            checkKeys(box, boxKeys, problems);
            for (const std::string& length : boxKeys)
            {
                if (box.found(length))
                {
                    values.emplace_back(length, box.get<scalar>(length));
                }
            }
        }
        else if (key == "contactModel")
        {
            for
            (
                const std::string& problem
              : ld::applyContactModel(dict.get<word>(key), std::string(dict.name()), p)
            )
            {
                problems.add(problem);
            }
        }
        else if (isBoxLength)
        {
            problems.add
            (
                std::string(dict.name()) + ": " + key + " belongs in the box"
                " sub-dictionary: box { width W; height H; thickness Z; }"
            );
        }
        else
        {
            values.emplace_back(key, dict.get<scalar>(key));
        }
    }
    // Unknown keys (with a hint), whole-number counts and seeds, then every
    // range check of the result (checkDemParameters).
    for
    (
        const std::string& problem
      : ld::applyDemParameters(values, std::string(dict.name()), p)
    )
    {
        problems.add("DEM parameters rejected: " + problem);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions  * * * * * * * * * * * * * * * //

Foam::couplingInput Foam::readCouplingProperties
(
    const dictionary& dict
)
{
    couplingInput in;
    lc::CouplingSettings& s = in.settings;
    problemList problems;

    std::vector<std::string> known
    {
        "particleSource", "restartFile", "particlePositions",
        "frozenParticles", "snapshotFile", "particleForcesFile", "dragModel",
        "dem"
    };
    for (const lc::ScalarKey& key : lc::couplingScalarKeys())
    {
        known.push_back(key.name);
    }
    checkKeys(dict, known, problems);

    // Enumerations
    const word source = dict.lookupOrDefault<word>("particleSource", "restart");
    bool sourceKnown = false;
    for (std::size_t i = 0; i < lc::particleSourceNames.size(); ++i)
    {
        if (source == lc::particleSourceNames[i])
        {
            s.particleSource = lc::ParticleSource(i);
            sourceKnown = true;
        }
    }
    if (!sourceKnown)
    {
        problems.add([&](Ostream& os)
        {
            os  << dict.name() << ": particleSource = " << source
                << ": must be one of: restart list";
        });
    }
    const word dragModel = dict.lookupOrDefault<word>("dragModel", "Beetstra");
    if (auto law = lc::makeDragLaw(dragModel))
    {
        s.drag.law = std::move(law);
    }
    else
    {
        const std::string hint = lc::closestMatch(dragModel, lc::dragLawNames());
        std::string names;
        for (const std::string& n : lc::dragLawNames()) names += " " + n;
        problems.add([=](Ostream& os)
        {
            os  << dict.name() << ": dragModel = " << dragModel
                << ": must be one of:" << names.c_str()
                << (hint.empty() ? "" : " (did you mean '" + hint + "'?)").c_str();
        });
    }

    // Scalars with their ranges (the table of the core)
    for (const lc::ScalarKey& key : lc::couplingScalarKeys())
    {
        double& value = lc::scalarKeyValue(key, s);
        value = readKey(dict, word(key.name), value);
        if (!lc::inRange(key, value))
        {
            problems.add([&](Ostream& os)
            {
                os  << dict.name() << ": " << key.name << " = " << value
                    << ": must be in " << lc::rangeText(key).c_str() << ' '
                    << key.unit << " (" << key.meaning << ')';
            });
        }
    }

    s.frozenParticles =
        dict.lookupOrDefault<Switch>("frozenParticles", Switch(false));
    s.snapshotFile =
        dict.lookupOrDefault<fileName>("snapshotFile", fileName(s.snapshotFile));
    s.particleForcesFile =
        dict.lookupOrDefault<fileName>("particleForcesFile", fileName());

    // Where the particles come from
    if (s.particleSource == lc::ParticleSource::restart)
    {
        if (!dict.found("restartFile"))
        {
            problems.add([&](Ostream& os)
            {
                os  << dict.name() << ": particleSource restart needs restartFile"
                    << " (the packedBed.restart of ligfoam-pack-bed, relative to"
                    << " the case directory or absolute)";
            });
        }
        else
        {
            s.restartFile = dict.get<fileName>("restartFile");
        }
        if (dict.found("particlePositions"))
        {
            problems.add([&](Ostream& os)
            {
                os  << dict.name() << ": particlePositions is only read with"
                    << " particleSource list (it is restart here)";
            });
        }
    }
    else
    {
        if (!dict.found("particlePositions"))
        {
            problems.add([&](Ostream& os)
            {
                os  << dict.name() << ": particleSource list needs"
                    << " particlePositions ((x y z) ...) [m]";
            });
        }
        if (dict.found("restartFile"))
        {
            problems.add([&](Ostream& os)
            {
                os  << dict.name() << ": restartFile is only read with"
                    << " particleSource restart (it is list here)";
            });
        }
        const vectorList positions
        (
            dict.found("particlePositions")
          ? dict.get<vectorList>("particlePositions")
          : vectorList()
        );
        if (positions.empty() && dict.found("particlePositions"))
        {
            problems.add([&](Ostream& os)
            {
                os  << dict.name() << ": particlePositions is empty";
            });
        }
        for (const vector& x : positions)
        {
            s.particlePositions.push_back({x.x(), x.y(), x.z()});
        }
        in.dem.particleCount = label(positions.size());
    }

    // Checked here (also without a dem sub-dictionary: the defaults against
    // the particle source), before LIGGGHTS ever sees them.
    readDemParameters
    (
        dict.found("dem") ? dict.subDict("dem") : dictionary(dict, dictionary()),
        in.dem, problems
    );
    if
    (
        s.particleSource == lc::ParticleSource::list
     && in.dem.particleCount != label(s.particlePositions.size())
    )
    {
        problems.add([&](Ostream& os)
        {
            os  << dict.name() << ": dem.particleCount = " << in.dem.particleCount
                << " but particlePositions holds " << s.particlePositions.size()
                << " positions (leave particleCount out to take their number)";
        });
    }

    const double r = 0.5*in.dem.particleDiameter;
    for (std::size_t i = 0; i < s.particlePositions.size(); ++i)
    {
        const lc::Point3& x = s.particlePositions[i];
        const double upper[3] =
            {in.dem.box.width, in.dem.box.height, in.dem.box.thickness};
        for (int d = 0; d < 3; ++d)
        {
            if (!(x[d] - r >= 0 && x[d] + r <= upper[d]))
            {
                problems.add([&](Ostream& os)
                {
                    os  << dict.name() << ": particlePositions[" << label(i)
                        << "] = (" << x[0] << ' ' << x[1] << ' ' << x[2]
                        << "): the sphere of radius " << r << " m must lie inside"
                        << " the DEM box (0 0 0) (" << upper[0] << ' ' << upper[1]
                        << ' ' << upper[2] << ')';
                });
                break;  // one problem per particle
            }
        }
    }
    problems.raise(dict);
    return in;
}

// ************************************************************************* //
