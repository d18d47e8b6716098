/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "segregationFlux.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::segregationFlux> Foam::segregationFlux::New
(
    const word& modelType,
    const dictionary& dict,
    const granularMixture& mixture
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "segregationFlux model",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<segregationFlux>(cstrIter()(dict, mixture));
}


Foam::autoPtr<Foam::segregationFlux> Foam::segregationFlux::New
(
    const dictionary& dict,
    const granularMixture& mixture
)
{
    const word modelType(dict.get<word>("model"));

    Info<< "Selecting segregationFlux model " << modelType << endl;

    return New(modelType, dict, mixture);
}


// ************************************************************************* //
