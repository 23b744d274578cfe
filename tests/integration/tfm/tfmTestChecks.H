/*---------------------------------------------------------------------------*\
  The checks of the foam-side/tfm test applications: failures counted and the
  first of them printed as "FAIL ..." lines, and the "PASS <check>" line and
  exit status that tests/integration/tfm/tfm_case.py reads.
\*---------------------------------------------------------------------------*/
#ifndef ligfoamTfmTestChecks_H
#define ligfoamTfmTestChecks_H

#include "messageStream.H"

#include <algorithm>
#include <cmath>
#include <string>

namespace ligfoamTfmTest
{

inline int nFailures = 0;

inline void expect(const bool ok, const std::string& what)
{
    if (!ok && ++nFailures <= 50)
    {
        Foam::Info<< "FAIL " << what.c_str() << Foam::endl;
    }
}

inline bool close(const double a, const double b, const double rel)
{
    return std::abs(a - b) <= rel*std::max(std::abs(a), std::abs(b));
}

// The exit status of the check, with its PASS line or its failure count.
inline int finish(const std::string& check)
{
    if (nFailures)
    {
        Foam::Info<< nFailures << " failure(s) in " << check.c_str() << Foam::endl;
        return 1;
    }
    Foam::Info<< "PASS " << check.c_str() << Foam::endl;
    return 0;
}

}  // namespace ligfoamTfmTest

#endif
