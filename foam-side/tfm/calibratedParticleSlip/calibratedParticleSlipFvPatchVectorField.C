/*---------------------------------------------------------------------------*\
  ligfoam: TFM wall boundary condition for pseudo-2D gas fluidized beds.
  Built against OpenFOAM v1912 (www.openfoam.com); GPL-3.0-or-later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "calibratedParticleSlipFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        calibratedParticleSlipFvPatchVectorField
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::word
Foam::calibratedParticleSlipFvPatchVectorField::defaultAlphaName() const
{
    return IOobject::groupName("alpha", internalField().group());
}


void Foam::calibratedParticleSlipFvPatchVectorField::checkCoefficients
(
    const dictionary& dict
) const
{
    const word where
    (
        "patch " + patch().name() + " of field " + internalField().name()
      + " (type " + typeName + ")"
    );

    if (!(Z_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << where << ": Z = " << Z_ << " is not allowed."
            << " Z is the bed thickness in m (front to rear wall) and must"
            << " be > 0; the calibration file gives it (e.g. Z 0.01)."
            << exit(FatalIOError);
    }
    if (!(alphaMin_ > 0 && alphaMin_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << where << ": alphaMin = " << alphaMin_ << " is not allowed."
            << " alphaMin cuts alpha_s inside ln(alpha_s) and must satisfy"
            << " 0 < alphaMin < 1 (default 0.01)."
            << exit(FatalIOError);
    }
    if (!(kappa_ >= 0 && kappa_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << where << ": kappa = " << kappa_ << " is not allowed."
            << " kappa bounds c >= -kappa*deltaCoeffs and must satisfy"
            << " 0 <= kappa < 1 (kappa = 1 makes c + deltaCoeffs zero;"
            << " default 0.5)."
            << exit(FatalIOError);
    }
    if (!std::isfinite(A_) || !std::isfinite(B_))
    {
        FatalIOErrorInFunction(dict)
            << where << ": A = " << A_ << ", B = " << B_
            << " are not allowed: both must be finite numbers."
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::calibratedParticleSlipFvPatchVectorField::
calibratedParticleSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    A_(0),
    B_(0),
    Z_(1),
    alphaMin_(0.01),
    kappa_(0.5),
    alphaName_(defaultAlphaName()),
    nAlphaMinFaces_(0),
    nKappaFaces_(0),
    nAlphaMinSinceWrite_(0),
    nKappaSinceWrite_(0),
    nUpdatesSinceWrite_(0)
{
    // partialSlip's (p, iF) constructor leaves refValue uninitialised
    refValue() = Zero;
}


Foam::calibratedParticleSlipFvPatchVectorField::
calibratedParticleSlipFvPatchVectorField
(
    const calibratedParticleSlipFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    A_(ptf.A_),
    B_(ptf.B_),
    Z_(ptf.Z_),
    alphaMin_(ptf.alphaMin_),
    kappa_(ptf.kappa_),
    alphaName_(ptf.alphaName_),
    nAlphaMinFaces_(0),
    nKappaFaces_(0),
    nAlphaMinSinceWrite_(0),
    nKappaSinceWrite_(0),
    nUpdatesSinceWrite_(0)
{}


Foam::calibratedParticleSlipFvPatchVectorField::
calibratedParticleSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    A_(0),
    B_(0),
    Z_(0),
    alphaMin_(dict.lookupOrDefault<scalar>("alphaMin", 0.01)),
    kappa_(dict.lookupOrDefault<scalar>("kappa", 0.5)),
    alphaName_(dict.lookupOrDefault<word>("alpha", defaultAlphaName())),
    nAlphaMinFaces_(0),
    nKappaFaces_(0),
    nAlphaMinSinceWrite_(0),
    nKappaSinceWrite_(0),
    nUpdatesSinceWrite_(0)
{
    for (const word key : {"A", "B", "Z"})
    {
        if (!dict.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "patch " << p.name() << " of field " << iF.name()
                << " (type " << typeName << "): the coefficient '" << key
                << "' is missing. A, B and Z are required; they are written"
                << " by the calibration command: add"
                << " #include \"$FOAM_CASE/constant/wallCalibration\""
                << " inside the patch dictionary, or give them directly."
                << exit(FatalIOError);
        }
    }
    A_ = dict.get<scalar>("A");
    B_ = dict.get<scalar>("B");
    Z_ = dict.get<scalar>("Z");
    checkCoefficients(dict);

    refValue() = Zero;
    this->patchType() = dict.lookupOrDefault<word>("patchType", word::null);

    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        fvPatchVectorField::operator=(patchInternalField());
    }
}


Foam::calibratedParticleSlipFvPatchVectorField::
calibratedParticleSlipFvPatchVectorField
(
    const calibratedParticleSlipFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    A_(ptf.A_),
    B_(ptf.B_),
    Z_(ptf.Z_),
    alphaMin_(ptf.alphaMin_),
    kappa_(ptf.kappa_),
    alphaName_(ptf.alphaName_),
    nAlphaMinFaces_(ptf.nAlphaMinFaces_),
    nKappaFaces_(ptf.nKappaFaces_),
    nAlphaMinSinceWrite_(ptf.nAlphaMinSinceWrite_),
    nKappaSinceWrite_(ptf.nKappaSinceWrite_),
    nUpdatesSinceWrite_(ptf.nUpdatesSinceWrite_)
{}


Foam::calibratedParticleSlipFvPatchVectorField::
calibratedParticleSlipFvPatchVectorField
(
    const calibratedParticleSlipFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    A_(ptf.A_),
    B_(ptf.B_),
    Z_(ptf.Z_),
    alphaMin_(ptf.alphaMin_),
    kappa_(ptf.kappa_),
    alphaName_(ptf.alphaName_),
    nAlphaMinFaces_(ptf.nAlphaMinFaces_),
    nKappaFaces_(ptf.nKappaFaces_),
    nAlphaMinSinceWrite_(ptf.nAlphaMinSinceWrite_),
    nKappaSinceWrite_(ptf.nKappaSinceWrite_),
    nUpdatesSinceWrite_(ptf.nUpdatesSinceWrite_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField>
Foam::calibratedParticleSlipFvPatchVectorField::slipCoefficient
(
    const scalarField& alphaWallCell,
    const scalarField& deltaCoeffs
) const
{
    tmp<scalarField> tc(new scalarField(alphaWallCell.size()));
    scalarField& c = tc.ref();

    forAll(c, facei)
    {
        c[facei] = max
        (
            calibratedCoefficient(alphaWallCell[facei]),
           -kappa_*deltaCoeffs[facei]
        );
    }

    return tc;
}


void Foam::calibratedParticleSlipFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const volScalarField& alpha =
        db().lookupObject<volScalarField>(alphaName_);

    const scalarField alphaWallCell(patch().patchInternalField(alpha));
    const scalarField& deltaCoeffs = patch().deltaCoeffs();

    const scalarField c(slipCoefficient(alphaWallCell, deltaCoeffs));

    label nAlphaMin = 0;
    label nKappa = 0;
    forAll(c, facei)
    {
        if (alphaWallCell[facei] < alphaMin_)
        {
            ++nAlphaMin;
        }

        if (calibratedCoefficient(alphaWallCell[facei]) < -kappa_*deltaCoeffs[facei])
        {
            ++nKappa;
        }
    }

    nAlphaMinFaces_ = returnReduce(nAlphaMin, sumOp<label>());
    nKappaFaces_ = returnReduce(nKappa, sumOp<label>());
    nAlphaMinSinceWrite_ += nAlphaMinFaces_;
    nKappaSinceWrite_ += nKappaFaces_;
    ++nUpdatesSinceWrite_;

    valueFraction() = c/(c + deltaCoeffs);

    partialSlipFvPatchVectorField::updateCoeffs();
}


Foam::tmp<Foam::vectorField>
Foam::calibratedParticleSlipFvPatchVectorField::snGradTransformDiag() const
{
    // partialSlip's diagonal with valueFraction clipped at zero: a negative
    // valueFraction would add a negative (anti-diffusive) contribution to the
    // wall cell's diagonal.  The remainder is carried by
    // gradientBoundaryCoeffs() = snGrad() - gradientInternalCoeffs()*U_P,
    // which transformFvPatchField computes from the full snGrad().
    const vectorField nHat(patch().nf());
    const scalarField vfImplicit(max(valueFraction(), scalar(0)));

    vectorField diag(nHat.size());
    diag.replace(vector::X, mag(nHat.component(vector::X)));
    diag.replace(vector::Y, mag(nHat.component(vector::Y)));
    diag.replace(vector::Z, mag(nHat.component(vector::Z)));

    return vfImplicit*pTraits<vector>::one + (1.0 - vfImplicit)*diag;
}


void Foam::calibratedParticleSlipFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("A", A_);
    os.writeEntry("B", B_);
    os.writeEntry("Z", Z_);
    os.writeEntry("alphaMin", alphaMin_);
    os.writeEntry("kappa", kappa_);
    os.writeEntryIfDifferent<word>("alpha", defaultAlphaName(), alphaName_);
    writeEntry("value", os);

    Info<< typeName << ": patch " << patch().name() << " of "
        << internalField().name() << " at time "
        << db().time().timeName() << ": last update "
        << nAlphaMinFaces_ << " faces with " << alphaName_ << " < alphaMin ("
        << alphaMin_ << "), " << nKappaFaces_
        << " faces with c at the lower bound -kappa*deltaCoeffs (kappa "
        << kappa_ << "); since the previous write "
        << nAlphaMinSinceWrite_ << " and " << nKappaSinceWrite_
        << " face-updates over " << nUpdatesSinceWrite_ << " updates"
        << endl;

    nAlphaMinSinceWrite_ = 0;
    nKappaSinceWrite_ = 0;
    nUpdatesSinceWrite_ = 0;
}


// ************************************************************************* //
