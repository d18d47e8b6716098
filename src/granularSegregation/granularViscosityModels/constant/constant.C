/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "constant.H"
#include "granularMixture.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularViscosityModels
{
    defineTypeNameAndDebug(constant, 0);
    addToRunTimeSelectionTable(granularViscosityModel, constant, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularViscosityModels::constant::constant
(
    const dictionary& dict,
    const granularMixture& mixture
)
:
    granularViscosityModel(typeName, dict, mixture),
    mu_("mu", dimDynamicViscosity, coeffs_)
{
    if (mu_.value() <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword 'mu' in " << coeffs_.name() << " must be > 0, found "
            << mu_.value() << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::granularViscosityModels::constant::muGran() const
{
    return volScalarField::New
    (
        "muGran",
        mixture_.mesh(),
        mu_
    );
}


// ************************************************************************* //
