/*---------------------------------------------------------------------------*\
  ligfoam: Beetstra drag for twoPhaseEulerFoam (OpenFOAM v1912).
  GPL-3.0-or-later, as OpenFOAM.
-------------------------------------------------------------------------------
Class
    Foam::dragModels::BeetstraMonodisperse

Description
    Beetstra, van der Hoef & Kuipers (2007) drag for monodisperse spheres,
    run-time selectable in twoPhaseEulerFoam as \c Beetstra.  The C++ class
    name differs from reactingEulerFoam's Beetstra so that the two can never
    be confused at link or load time.

    With phi the dispersed (solids) fraction, eps = 1 - phi and
    Re = eps |U_c - U_d| d/nu_c (Reynolds number on the superficial slip):

        F(phi, Re) = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
                   + 0.413 Re/(24 eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343)
                                        /(1 + 10^(3 phi) Re^(-(1 + 4 phi)/2))

    One particle feels F_d = 3 pi mu d eps (U_c - U_d) F (pressure-gradient
    force excluded, as twoPhaseEulerFoam applies it separately), so the
    volumetric coefficient is

        K = 18 mu phi eps F/d^2.

    twoPhaseEulerFoam forms K = phi Ki, Ki = 0.75 CdRe Cs rho_c nu_c/d^2;
    hence CdRe = 24 eps F (with swarmCorrection none, Cs = 1).  eps is
    max(alpha_c, residualAlpha_c), as in the other models.

    The kernel F(phi, Re) is a public static function so that it can be
    compared with ligfoam's coupling core (tests/integration/tfm).

Usage
    In constant/phaseProperties:
    \verbatim
    drag
    (
        (particles in air)
        {
            type            Beetstra;
            residualRe      1e-3;   // Re is bounded below by this
            swarmCorrection
            {
                type        none;
            }
        }
    );
    \endverbatim

    \table
        Property        | Description                        | Required | Default
        residualRe      | lower bound of Re in F [-], >= 0   | yes      |
        swarmCorrection | twoPhaseEulerFoam swarm correction | yes      |
    \endtable

    and \c libs ("libligfoamTfmBeetstraDrag.so"); in controlDict.

SourceFiles
    BeetstraMonodisperseDrag.C

\*---------------------------------------------------------------------------*/

#ifndef BeetstraMonodisperseDrag_H
#define BeetstraMonodisperseDrag_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class phasePair;

namespace dragModels
{

/*---------------------------------------------------------------------------*\
                    Class BeetstraMonodisperse Declaration
\*---------------------------------------------------------------------------*/

class BeetstraMonodisperse
:
    public dragModel
{
    // Private data

        //- Residual Reynolds number
        const dimensionedScalar residualRe_;


public:

    //- Runtime type information
    TypeName("Beetstra");


    // Static Member Functions

        //- Dimensionless drag F(phi, Re); phi in [0, 1), Re >= 0
        static scalar F(const scalar phi, const scalar Re);


    // Constructors

        //- Construct from a dictionary and a phase pair
        BeetstraMonodisperse
        (
            const dictionary& dict,
            const phasePair& pair,
            const bool registerObject
        );


    //- Destructor
    virtual ~BeetstraMonodisperse() = default;


    // Member Functions

        //- Drag coefficient times Reynolds number: 24 eps F
        virtual tmp<volScalarField> CdRe() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
