/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
    Copyright (C) 2026 granularSegregationFoam contributors
-------------------------------------------------------------------------------
License
    This file is part of granularSegregationFoam, which derives from and
    links OpenFOAM (https://www.openfoam.com).

    granularSegregationFoam is free software: you can redistribute it and/or
    modify it under the terms of the GNU General Public License as published
    by the Free Software Foundation, either version 3 of the License, or (at
    your option) any later version.

    granularSegregationFoam is distributed in the hope that it will be
    useful, but WITHOUT ANY WARRANTY; without even the implied warranty of
    MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General
    Public License for more details.

    You should have received a copy of the GNU General Public License along
    with granularSegregationFoam (the file LICENSE).  If not, see
    <http://www.gnu.org/licenses/>.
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
    // invT & surfaceSum(SfHat*ssf) in one pass over the faces: each face's
    // SfHat*ssf added to its owner and neighbour in surfaceSum's order, then
    // the patch faces, then the tensor product per cell; the boundary values
    // are those of correctBoundaryConditions alone (extrapolated, or the
    // constraint patches' own evaluation of the cell values), so the
    // intermediate fields' boundaries are not formed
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
            mesh_,
            dimensioned<vector>
            (
                invT_().dimensions()*SfHat_().dimensions()*ssf.dimensions(),
                Zero
            ),
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
    vectorField& r = trecon.ref().primitiveFieldRef();

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const vectorField& SfHatI = SfHat_().primitiveField();
    const scalarField& ssfI = ssf.primitiveField();

    forAll(own, facei)
    {
        const vector v = SfHatI[facei]*ssfI[facei];
        r[own[facei]] += v;
        r[nei[facei]] += v;
    }

    forAll(mesh_.boundary(), patchi)
    {
        const labelUList& fc = mesh_.boundary()[patchi].faceCells();
        const vectorField& pSfHat = SfHat_().boundaryField()[patchi];
        const scalarField& pssf = ssf.boundaryField()[patchi];

        forAll(fc, j)
        {
            r[fc[j]] += pSfHat[j]*pssf[j];
        }
    }

    const tensorField& invT = invT_().primitiveField();
    forAll(r, celli)
    {
        r[celli] = invT[celli] & r[celli];
    }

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
