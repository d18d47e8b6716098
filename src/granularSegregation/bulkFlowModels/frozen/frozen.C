/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "frozen.H"
#include "fvcFlux.H"
#include "fvcDiv.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bulkFlowModels
{
    defineTypeNameAndDebug(frozen, 0);
    addToRunTimeSelectionTable(bulkFlowModel, frozen, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bulkFlowModels::frozen::frozen
(
    const dictionary& dict,
    volVectorField& U,
    surfaceScalarField& phi
)
:
    bulkFlowModel(typeName, dict, U, phi)
{
    const fvMesh& mesh = U.mesh();

    if (coeffs_.found("time"))
    {
        const scalar t = coeffs_.get<scalar>("time");
        const word timeName(mesh.time().timeName(t));

        if (!isDir(mesh.time().path()/timeName))
        {
            FatalIOErrorInFunction(coeffs_)
                << "Keyword 'time' in " << coeffs_.name() << ": no time "
                << "directory " << timeName << " in " << mesh.time().path()
                << nl << exit(FatalIOError);
        }

        Info<< "    frozen bulk flow: U and phi from time " << timeName << endl;

        const volVectorField U0
        (
            IOobject
            (
                U.name(), timeName, mesh,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            ),
            mesh
        );
        U_ == U0;

        IOobject phiIO
        (
            phi.name(), timeName, mesh,
            IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
        );
        if (phiIO.typeHeaderOk<surfaceScalarField>(true))
        {
            phi_ = surfaceScalarField(phiIO, mesh);
        }
        else
        {
            phi_ = fvc::flux(U_);
        }
    }

    const scalarField divPhi(mag(fvc::div(phi_))().primitiveField());
    Info<< "    frozen bulk flow: max |div(phi)| = " << gMax(divPhi)
        << " 1/s" << endl;
}


// ************************************************************************* //
