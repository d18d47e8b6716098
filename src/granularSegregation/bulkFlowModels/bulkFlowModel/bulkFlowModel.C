/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "bulkFlowModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(bulkFlowModel, 0);
    defineRunTimeSelectionTable(bulkFlowModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bulkFlowModel::bulkFlowModel
(
    const word& type,
    const dictionary& dict,
    volVectorField& U,
    surfaceScalarField& phi
)
:
    coeffs_(dict.subOrEmptyDict(type + "Coeffs")),
    U_(U),
    phi_(phi)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::bulkFlowModel> Foam::bulkFlowModel::New
(
    const dictionary& dict,
    volVectorField& U,
    surfaceScalarField& phi
)
{
    const word modelType(dict.getOrDefault<word>("model", "solve"));

    Info<< "Selecting bulk flow model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "bulkFlow model",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<bulkFlowModel>(cstrIter()(dict, U, phi));
}


// ************************************************************************* //
