/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "coulombWallFrictionFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coulombWallFrictionFvPatchVectorField::
coulombWallFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    muW_(0),
    pRef_(0),
    pName_("p"),
    muName_("mu")
{
    refValue() = Zero;
}


Foam::coulombWallFrictionFvPatchVectorField::
coulombWallFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    muW_(dict.get<scalar>("muW")),
    pRef_(dict.getOrDefault<scalar>("pRef", 0)),
    pName_(dict.getOrDefault<word>("p", "p")),
    muName_(dict.getOrDefault<word>("mu", "mu"))
{
    if (muW_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'muW' of patch " << p.name() << " in "
            << iF.name() << " must be >= 0, found " << muW_ << nl
            << exit(FatalIOError);
    }

    // Wall velocity (a moving wall): zero by default
    refValue() =
        dict.found("refValue")
      ? vectorField("refValue", dict, p.size())
      : vectorField(p.size(), Zero);

    valueFraction() =
        dict.found("valueFraction")
      ? scalarField("valueFraction", dict, p.size())
      : scalarField(p.size(), 1.0);

    evaluate();
}


Foam::coulombWallFrictionFvPatchVectorField::
coulombWallFrictionFvPatchVectorField
(
    const coulombWallFrictionFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    muW_(ptf.muW_),
    pRef_(ptf.pRef_),
    pName_(ptf.pName_),
    muName_(ptf.muName_)
{}


Foam::coulombWallFrictionFvPatchVectorField::
coulombWallFrictionFvPatchVectorField
(
    const coulombWallFrictionFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    muW_(ptf.muW_),
    pRef_(ptf.pRef_),
    pName_(ptf.pName_),
    muName_(ptf.muName_)
{}


Foam::coulombWallFrictionFvPatchVectorField::
coulombWallFrictionFvPatchVectorField
(
    const coulombWallFrictionFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    muW_(ptf.muW_),
    pRef_(ptf.pRef_),
    pName_(ptf.pName_),
    muName_(ptf.muName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coulombWallFrictionFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const objectRegistry& db = this->db();

    if
    (
        db.foundObject<volScalarField>(pName_)
     && db.foundObject<volScalarField>(muName_)
    )
    {
        const scalarField& pp =
            patch().lookupPatchField<volScalarField, scalar>(pName_);
        const scalarField& mup =
            patch().lookupPatchField<volScalarField, scalar>(muName_);

        const vectorField n(patch().nf());
        const vectorField Uc(patchInternalField());
        const vectorField Ut(Uc - n*(n & Uc));

        const scalarField tauNoSlip(mup*patch().deltaCoeffs()*mag(Ut));
        const scalarField tauMax(muW_*max(pp - pRef_, scalar(0)));

        scalarField& w = valueFraction();

        forAll(w, facei)
        {
            w[facei] =
                (tauNoSlip[facei] > tauMax[facei])
              ? tauMax[facei]/tauNoSlip[facei]
              : 1.0;
        }
    }

    partialSlipFvPatchVectorField::updateCoeffs();
}


void Foam::coulombWallFrictionFvPatchVectorField::write(Ostream& os) const
{
    partialSlipFvPatchVectorField::write(os);
    os.writeEntry("muW", muW_);
    os.writeEntryIfDifferent<scalar>("pRef", 0, pRef_);
    os.writeEntryIfDifferent<word>("p", "p", pName_);
    os.writeEntryIfDifferent<word>("mu", "mu", muName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        coulombWallFrictionFvPatchVectorField
    );
}

// ************************************************************************* //
