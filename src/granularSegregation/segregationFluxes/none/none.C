/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "none.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace segregationFluxes
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(segregationFlux, none, dictionary);
}
}

Foam::segregationFluxes::none::none
(
    const dictionary& dict,
    const granularMixture& mixture
)
:
    segregationFlux(typeName, dict, mixture, false)
{}

// ************************************************************************* //
