/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "diffusion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace segregationFluxes
{
    defineTypeNameAndDebug(diffusion, 0);
    addToRunTimeSelectionTable(segregationFlux, diffusion, dictionary);
}
}

Foam::segregationFluxes::diffusion::diffusion
(
    const dictionary& dict,
    const granularMixture& mixture
)
:
    segregationFlux(typeName, dict, mixture),
    D_(readSpeciesCoeffs("D", dimArea/dimTime))
{}

// ************************************************************************* //
