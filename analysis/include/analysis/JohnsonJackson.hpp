#pragma once
// Johnson & Jackson (1987) partial slip, normalised: h_JJ Z as a function of alpha_s alone.
//
//   h_JJ = pi sqrt(3) phi' alpha_s rho_s g0 sqrt(Theta) / (6 alphaMax mu_s)       (docs/physics.md §3)
//
// with the closures of OpenFOAM v1912's twoPhaseEulerFoam kineticTheory. The TFM case
// (cases/tfm, MFIX's closures) uses Syamlal viscosity and CarnahanStarling g0 with
// alphaMax 0.63 — the defaults here; Gidaspow and SinclairJackson are selectable:
//   viscosity  Syamlal:   nu = d_p sqrt(Theta) [ 4/5 alpha^2 g0 (1 + e)/sqrt(pi)
//                         + 1/15 sqrt(pi) g0 (1 + e)(3e - 1) alpha^2 / (3 - e) + 1/6 sqrt(pi) alpha / (3 - e) ]
//              Gidaspow:  nu = d_p sqrt(Theta) [ 4/5 alpha^2 g0 (1 + e)/sqrt(pi)
//                         + 1/15 sqrt(pi) g0 (1 + e) alpha^2 + 1/6 sqrt(pi) alpha
//                         + 10/96 sqrt(pi) / ((1 + e) g0) ]
//   radial     CarnahanStarling: g0 = 1/(1 - a) + 3a/(2 (1 - a)^2) + a^2/(2 (1 - a)^3)
//              SinclairJackson:  g0 = 1 / (1 - (min(alpha, alphaMinFriction)/alphaMax)^(1/3))
// exactly as JohnsonJacksonParticleSlipFvPatchVectorField evaluates c = h_JJ (it uses the
// kinetic part nu - nuFric). sqrt(Theta) cancels, so h_JJ Z depends on alpha_s only.
namespace ligfoam::analysis {

enum class ViscosityModel { Syamlal, Gidaspow };
enum class RadialModel { CarnahanStarling, SinclairJackson };

struct KineticTheoryClosures {
    double restitution = 0.9;        // e
    double alphaMax = 0.63;
    double alphaMinFriction = 0.5;
    double particleDiameter = 1.14e-3;   // d_p [m]
    ViscosityModel viscosity = ViscosityModel::Syamlal;
    RadialModel radial = RadialModel::CarnahanStarling;
};

double sinclairJacksonRadialDistribution(double solidsFraction, const KineticTheoryClosures& k);
double carnahanStarlingRadialDistribution(double solidsFraction);

// h_JJ Z [-] for specularity phi' and bed thickness Z [m]; solidsFraction in (0, alphaMax).
double johnsonJacksonNormalizedSlip(double solidsFraction, double specularity, double bedThickness,
                                    const KineticTheoryClosures& k);

}  // namespace ligfoam::analysis
