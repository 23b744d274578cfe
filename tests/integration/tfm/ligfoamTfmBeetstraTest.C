/*---------------------------------------------------------------------------*\
Application
    ligfoamTfmBeetstraTest

Description
    The twoPhaseEulerFoam Beetstra drag (foam-side/tfm, class
    Foam::dragModels::BeetstraMonodisperse) against ligfoam's coupling core
    (coupling/BeetstraDrag.hpp):

      -check kernel    F(phi, Re) on a grid of phi and Re
      -check K         (in a twoPhaseEulerFoam case) the drag coefficient K
                       of the twoPhaseSystem, cell by cell, against
                       n beta_p = 6 phi/(pi d^3) * 3 pi mu d eps F from the core

    Tolerance 1e-12 relative throughout: the same formula evaluated in a
    different order, so only round-off (a few ulp per operation) separates
    them.  Prints "PASS <check>" or "FAIL ..." lines; exit status 1 on failure.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "BeetstraMonodisperseDrag.H"
#include "twoPhaseSystem.H"
#include "phaseModel.H"
#include "coupling/BeetstraDrag.hpp"
#include "tfmTestChecks.H"

#include <cmath>
#include <string>

using namespace Foam;
using ligfoamTfmTest::close;

namespace
{

void checkKernel()
{
    const scalar phis[] =
        {0, 1e-6, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55, 0.6, 0.62, 0.64};
    const scalar Res[] =
        {0, 1e-8, 1e-4, 1e-2, 0.1, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 5000};
    label n = 0;
    scalar worst = 0;
    for (const scalar phi : phis)
    {
        for (const scalar Re : Res)
        {
            const double core = ligfoam::coupling::beetstraDimensionlessDrag(phi, Re);
            const scalar tfm = dragModels::BeetstraMonodisperse::F(phi, Re);
            worst = max(worst, std::abs(tfm - core)/std::abs(core));
            ++n;
            if (!close(tfm, core, 1e-12))
            {
                ++ligfoamTfmTest::nFailures;
                Info<< "FAIL F(" << phi << ", " << Re << ") = " << tfm
                    << ", core " << core << endl;
            }
        }
    }
    // F -> 1 for phi -> 0, Re -> 0 (docs/physics.md check value), exact
    if (dragModels::BeetstraMonodisperse::F(0, 0) != 1)
    {
        ++ligfoamTfmTest::nFailures;
        Info<< "FAIL F(0, 0) = " << dragModels::BeetstraMonodisperse::F(0, 0) << endl;
    }
    Info<< "kernel: " << n << " (phi, Re) points, worst relative difference "
        << worst << endl;
}

// In a prepared twoPhaseEulerFoam case (the bed case on a small mesh): cell-varied alpha,
// U.air and U.particles, then the system's K against the core's n beta_p, cell by cell.
void checkK(const Time& runTime, const fvMesh& mesh)
{
    #include "readGravitationalAcceleration.H"
    twoPhaseSystem fluid(mesh, g);
    phaseModel& particles = fluid.phase1();
    phaseModel& air = fluid.phase2();
    if (particles.name() != "particles" || air.name() != "air")
    {
        FatalErrorInFunction << "expected phases (particles air)" << exit(FatalError);
    }

    volScalarField& alphaP = particles;
    volScalarField& alphaA = air;
    volVectorField& Up = particles.U();
    volVectorField& Ua = air.U();
    const scalar golden = 0.6180339887498949;
    forAll(alphaP, celli)
    {
        const scalar s = std::fmod(golden*(celli + 1), 1.0);          // in [0, 1)
        const scalar t = std::fmod(golden*golden*(celli + 7), 1.0);
        alphaP[celli] = 0.001 + 0.619*s;                                // 0.001 .. 0.62
        alphaA[celli] = 1 - alphaP[celli];
        Up[celli] = vector(0.1*t, -0.5*s, 0.05);
        Ua[celli] = Up[celli] + vector(0.3*s*t, 12.0*pow4(t), -0.02*t); // Re 0 .. ~900
    }
    alphaP.correctBoundaryConditions();
    alphaA.correctBoundaryConditions();
    Up.correctBoundaryConditions();
    Ua.correctBoundaryConditions();

    const volScalarField K(fluid.Kd());
    const volScalarField rhoAir(air.rho());
    const scalar d = particles.d()().primitiveField()[0];
    const scalar mu = 1.8e-5;   // thermophysicalProperties.air (docs/physics.md §1)
    const scalar pi = constant::mathematical::pi;

    label nChecked = 0;
    scalar worst = 0, ReMin = GREAT, ReMax = 0;
    forAll(K, celli)
    {
        const ligfoam::coupling::GasProperties gas{rhoAir[celli], mu};
        const scalar phi = alphaP[celli];
        const scalar slip = mag(Ua[celli] - Up[celli]);
        const scalar n = 6*phi/(pi*d*d*d);
        const double core =
            n*ligfoam::coupling::beetstraParticleDragCoefficient(phi, slip, d, gas);
        const scalar Re =
            ligfoam::coupling::superficialSlipReynolds(1 - phi, slip, d, gas);
        ReMin = min(ReMin, Re);
        ReMax = max(ReMax, Re);
        worst = max(worst, std::abs(K[celli] - core)/core);
        ++nChecked;
        if (!close(K[celli], core, 1e-12))
        {
            ++ligfoamTfmTest::nFailures;
            if (ligfoamTfmTest::nFailures < 10)
            {
                Info<< "FAIL cell " << celli << ": K " << K[celli] << ", core n beta_p "
                    << core << " (phi " << phi << ", Re " << Re << ")" << endl;
            }
        }
    }
    Info<< "K: " << nChecked << " cells, Re " << ReMin << " .. " << ReMax
        << ", worst relative difference " << worst << endl;
}

}  // namespace


int main(int argc, char *argv[])
{
    argList::addOption("check", "name", "kernel | K");
    argList::noBanner();
    #include "setRootCase.H"

    const word check = args.get<word>("check");
    if (check == "kernel")
    {
        checkKernel();
    }
    else if (check == "K")
    {
        #include "createTime.H"
        #include "createMesh.H"
        checkK(runTime, mesh);
    }
    else
    {
        FatalErrorInFunction << "unknown -check " << check << exit(FatalError);
    }

    return ligfoamTfmTest::finish(check);
}
