/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "cachedReconstruct.H"
#include "fvcSurfaceIntegrate.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(cachedReconstruct, 0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::cachedReconstruct::calc()
{
    const fvMesh& mesh = mesh_;

    SfHat_.reset(new surfaceVectorField("SfHat", mesh.Sf()/mesh.magSf()));
    invT_.reset
    (
        new volTensorField
        (
            "invSfHatSf",
            inv(fvc::surfaceSum(SfHat_()*mesh.Sf()))
        )
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cachedReconstruct::cachedReconstruct(const fvMesh& mesh)
:
    MeshObject<fvMesh, MoveableMeshObject, cachedReconstruct>(mesh)
{
    calc();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField>
Foam::cachedReconstruct::reconstruct(const surfaceScalarField& ssf) const
{
    tmp<volVectorField> trecon
    (
        new volVectorField
        (
            IOobject
            (
                "volIntegrate(" + ssf.name() + ')',
                ssf.instance(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            invT_() & fvc::surfaceSum(SfHat_()*ssf),
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
    trecon.ref().correctBoundaryConditions();

    return trecon;
}


Foam::tmp<Foam::volVectorField>
Foam::cachedReconstruct::reconstruct
(
    const tmp<surfaceScalarField>& tssf
) const
{
    tmp<volVectorField> tvf(reconstruct(tssf()));
    tssf.clear();
    return tvf;
}


bool Foam::cachedReconstruct::movePoints()
{
    calc();
    return true;
}


// ************************************************************************* //
