#include "couplingPropertiesReader.H"

#include "IOstreams.H"
#include "Switch.H"
#include "vectorList.H"

#include <string>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
namespace lc = ligfoam::coupling;
namespace ld = ligfoam::dem;

// Every key of `dict` must be one of `known`.
void checkKeys(const dictionary& dict, const std::vector<std::string>& known)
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
        FatalIOErrorInFunction(dict)
            << "unknown key '" << key << "' in " << dict.name() << nl
            << (hint.empty() ? std::string() : "    did you mean '" + hint + "'?\n").c_str()
            << "    allowed keys:" << allowed.str().c_str()
            << exit(FatalIOError);
    }
}

scalar readKey(const dictionary& dict, const word& key, const scalar deflt)
{
    return dict.found(key) ? dict.get<scalar>(key) : deflt;
}

void readDemParameters(const dictionary& dict, ld::DemParameters& p)
{
    checkKeys
    (
        dict,
        {
            "box", "particleCount", "particleDiameter", "particleDensity",
            "normalStiffness", "tangentialStiffness", "restitution",
            "frictionCoefficient", "gravity", "timeStep",
            "minStepsPerCollision", "stepsPerDampingRatio", "randomSeed"
        }
    );
    if (dict.found("box"))
    {
        const dictionary& box = dict.subDict("box");
        checkKeys(box, {"width", "height", "thickness"});
        p.box.width = readKey(box, "width", p.box.width);
        p.box.height = readKey(box, "height", p.box.height);
        p.box.thickness = readKey(box, "thickness", p.box.thickness);
    }
    if (dict.found("particleCount"))
    {
        p.particleCount = dict.get<label>("particleCount");
    }
    p.particleDiameter = readKey(dict, "particleDiameter", p.particleDiameter);
    p.particleDensity = readKey(dict, "particleDensity", p.particleDensity);
    p.normalStiffness = readKey(dict, "normalStiffness", p.normalStiffness);
    p.tangentialStiffness =
        readKey(dict, "tangentialStiffness", p.tangentialStiffness);
    p.restitution = readKey(dict, "restitution", p.restitution);
    p.frictionCoefficient =
        readKey(dict, "frictionCoefficient", p.frictionCoefficient);
    p.gravity = readKey(dict, "gravity", p.gravity);
    p.timeStep = readKey(dict, "timeStep", p.timeStep);
    p.minStepsPerCollision =
        readKey(dict, "minStepsPerCollision", p.minStepsPerCollision);
    p.stepsPerDampingRatio =
        readKey(dict, "stepsPerDampingRatio", p.stepsPerDampingRatio);
    if (dict.found("randomSeed"))
    {
        const label seed = dict.get<label>("randomSeed");
        if (seed <= 10000)
        {
            FatalIOErrorInFunction(dict)
                << dict.name() << ": randomSeed = " << seed
                << ": must be a prime > 10000 (LIGGGHTS)"
                << exit(FatalIOError);
        }
        p.randomSeed = std::uint32_t(seed);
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
    checkKeys(dict, known);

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
        FatalIOErrorInFunction(dict)
            << dict.name() << ": particleSource = " << source
            << ": must be one of: restart list"
            << exit(FatalIOError);
    }
    const word dragModel = dict.lookupOrDefault<word>("dragModel", "Beetstra");
    if (dragModel != "Beetstra")
    {
        const std::string hint = lc::closestMatch(dragModel, {"Beetstra"});
        FatalIOErrorInFunction(dict)
            << dict.name() << ": dragModel = " << dragModel
            << ": must be one of: Beetstra"
            << (hint.empty() ? "" : " (did you mean 'Beetstra'?)")
            << exit(FatalIOError);
    }

    // Scalars with their ranges (the table of the core)
    for (const lc::ScalarKey& key : lc::couplingScalarKeys())
    {
        double& value = lc::scalarKeyValue(key, s);
        value = readKey(dict, word(key.name), value);
        if (!lc::inRange(key, value))
        {
            FatalIOErrorInFunction(dict)
                << dict.name() << ": " << key.name << " = " << value
                << ": must be in " << lc::rangeText(key).c_str() << ' '
                << key.unit << " (" << key.meaning << ')'
                << exit(FatalIOError);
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
            FatalIOErrorInFunction(dict)
                << dict.name() << ": particleSource restart needs restartFile"
                << " (the packedBed.restart of ligfoam-pack-bed, relative to"
                << " the case directory or absolute)"
                << exit(FatalIOError);
        }
        s.restartFile = dict.get<fileName>("restartFile");
        if (dict.found("particlePositions"))
        {
            FatalIOErrorInFunction(dict)
                << dict.name() << ": particlePositions is only read with"
                << " particleSource list (it is restart here)"
                << exit(FatalIOError);
        }
    }
    else
    {
        if (!dict.found("particlePositions"))
        {
            FatalIOErrorInFunction(dict)
                << dict.name() << ": particleSource list needs"
                << " particlePositions ((x y z) ...) [m]"
                << exit(FatalIOError);
        }
        if (dict.found("restartFile"))
        {
            FatalIOErrorInFunction(dict)
                << dict.name() << ": restartFile is only read with"
                << " particleSource restart (it is list here)"
                << exit(FatalIOError);
        }
        const vectorList positions(dict.get<vectorList>("particlePositions"));
        if (positions.empty())
        {
            FatalIOErrorInFunction(dict)
                << dict.name() << ": particlePositions is empty"
                << exit(FatalIOError);
        }
        for (const vector& x : positions)
        {
            s.particlePositions.push_back({x.x(), x.y(), x.z()});
        }
        in.dem.particleCount = label(positions.size());
    }

    if (dict.found("dem"))
    {
        readDemParameters(dict.subDict("dem"), in.dem);
    }
    if
    (
        s.particleSource == lc::ParticleSource::list
     && in.dem.particleCount != label(s.particlePositions.size())
    )
    {
        FatalIOErrorInFunction(dict)
            << dict.name() << ": dem.particleCount = " << in.dem.particleCount
            << " but particlePositions holds " << s.particlePositions.size()
            << " positions (leave particleCount out to take their number)"
            << exit(FatalIOError);
    }

    // Checked here, before LIGGGHTS ever sees them.
    const std::vector<std::string> problems =
        ld::checkDemParameters(in.dem, std::string(dict.name()) + "/dem");
    if (!problems.empty())
    {
        FatalIOErrorInFunction(dict) << "DEM parameters rejected:";
        for (const std::string& p : problems)
        {
            FatalIOError << nl << "    " << p.c_str();
        }
        FatalIOError << exit(FatalIOError);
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
                FatalIOErrorInFunction(dict)
                    << dict.name() << ": particlePositions[" << label(i)
                    << "] = (" << x[0] << ' ' << x[1] << ' ' << x[2]
                    << "): the sphere of radius " << r << " m must lie inside"
                    << " the DEM box (0 0 0) (" << upper[0] << ' ' << upper[1]
                    << ' ' << upper[2] << ')'
                    << exit(FatalIOError);
            }
        }
    }
    return in;
}

// ************************************************************************* //
