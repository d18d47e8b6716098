/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "segregationFlux.H"
#include "granularMixture.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(segregationFlux, 0);
    defineRunTimeSelectionTable(segregationFlux, dictionary);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalarList Foam::segregationFlux::readSpeciesCoeffs
(
    const word& key,
    const dimensionSet& dims
) const
{
    if (!coeffs_.isDict(key))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Missing sub-dictionary '" << key << "' (one value per species "
            << mixture_.names() << ") in " << coeffs_.name() << nl
            << exit(FatalIOError);
    }

    const dictionary& kDict = coeffs_.subDict(key);
    scalarList values(mixture_.nSpecies());

    forAll(values, i)
    {
        const word& name = mixture_.names()[i];
        const dimensionedScalar v(name, dims, kDict);

        if (v.value() < 0)
        {
            FatalIOErrorInFunction(kDict)
                << "Keyword '" << name << "' in " << kDict.name()
                << " must be >= 0, found " << v.value() << nl
                << exit(FatalIOError);
        }

        values[i] = v.value();
    }

    return values;
}


Foam::tmp<Foam::surfaceScalarField> Foam::segregationFlux::zeroFlux
(
    const word& name
) const
{
    return surfaceScalarField::New
    (
        name,
        mixture_.mesh(),
        dimensionedScalar(dimVolume/dimTime, Zero)
    );
}


void Foam::segregationFlux::zeroBoundaries(surfaceScalarField& phi)
{
    surfaceScalarField::Boundary& bf = phi.boundaryFieldRef();

    forAll(bf, patchi)
    {
        if (!bf[patchi].coupled())
        {
            bf[patchi] = 0;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::segregationFlux::segregationFlux
(
    const word& type,
    const dictionary& dict,
    const granularMixture& mixture,
    const bool needCoeffs
)
:
    coeffs_(dict.subOrEmptyDict(type + "Coeffs")),
    mixture_(mixture)
{
    if (needCoeffs && !dict.isDict(type + "Coeffs"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing sub-dictionary '" << type << "Coeffs' in "
            << dict.name() << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField>
Foam::segregationFlux::phiDrift(const label i) const
{
    return zeroFlux("phiDrift." + mixture_.names()[i]);
}


// ************************************************************************* //
