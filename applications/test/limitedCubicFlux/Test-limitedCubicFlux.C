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


Application
    Test-limitedCubicFlux

Description
    \brief The fused limitedCubic face flux
    (src/granularSegregation/limitedCubicFlux) against OpenFOAM's
    fvc::flux with the same scheme, and the fused vanLeer face values
    (limitedFaceValues) against the vanLeer scheme's interpolate, on random
    fields of any mesh (wedges, processor patches): the same values bit for
    bit.

    psi at random in [0, 1) (zeroGradient patches, or fixedValue ones with
    random values: -fixedValue), phi at random on every face; the scheme
    of divSchemes' entry div(phi,psi) (-scheme another name).  Printed: the
    faces and the faces on which the two fluxes, and the two vanLeer face
    values, differ in any bit (exit 1 if any).  -perturb changes psi by one part in 1e12 for OpenFOAM's flux
    only: a negative control, the results must then differ.

Usage
    Test-limitedCubicFlux [-seed 1] [-fixedValue] [-perturb] [-scheme name]
    mpirun -np 2 Test-limitedCubicFlux -parallel (after decomposePar)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "limitedCubicFlux.H"
#include "limitedFaceValues.H"
#include "NVDTVD.H"
#include "vanLeer.H"
#include "Random.H"
#include "differingFaces.H"
#include "fixedValueFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addOption("seed", "label", "random seed (1)");
    argList::addOption("scheme", "word", "divSchemes entry (div(phi,psi))");
    argList::addBoolOption("fixedValue", "fixedValue patches for psi");
    argList::addBoolOption
    (
        "perturb",
        "perturb OpenFOAM's input by 1e-12 (a negative control: the "
        "results must then differ)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    Random rnd(args.getOrDefault<label>("seed", 1) + Pstream::myProcNo());
    const word scheme(args.getOrDefault<word>("scheme", "div(phi,psi)"));

    volScalarField psi
    (
        IOobject("psi", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero),
        args.found("fixedValue")
      ? fixedValueFvPatchScalarField::typeName
      : zeroGradientFvPatchScalarField::typeName
    );
    forAll(psi, celli)
    {
        psi[celli] = rnd.sample01<scalar>();
    }
    forAll(psi.boundaryField(), patchi)
    {
        fvPatchScalarField& pp = psi.boundaryFieldRef()[patchi];
        if (pp.fixesValue())
        {
            forAll(pp, j)
            {
                pp[j] = rnd.sample01<scalar>();
            }
        }
    }
    psi.correctBoundaryConditions();

    surfaceScalarField phi
    (
        IOobject("phi", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimVolume/dimTime, Zero)
    );
    phi.setOriented();  // a flux, as the solver's phi
    forAll(phi, facei)
    {
        phi[facei] = 2*rnd.sample01<scalar>() - 1;
    }
    forAll(phi.boundaryField(), patchi)
    {
        fvsPatchScalarField& pp = phi.boundaryFieldRef()[patchi];
        forAll(pp, j)
        {
            pp[j] = 2*rnd.sample01<scalar>() - 1;
        }
    }

    const surfaceScalarField fused(limitedCubicFlux(phi, psi, scheme));

    // The vanLeer face values of limitedFaceValues (the closures' shares)
    IStringStream noCoeffs("");
    const vanLeerLimiter<NVDTVD> vanLeer(noCoeffs);
    const surfaceScalarField fusedVanLeer
    (
        limitedFaceValues(phi, psi, vanLeer)
    );

    if (args.found("perturb"))
    {
        psi.primitiveFieldRef() *= 1 + 1e-12;
        psi.correctBoundaryConditions();
    }

    const surfaceScalarField reference(fvc::flux(phi, psi, scheme));
    IStringStream vanLeerName("vanLeer");
    const surfaceScalarField referenceVanLeer
    (
        surfaceInterpolationScheme<scalar>::New
        (
            mesh, phi, vanLeerName
        )().interpolate(psi)
    );

    const label nFlux = differingFaces(fused, reference);
    const label nVanLeer = differingFaces(fusedVanLeer, referenceVanLeer);
    const label n = nFlux + nVanLeer;

    Info<< "scheme " << mesh.divScheme(scheme) << nl
        << "faces " << returnReduce(mesh.nFaces(), sumOp<label>()) << nl
        << "differingFluxes " << nFlux << nl
        << "differingVanLeerValues " << nVanLeer << nl
        << "differingFaces " << n << endl;

    if (n > 0)
    {
        FatalErrorInFunction
            << "limitedCubicFlux and fvc::flux differ on " << n << " faces"
            << exit(FatalError);
    }

    Info<< "End" << endl;

    return 0;
}


// ************************************************************************* //
