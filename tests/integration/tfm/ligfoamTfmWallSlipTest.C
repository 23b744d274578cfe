/*---------------------------------------------------------------------------*\
Application
    ligfoamTfmWallSlipTest

Description
    Checks of the calibratedParticleSlip patch field on a 4 x 2 x 3 mesh of
    3.333 mm cubes (tests/integration/tfm/wallSlipCase), one check per run:

      -check valueFraction  valueFraction = c/(c + deltaCoeffs) with
                            c = max((A ln max(alpha, alphaMin) + B)/Z,
                            -kappa deltaCoeffs), positive, negative-kept and
                            bounded faces all present; the evaluated wall
                            value obeys dU_t/dn = c U_t and U_n = 0
      -check counters       the bound counters, per update and since write,
                            reset by write
      -check roundTrip      write -> dictionary -> New -> write is identical
      -check errors         bad coefficients: FatalIOError naming the patch,
                            the value given and what is allowed

    Expected numbers are computed here from the closed form with the
    coefficients read independently from constant/wallCalibration; prints
    "PASS <check>" or "FAIL ..." lines, exit status 1 on any failure.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "IOdictionary.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "calibratedParticleSlipFvPatchVectorField.H"
#include "tfmTestChecks.H"

#include <cmath>
#include <string>
#include <vector>

using namespace Foam;
using ligfoamTfmTest::expect;

namespace
{

std::string num(const double x)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

// Solids fractions of the wall cells: z-layer 0 (front) and 2 (rear), 8 each.
const std::vector<double> frontAlpha{0.005, 0.02, 0.05, 0.08, 0.15, 0.25, 0.4, 0.6};
const std::vector<double> rearAlpha{0.001, 0.01, 0.03, 0.1, 0.2, 0.3, 0.5, 0.62};

struct Coeffs
{
    double A, B, Z, alphaMin, kappa;
};

// The closed form of docs/physics.md §4 (plain doubles, written independently).
double rawC(const Coeffs& k, const double alpha)
{
    return (k.A*std::log(alpha < k.alphaMin ? k.alphaMin : alpha) + k.B)/k.Z;
}

double boundedC(const Coeffs& k, const double alpha, const double delta)
{
    const double c = rawC(k, alpha);
    return c < -k.kappa*delta ? -k.kappa*delta : c;
}

calibratedParticleSlipFvPatchVectorField& slipPatch
(
    volVectorField& U,
    const word& name
)
{
    const label patchi = U.mesh().boundaryMesh().findPatchID(name);
    return refCast<calibratedParticleSlipFvPatchVectorField>
    (
        U.boundaryFieldRef()[patchi]
    );
}

void setWallCellAlpha(volScalarField& alpha, const fvPatch& p, const std::vector<double>& a)
{
    const labelUList& cells = p.faceCells();
    forAll(cells, facei)
    {
        alpha.primitiveFieldRef()[cells[facei]] = a[facei % a.size()];
    }
}

void checkValueFraction
(
    volVectorField& U,
    const word& name,
    const Coeffs& k,
    const std::vector<double>& a
)
{
    auto& pf = slipPatch(U, name);
    pf.updateCoeffs();
    const scalarField& vf = pf.valueFraction();
    const scalarField& delta = pf.patch().deltaCoeffs();
    const vectorField Up(pf.patchInternalField());
    const vectorField n(pf.patch().nf());
    pf.evaluate();

    label nPositive = 0, nNegativeKept = 0, nBounded = 0;
    forAll(vf, facei)
    {
        const std::string where = name + " face " + std::to_string(facei);

        // 1e-9: the mesh's vertices are given to 7 digits in x, exact in z
        expect
        (
            std::abs(delta[facei] - 600.0) < 1e-9*600.0,
            where + ": deltaCoeffs " + num(delta[facei]) + ", expected 600 (1/half cell)"
        );

        const double c = boundedC(k, a[facei], delta[facei]);
        const double expected = c/(c + delta[facei]);
        // 1e-12 relative (absolute near 0): the same closed form, round-off only
        expect
        (
            std::abs(vf[facei] - expected) <= 1e-12*std::max(1.0, std::abs(expected)),
            where + ": valueFraction " + num(vf[facei]) + ", expected " + num(expected)
        );

        if (rawC(k, a[facei]) < -k.kappa*delta[facei]) ++nBounded;
        else if (c < 0) ++nNegativeKept;
        else if (c > 0) ++nPositive;

        // The physics: U_n = 0 and (U_P,t - U_w,t) deltaCoeffs = c U_w,t
        const vector Uw = pf[facei];
        const vector UpT = Up[facei] - (Up[facei] & n[facei])*n[facei];
        expect
        (
            std::abs(Uw & n[facei]) < 1e-15,
            where + ": normal wall velocity " + num(Uw & n[facei])
        );
        const vector lhs = (UpT - Uw)*delta[facei];
        const vector rhs = c*Uw;
        // 1e-10 absolute on |U| ~ 0.3 m/s times deltaCoeffs 600: round-off of the products
        expect
        (
            mag(lhs - rhs) < 1e-10,
            where + ": wall gradient " + num(mag(lhs)) + " vs c*U_wall " + num(mag(rhs))
        );
    }
    expect(nPositive > 0, name + ": no face with positive c");
    expect(nNegativeKept > 0, name + ": no face with negative c kept");
    expect(nBounded > 0, name + ": no face with c at the lower bound");
    Info<< name << ": " << nPositive << " positive, " << nNegativeKept
        << " negative kept, " << nBounded << " bounded faces checked" << endl;
}

void checkCounters
(
    volVectorField& U,
    const word& name,
    const Coeffs& k,
    const std::vector<double>& a
)
{
    auto& pf = slipPatch(U, name);
    label nAlpha = 0, nKappa = 0;
    forAll(pf, facei)
    {
        if (a[facei] < k.alphaMin) ++nAlpha;
        if (rawC(k, a[facei]) < -k.kappa*pf.patch().deltaCoeffs()[facei]) ++nKappa;
    }
    expect(nAlpha > 0 && nKappa > 0, name + ": the test data must hit both bounds");

    for (int update = 1; update <= 3; ++update)
    {
        pf.updateCoeffs();
        pf.evaluate();   // resets updated() so that the next update recomputes
        expect
        (
            pf.nAlphaMinFaces() == nAlpha && pf.nKappaFaces() == nKappa,
            name + ": counts " + std::to_string(pf.nAlphaMinFaces()) + ", "
          + std::to_string(pf.nKappaFaces()) + "; expected " + std::to_string(nAlpha)
          + ", " + std::to_string(nKappa)
        );
        expect
        (
            pf.nUpdatesSinceWrite() == update
         && pf.nAlphaMinSinceWrite() == update*nAlpha
         && pf.nKappaSinceWrite() == update*nKappa,
            name + ": since-write counts after " + std::to_string(update) + " updates"
        );
    }
    // The log line the solver prints at each write, checked by the driver
    Info<< "EXPECT-LOG patch " << name << " of U.particles at time 0: last update "
        << nAlpha << " faces with alpha.particles < alphaMin (" << k.alphaMin << "), "
        << nKappa << " faces with c at the lower bound" << endl;
    OStringStream os;
    pf.write(os);
    expect
    (
        pf.nUpdatesSinceWrite() == 0 && pf.nAlphaMinSinceWrite() == 0
     && pf.nKappaSinceWrite() == 0,
        name + ": write did not reset the since-write counts"
    );
}

void checkRoundTrip(volVectorField& U, const word& name)
{
    auto& pf = slipPatch(U, name);
    pf.updateCoeffs();
    pf.evaluate();

    OStringStream os1;
    os1.precision(17);
    pf.write(os1);

    IStringStream is(os1.str());
    const dictionary dict(is);
    tmp<fvPatchVectorField> tcopy
    (
        fvPatchVectorField::New(pf.patch(), U.internalField(), dict)
    );
    const auto& copy = refCast<const calibratedParticleSlipFvPatchVectorField>(tcopy());

    expect
    (
        copy.A() == pf.A() && copy.B() == pf.B() && copy.Z() == pf.Z()
     && copy.alphaMin() == pf.alphaMin() && copy.kappa() == pf.kappa()
     && copy.alphaName() == pf.alphaName(),
        name + ": coefficients changed in the round trip"
    );
    OStringStream os2;
    os2.precision(17);
    copy.write(os2);
    expect
    (
        os1.str() == os2.str(),
        name + ": write -> read -> write differs:\n" + os1.str() + "\n---\n" + os2.str()
    );
    expect
    (
        dict.get<word>("type") == "calibratedParticleSlip",
        name + ": written type " + dict.get<word>("type")
    );
}

void checkErrors(volVectorField& U)
{
    const fvPatch& p = slipPatch(U, "frontWall").patch();
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();

    struct Case
    {
        std::string entries;                // replaces A B Z / options
        std::vector<std::string> mustSay;   // substrings of the message
    };
    const std::string good = "A 2; B 2.77; Z 0.01; ";
    const std::vector<Case> cases
    {
        {"A 2; B 2.77; Z -0.01;", {"Z = -0.01", "must be > 0"}},
        {"A 2; B 2.77; Z 0;", {"Z = 0", "must be > 0"}},
        {good + "kappa 1;", {"kappa = 1", "0 <= kappa < 1"}},
        {good + "kappa -0.1;", {"kappa = -0.1", "0 <= kappa < 1"}},
        {good + "alphaMin 0;", {"alphaMin = 0", "0 < alphaMin < 1"}},
        {good + "alphaMin 1.5;", {"alphaMin = 1.5", "0 < alphaMin < 1"}},
        {"B 2.77; Z 0.01;", {"'A' is missing", "#include"}},
        {"A 2; B 2.77;", {"'Z' is missing", "wallCalibration"}},
    };

    for (const Case& c : cases)
    {
        IStringStream is
        (
            "type calibratedParticleSlip; " + c.entries + " value uniform (0 0 0);"
        );
        const dictionary dict(is);
        std::string message;
        try
        {
            tmp<fvPatchVectorField> t(fvPatchVectorField::New(p, U.internalField(), dict));
        }
        catch (const Foam::error& err)
        {
            message = err.message();
        }
        expect(!message.empty(), "no error for: " + c.entries);
        if (message.empty()) continue;
        expect
        (
            message.find("patch frontWall of field U.particles") != std::string::npos,
            "error does not name the patch and field: " + message
        );
        for (const std::string& s : c.mustSay)
        {
            expect(message.find(s) != std::string::npos,
                   "error for '" + c.entries + "' lacks '" + s + "': " + message);
        }
        Info<< "error for '" << c.entries.c_str() << "': " << message.c_str() << endl;
    }
}

}  // namespace


int main(int argc, char *argv[])
{
    argList::addOption("check", "name", "valueFraction | counters | roundTrip | errors");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word check = args.get<word>("check");

    IOdictionary calibration
    (
        IOobject("wallCalibration", runTime.constant(), mesh, IOobject::MUST_READ)
    );
    const Coeffs front
    {
        calibration.get<scalar>("A"), calibration.get<scalar>("B"),
        calibration.get<scalar>("Z"), 0.01, 0.5   // defaults of the patch field
    };
    Coeffs rear = front;
    rear.alphaMin = 0.02;   // as in 0/U.particles
    rear.kappa = 0.3;

    volScalarField alpha
    (
        IOobject("alpha.particles", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );
    volVectorField U
    (
        IOobject("U.particles", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );
    setWallCellAlpha(alpha, slipPatch(U, "frontWall").patch(), frontAlpha);
    setWallCellAlpha(alpha, slipPatch(U, "rearWall").patch(), rearAlpha);

    if (check == "valueFraction")
    {
        checkValueFraction(U, "frontWall", front, frontAlpha);
        checkValueFraction(U, "rearWall", rear, rearAlpha);
    }
    else if (check == "counters")
    {
        checkCounters(U, "frontWall", front, frontAlpha);
        checkCounters(U, "rearWall", rear, rearAlpha);
    }
    else if (check == "roundTrip")
    {
        checkRoundTrip(U, "frontWall");
        checkRoundTrip(U, "rearWall");
    }
    else if (check == "errors")
    {
        checkErrors(U);
    }
    else
    {
        FatalErrorInFunction << "unknown -check " << check << exit(FatalError);
    }

    return ligfoamTfmTest::finish(check);
}
