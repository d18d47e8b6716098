/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "solve.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bulkFlowModels
{
    defineTypeNameAndDebug(solve, 0);
    addToRunTimeSelectionTable(bulkFlowModel, solve, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bulkFlowModels::solve::solve
(
    const dictionary& dict,
    volVectorField& U,
    surfaceScalarField& phi
)
:
    bulkFlowModel(typeName, dict, U, phi)
{}


// ************************************************************************* //
