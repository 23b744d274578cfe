#pragma once
// Li & Benyahia (2012): Johnson & Jackson's wall condition with a specularity that follows the
// particles' slip on the wall relative to their fluctuations, instead of a fitted constant
// (docs/physics.md §4). Header-only: foam-side/tfm's LiBenyahia patches evaluate it face by face.
//
//   k  = 7/2 mu_w (1 + e_w)                 mu_w particle-wall friction, e_w particle-wall restitution
//   r  = |u_slip| / sqrt(3 Theta)           the slip in units of the fluctuation speed
//   phi(r) = phi0 - 7 sqrt(6 pi) phi0^2 r / (8 k)     for r <= r* = 4 k / (7 sqrt(6 pi) phi0)
//          = 2 k / (7 sqrt(6 pi) r)                   beyond (sliding: a Coulomb wall stress)
//   phi0 = 2 k / (7 pi) for k <= 0.2 (their small-friction limit), else their sixth-order fit in k
//
// The same forms and coefficients as MFIX's BC_JJ_M (phip_jj, check_solids_continuum).
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ligfoam::analysis {

struct LiBenyahiaWall {
    double k = 0.0;                      // 7/2 mu_w (1 + e_w) [-]
    double specularityAtZeroSlip = 0.0;  // phi0 [-]
};

inline constexpr double liBenyahiaPi = 3.14159265358979323846;

// phi0 of Li & Benyahia for k = 7/2 mu_w (1 + e_w): the fit of their Figure (MFIX's coefficients)
// above k = 0.2, their small-friction limit 2k/(7 pi) at and below it.
inline double liBenyahiaSpecularityAtZeroSlip(double k) {
    if (k <= 0.2) return 2.0 * k / (7.0 * liBenyahiaPi);
    const double c[] = {-0.0012596340709032689, 0.10645510095633175,   -0.04281476447854031,
                        0.009759402181229842,   -0.0012508257938705263, 0.00008369829630479206,
                        -0.000002269550565981776};
    double phi0 = 0.0;
    for (int i = 6; i >= 0; --i) phi0 = phi0 * k + c[i];
    return phi0;
}

// The wall of particle-wall friction coefficient mu_w (> 0) and restitution e_w ([0, 1]);
// phi0 (in (0, 1]) from the fit unless given (> 0). Throws std::invalid_argument naming the
// value and the range, so a patch can report it against its dictionary.
inline LiBenyahiaWall liBenyahiaWall(double wallFriction, double wallRestitution,
                                     double specularityAtZeroSlip = 0.0) {
    auto refuse = [](const char* what, double v, const char* allowed) {
        std::ostringstream s;
        s << what << " " << v << ": allowed " << allowed;
        throw std::invalid_argument(s.str());
    };
    if (!(wallFriction > 0.0) || !std::isfinite(wallFriction))
        refuse("wall friction coefficient", wallFriction, "> 0 (tan of the particle-wall friction angle)");
    if (!(wallRestitution >= 0.0 && wallRestitution <= 1.0))
        refuse("wall restitution coefficient", wallRestitution, "0 to 1");
    if (!(specularityAtZeroSlip >= 0.0 && specularityAtZeroSlip <= 1.0))
        refuse("specularity at zero slip", specularityAtZeroSlip, "0 (from the fit) or up to 1");
    LiBenyahiaWall w;
    w.k = 3.5 * wallFriction * (1.0 + wallRestitution);
    // the fit rises with k up to k = 10 and turns down beyond (negative from 12.9); mu_w <= 1
    // keeps k <= 7
    if (specularityAtZeroSlip == 0.0 && w.k > 10.0)
        refuse("k = 7/2 mu_w (1 + e_w) =", w.k, "up to 10 for the fit of phi0 (give phi0 for a rougher wall)");
    w.specularityAtZeroSlip = specularityAtZeroSlip > 0.0 ? specularityAtZeroSlip : liBenyahiaSpecularityAtZeroSlip(w.k);
    return w;
}

// The slip r* where the linear branch meets the sliding one (phi = phi0 / 2 there).
inline double liBenyahiaSlidingSlip(const LiBenyahiaWall& w) {
    return 4.0 * w.k / (7.0 * std::sqrt(6.0 * liBenyahiaPi) * w.specularityAtZeroSlip);
}

// phi for a slip speed |u_slip| [m/s] at granular temperature Theta [m^2/s^2]. No fluctuations
// (Theta <= 0) with a slip is pure sliding: phi -> 0; no slip at all is phi0.
inline double liBenyahiaSpecularity(double slipSpeed, double granularTemperature, const LiBenyahiaWall& w) {
    if (slipSpeed <= 0.0) return w.specularityAtZeroSlip;
    if (granularTemperature <= 0.0) return 0.0;
    const double r = slipSpeed / std::sqrt(3.0 * granularTemperature);
    const double s = std::sqrt(6.0 * liBenyahiaPi);
    if (r <= liBenyahiaSlidingSlip(w))
        return w.specularityAtZeroSlip - 7.0 * s * w.specularityAtZeroSlip * w.specularityAtZeroSlip * r / (8.0 * w.k);
    return 2.0 * w.k / (7.0 * s * r);
}

}  // namespace ligfoam::analysis
