/*---------------------------------------------------------------------------*\
  ligfoam: TFM wall boundary condition for pseudo-2D gas fluidized beds.
  Built against OpenFOAM v1912 (www.openfoam.com); GPL-3.0-or-later, as OpenFOAM.
-------------------------------------------------------------------------------
Class
    Foam::calibratedParticleSlipFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    Partial slip for the particulate (solids) velocity on the front and rear
    walls of a pseudo-2D bed, with the slip coefficient calibrated from DEM
    (Hernandez-Jimenez, Third, Acosta-Iborra & Mueller; ligfoam's
    docs/physics.md §4):

        c  = (A ln max(alpha_s, alphaMin) + B)/Z          [1/m]
        c  = max(c, -kappa*deltaCoeffs)                   (lower bound)
        valueFraction = c/(c + deltaCoeffs)

    so that the tangential wall velocity satisfies dU_t/dn = c U_t at the
    wall, with alpha_s the solids fraction of the wall cell (the cell next to
    each face) and h_w Z = A ln alpha_s + B the normalised slip coefficient
    fitted by ligfoam's calibration tool.  The normal component is zero, as
    for partialSlip.

    Negative c (particles faster at the wall, dilute regions) is physics and
    is kept.  It is bounded below by -kappa*deltaCoeffs (kappa < 1), i.e.
    valueFraction >= -kappa/(1 - kappa): with the default kappa = 0.5 the wall
    value is at most twice the wall cell's tangential value.  The part of the
    wall flux with negative valueFraction is treated explicitly (deferred
    correction, see snGradTransformDiag): an implicit negative coefficient
    would take diagonal dominance away from the wall cells.  The converged
    value and wall gradient are those of the formula above.

    At each write the log reports, for this patch (summed over processors),
    how many faces had alpha_s < alphaMin and how many had c at the lower
    bound at the last update, and the same counts summed over all updates
    since the previous write.

    The coefficients A, B and Z may be written in the patch dictionary or
    come from the include file written by ligfoam's calibration command
    (keys A, B, Z plus provenance comments): put
    \c #include "$FOAM_CASE/constant/wallCalibration" inside the patch
    dictionary.  Written time directories carry the expanded values.

Usage
    \table
        Property  | Description                                 | Required | Default
        A         | slope of h_w Z against ln(alpha_s) [-]      | yes      |
        B         | intercept of h_w Z [-]                      | yes      |
        Z         | bed thickness (front to rear wall) [m], > 0 | yes      |
        alphaMin  | lower cut of alpha_s in the log, 0 < . < 1  | no       | 0.01
        kappa     | c >= -kappa*deltaCoeffs, 0 <= kappa < 1     | no       | 0.5
        alpha     | name of the solids volume fraction field    | no       | alpha.<phase of U>
        value     | initial patch value                         | yes      |
    \endtable

    Example of the boundary condition specification:
    \verbatim
    frontWall
    {
        type            calibratedParticleSlip;
        #include        "$FOAM_CASE/constant/wallCalibration"  // A, B, Z
        alphaMin        0.01;
        kappa           0.5;
        value           uniform (0 0 0);
    }
    \endverbatim

    Load with \c libs ("libligfoamTfmWallSlip.so"); in controlDict.  The
    condition needs no twoPhaseEulerFoam class: it only looks up the alpha
    field by name.

See also
    Foam::partialSlipFvPatchField
    Foam::JohnsonJacksonParticleSlipFvPatchVectorField

SourceFiles
    calibratedParticleSlipFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef calibratedParticleSlipFvPatchVectorField_H
#define calibratedParticleSlipFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
           Class calibratedParticleSlipFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class calibratedParticleSlipFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    // Private data

        //- Slope of the normalised slip coefficient against ln(alpha) [-]
        scalar A_;

        //- Intercept of the normalised slip coefficient [-]
        scalar B_;

        //- Bed thickness [m]
        scalar Z_;

        //- Lower cut of the solids fraction inside the logarithm [-]
        scalar alphaMin_;

        //- Lower bound of c as a fraction of deltaCoeffs [-]
        scalar kappa_;

        //- Name of the solids volume fraction field
        word alphaName_;

        //- Faces with alpha < alphaMin at the last update (all processors)
        label nAlphaMinFaces_;

        //- Faces with c at the lower bound at the last update (all processors)
        label nKappaFaces_;

        //- The same counts summed over the updates since the last write
        mutable label nAlphaMinSinceWrite_;
        mutable label nKappaSinceWrite_;
        mutable label nUpdatesSinceWrite_;


    // Private Member Functions

        //- Default name of the alpha field: alpha.<group of this field>
        word defaultAlphaName() const;

        //- Check the coefficients; FatalIOError naming the patch otherwise
        void checkCoefficients(const dictionary& dict) const;

        //- The calibrated c = (A ln max(alpha, alphaMin) + B)/Z [1/m], before
        //  its lower bound -kappa*deltaCoeffs
        scalar calibratedCoefficient(const scalar alphaWallCell) const
        {
            return (A_*log(max(alphaWallCell, alphaMin_)) + B_)/Z_;
        }


public:

    //- Runtime type information
    TypeName("calibratedParticleSlip");


    // Constructors

        //- Construct from patch and internal field
        calibratedParticleSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        calibratedParticleSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        calibratedParticleSlipFvPatchVectorField
        (
            const calibratedParticleSlipFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        calibratedParticleSlipFvPatchVectorField
        (
            const calibratedParticleSlipFvPatchVectorField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new calibratedParticleSlipFvPatchVectorField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        calibratedParticleSlipFvPatchVectorField
        (
            const calibratedParticleSlipFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new calibratedParticleSlipFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        // Access

            scalar A() const { return A_; }
            scalar B() const { return B_; }
            scalar Z() const { return Z_; }
            scalar alphaMin() const { return alphaMin_; }
            scalar kappa() const { return kappa_; }
            const word& alphaName() const { return alphaName_; }

            //- Faces (all processors) with alpha < alphaMin, last update
            label nAlphaMinFaces() const { return nAlphaMinFaces_; }

            //- Faces (all processors) with c at -kappa*deltaCoeffs, last update
            label nKappaFaces() const { return nKappaFaces_; }

            //- Face counts summed over the updates since the last write
            label nAlphaMinSinceWrite() const { return nAlphaMinSinceWrite_; }
            label nKappaSinceWrite() const { return nKappaSinceWrite_; }
            label nUpdatesSinceWrite() const { return nUpdatesSinceWrite_; }


        // Evaluation functions

            //- The slip coefficient c [1/m] for wall-cell solids fractions
            //  and the patch deltaCoeffs, with the lower bound applied
            tmp<scalarField> slipCoefficient
            (
                const scalarField& alphaWallCell,
                const scalarField& deltaCoeffs
            ) const;

            //- Update the coefficients associated with the patch field
            virtual void updateCoeffs();

            //- Face-gradient transform diagonal: the implicit part of the
            //  wall flux; negative valueFraction is left explicit
            virtual tmp<vectorField> snGradTransformDiag() const;


        //- Write; also logs the bound counts and resets the since-write ones
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
