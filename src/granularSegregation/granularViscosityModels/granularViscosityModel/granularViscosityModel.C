/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "granularViscosityModel.H"
#include "granularMixture.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(granularViscosityModel, 0);
    defineRunTimeSelectionTable(granularViscosityModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularViscosityModel::granularViscosityModel
(
    const word& type,
    const dictionary& dict,
    const granularMixture& mixture
)
:
    coeffs_(dict.subOrEmptyDict(type + "Coeffs")),
    mixture_(mixture)
{
    if (!dict.isDict(type + "Coeffs"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing sub-dictionary '" << type << "Coeffs' in "
            << dict.name() << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::granularViscosityModel::solidsWeight() const
{
    return tmp<volScalarField>::New("solidsWeight", mixture_.f());
}


// ************************************************************************* //
