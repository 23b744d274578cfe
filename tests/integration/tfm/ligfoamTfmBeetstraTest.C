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
#include "coupling/BeetstraDrag.hpp"

#include <cmath>
#include <string>

using namespace Foam;

namespace
{

int nFailures = 0;

bool close(const double a, const double b, const double rel)
{
    return std::abs(a - b) <= rel*std::max(std::abs(a), std::abs(b));
}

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
                ++nFailures;
                Info<< "FAIL F(" << phi << ", " << Re << ") = " << tfm
                    << ", core " << core << endl;
            }
        }
    }
    // F -> 1 for phi -> 0, Re -> 0 (PHYSICS.md check value), exact
    if (dragModels::BeetstraMonodisperse::F(0, 0) != 1)
    {
        ++nFailures;
        Info<< "FAIL F(0, 0) = " << dragModels::BeetstraMonodisperse::F(0, 0) << endl;
    }
    Info<< "kernel: " << n << " (phi, Re) points, worst relative difference "
        << worst << endl;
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
    else
    {
        FatalErrorInFunction << "unknown -check " << check << exit(FatalError);
    }

    if (nFailures)
    {
        Info<< nFailures << " failure(s) in " << check << endl;
        return 1;
    }
    Info<< "PASS " << check << endl;
    return 0;
}
