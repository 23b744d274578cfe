/*---------------------------------------------------------------------------*\
Application
    ligfoamTfmLiBenyahiaTest

Description
    Checks of the Li & Benyahia (2012) wall patches (foam-side/tfm/LiBenyahiaWall)
    in a prepared twoPhaseEulerFoam case of the LB variant (the front and rear
    walls carry them), face by face, with the solids in simple shear against
    the wall (U_x growing with the distance from it) and the wall faces set to
    slips from none through the linear branch of phi(r) to Coulomb sliding:

      -check slip   the solids slip's valueFraction is c/(c + deltaCoeffs) with
                    c = pi alpha g0 phi sqrt(3 Theta)/(6 (nu - nuFric) alphaMax),
                    phi(r), r = |u|/sqrt(3 Theta), written here from the
                    closed form; after evaluate() the face obeys Johnson &
                    Jackson's wall-shear balance
                      nu_kin du/dn = -pi sqrt(3) phi alpha g0 sqrt(Theta) u/(6 alphaMax)
                    and has no normal velocity
      -check theta  the granular temperature's face obeys Johnson & Jackson's
                    flux balance with the same phi (e_w < 1):
                      kappa dTheta/dn = pi sqrt(3) phi alpha g0 sqrt(Theta_c) |u|^2/(6 alphaMax)
                                      - pi sqrt(3) (1 - e_w^2) alpha g0 sqrt(Theta_c) Theta/(4 alphaMax)

    phi0 comes from analysis/LiBenyahia.hpp's fit (unit-tested there against
    its small-friction limit); everything else is computed here. Prints
    "PASS <check>" or "FAIL ..." lines, exit status 1 on any failure.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "twoPhaseSystem.H"
#include "phaseModel.H"
#include "partialSlipFvPatchFields.H"
#include "mixedFvPatchFields.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "analysis/LiBenyahia.hpp"
#include "tfmTestChecks.H"

#include <cmath>
#include <limits>
#include <string>

using namespace Foam;
using ligfoamTfmTest::close;
using ligfoamTfmTest::expect;

namespace
{

const double pi = 3.14159265358979323846;

// phi(r) of Li & Benyahia (2012), eqs. for the linear branch and sliding, written from the paper
struct Wall
{
    double k, phi0;
    double rStar() const { return 4*k/(7*std::sqrt(6*pi)*phi0); }
    double phi(const double slip, const double Theta) const
    {
        if (slip == 0) return phi0;
        const double r = slip/std::sqrt(3*Theta);
        return r <= rStar()
            ? phi0 - 7*std::sqrt(6*pi)*phi0*phi0*r/(8*k)
            : 2*k/(7*std::sqrt(6*pi)*r);
    }
};

Wall wallOf(const fvPatchField<vector>& Up, double& ew)
{
    OStringStream os;
    Up.write(os);
    IStringStream is(os.str());
    const dictionary dict(is);
    const double mu = dict.get<scalar>("wallFrictionCoefficient");
    ew = dict.get<scalar>("restitutionCoefficient");
    const double k = 3.5*mu*(1 + ew);
    return {k, ligfoam::analysis::liBenyahiaSpecularityAtZeroSlip(k)};
}

struct Fields
{
    volScalarField& alpha;
    volVectorField& U;
    volScalarField& Theta;
    volScalarField& gs0;
    volScalarField& nut;
    volScalarField& nuFric;
    volScalarField& kappa;
    scalar alphaMax;
};

// Face i of a wall: a granular temperature, a slip of r = 0 .. 3 r*, alpha, g0, viscosities
// and conductivity; the cell next to it sheared along x, with a normal velocity the wall removes.
void setWall(Fields& f, const label patchi, const Wall& w)
{
    const fvPatch& p = f.alpha.mesh().boundary()[patchi];
    const labelUList& cells = p.faceCells();
    scalarField a(p.size()), T(p.size()), g0(p.size()), nu(p.size()), nuF(p.size()), kap(p.size());
    vectorField uf(p.size());
    const scalar golden = 0.6180339887498949;
    forAll(cells, i)
    {
        const scalar s = std::fmod(golden*(i + 1), 1.0);
        const scalar t = std::fmod(golden*golden*(i + 3), 1.0);
        a[i] = 0.02 + 0.58*s;
        T[i] = std::pow(10.0, -6 + 4*t);
        const scalar r = i == 0 ? 0 : 3*w.rStar()*std::fmod(golden*(i + 11), 1.0);
        uf[i] = vector(r*std::sqrt(3*T[i]), 0, 0);
        g0[i] = 1 + 20*s*s;
        nu[i] = 1e-4 + 1e-2*t;
        nuF[i] = a[i] > 0.5 ? 0.3*nu[i]*t : 0;
        kap[i] = 1e-3 + 1e-1*s;
        f.alpha[cells[i]] = a[i];
        f.Theta[cells[i]] = T[i]*(0.5 + s);
        // simple shear: the cell's x velocity exceeds the wall's by the shear over half a cell
        f.U[cells[i]] = uf[i] + vector(0.05 + 0.2*t, 0.01*s, -0.03);
    }
    f.alpha.boundaryFieldRef()[patchi] == a;
    f.Theta.boundaryFieldRef()[patchi] == T;
    f.U.boundaryFieldRef()[patchi] == uf;
    f.gs0.boundaryFieldRef()[patchi] == g0;
    f.nut.boundaryFieldRef()[patchi] == nu;
    f.nuFric.boundaryFieldRef()[patchi] == nuF;
    f.kappa.boundaryFieldRef()[patchi] == kap;
}

void checkSlip(Fields& f, const label patchi, const word& name)
{
    fvPatchVectorField& Ub = f.U.boundaryFieldRef()[patchi];
    double ew = 0;
    const Wall w = wallOf(Ub, ew);
    const vectorField uBefore(Ub);
    const scalarField& a = f.alpha.boundaryField()[patchi];
    const scalarField& T = f.Theta.boundaryField()[patchi];
    const scalarField& g0 = f.gs0.boundaryField()[patchi];
    const scalarField nuKin(f.nut.boundaryField()[patchi] - f.nuFric.boundaryField()[patchi]);
    const scalarField& delta = Ub.patch().deltaCoeffs();
    const vectorField nf(Ub.patch().nf());
    const vectorField uCell(Ub.patchInternalField());

    Ub.updateCoeffs();
    const scalarField fraction(refCast<partialSlipFvPatchVectorField>(Ub).valueFraction());
    Ub.evaluate();
    label linear = 0, sliding = 0, still = 0;
    forAll(Ub, i)
    {
        const double phi = w.phi(mag(uBefore[i]), T[i]);
        const double c = pi*a[i]*g0[i]*phi*std::sqrt(3*T[i])/(6*nuKin[i]*f.alphaMax);
        const std::string at = name + " face " + std::to_string(i);
        expect(close(fraction[i], c/(c + delta[i]), 1e-12),
               at + ": valueFraction " + std::to_string(fraction[i]) + ", closed form " + std::to_string(c/(c + delta[i])));
        const vector ut = (tensor::I - sqr(nf[i])) & uCell[i];
        const vector dudn = delta[i]*(Ub[i] - ut);
        const vector stress = nuKin[i]*dudn;
        const vector jj = -pi*std::sqrt(3.0)*phi*a[i]*g0[i]*std::sqrt(T[i])*Ub[i]/(6*f.alphaMax);
        // u_f - u_c cancels where c << deltaCoeffs: its round-off is a few eps of |u_c|
        const double roundOff = 64*std::numeric_limits<double>::epsilon()*nuKin[i]*delta[i]*mag(ut);
        expect(mag(stress - jj) <= roundOff + 1e-12*(mag(stress) + mag(jj)),
               at + ": wall shear " + std::to_string(mag(stress)) + " against JJ's " + std::to_string(mag(jj)));
        expect(mag(Ub[i] & nf[i]) <= 1e-14*mag(Ub[i]) + 1e-300, at + ": normal velocity at the wall");
        const double r = mag(uBefore[i])/std::sqrt(3*T[i]);
        (r == 0 ? still : r <= w.rStar() ? linear : sliding) += 1;
    }
    expect(still > 0 && linear > 0 && sliding > 0, name + ": faces at no slip, on the linear branch and sliding");
    Info<< "slip " << name << ": k " << w.k << ", phi0 " << w.phi0 << ", r* " << w.rStar() << "; "
        << still << " still, " << linear << " linear, " << sliding << " sliding faces" << endl;
}

void checkTheta(Fields& f, const label patchi, const word& name)
{
    fvPatchScalarField& Tb = f.Theta.boundaryFieldRef()[patchi];
    double ew = 0;
    const Wall w = wallOf(f.U.boundaryField()[patchi], ew);
    if (!(ew < 1))
    {
        expect(false, name + ": the case's e_w is 1 (the check needs a dissipating wall)");
        return;
    }
    const vectorField& u = f.U.boundaryField()[patchi];
    const scalarField& a = f.alpha.boundaryField()[patchi];
    const scalarField& g0 = f.gs0.boundaryField()[patchi];
    const scalarField& kap = f.kappa.boundaryField()[patchi];
    const scalarField& delta = Tb.patch().deltaCoeffs();
    const scalarField Tc(Tb.patchInternalField());
    Tb.updateCoeffs();
    Tb.evaluate();
    forAll(Tb, i)
    {
        const double phi = w.phi(mag(u[i]), Tc[i]);
        const double flux = kap[i]*delta[i]*(Tb[i] - Tc[i]);
        const double generation = pi*std::sqrt(3.0)*phi*a[i]*g0[i]*std::sqrt(Tc[i])*magSqr(u[i])/(6*f.alphaMax);
        const double dissipation = pi*std::sqrt(3.0)*(1 - ew*ew)*a[i]*g0[i]*std::sqrt(Tc[i])*Tb[i]/(4*f.alphaMax);
        expect(std::abs(flux - (generation - dissipation)) <= 1e-10*(std::abs(flux) + generation + dissipation),
               name + " face " + std::to_string(i) + ": kappa dTheta/dn " + std::to_string(flux)
               + " against generation - dissipation " + std::to_string(generation - dissipation));
    }
    Info<< "theta " << name << ": " << Tb.size() << " faces, e_w " << ew << endl;
}

}  // namespace


int main(int argc, char *argv[])
{
    argList::addOption("check", "name", "slip | theta");
    argList::noBanner();
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    const word check = args.get<word>("check");
    if (check != "slip" && check != "theta")
    {
        FatalErrorInFunction << "unknown -check " << check << exit(FatalError);
    }

    #include "readGravitationalAcceleration.H"
    twoPhaseSystem fluid(mesh, g);
    phaseModel& particles = fluid.phase1();
    const word n = particles.name();
    Fields f
    {
        particles, particles.U(),
        mesh.lookupObjectRef<volScalarField>(IOobject::groupName("Theta", n)),
        mesh.lookupObjectRef<volScalarField>(IOobject::groupName("gs0", n)),
        mesh.lookupObjectRef<volScalarField>(IOobject::groupName("nut", n)),
        mesh.lookupObjectRef<volScalarField>(IOobject::groupName("nuFric", n)),
        mesh.lookupObjectRef<volScalarField>(IOobject::groupName("kappa", n)),
        mesh.lookupObject<IOdictionary>(IOobject::groupName("turbulenceProperties", n))
            .subDict("RAS").subDict("kineticTheoryCoeffs").get<scalar>("alphaMax")
    };
    for (const word patch : {"frontWall", "rearWall"})
    {
        const label patchi = mesh.boundaryMesh().findPatchID(patch);
        if (patchi < 0)
        {
            FatalErrorInFunction << "no patch " << patch << exit(FatalError);
        }
        double ew = 0;
        setWall(f, patchi, wallOf(f.U.boundaryField()[patchi], ew));
        if (check == "slip")
        {
            checkSlip(f, patchi, patch);
        }
        else
        {
            checkTheta(f, patchi, patch);
        }
    }

    return ligfoamTfmTest::finish(check);
}
