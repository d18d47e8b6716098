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
    Test-fusedFluxes

Description
    \brief Two fused loops of the transport against OpenFOAM's field
    expressions that they replace, on random fields of any mesh (wedges,
    processor patches): the same values bit for bit.

    - shearInduced's drift flux (eq. 4b, its loops for linear
      interpolation): phiDrift of every species with eta > 0 against
      eta*(interpolate((grad(U) & (1 1 1))/(|U| + U0)) & Sf), zero on the
      uncoupled patches; U at random in [-1, 1)^3 m/s in the cells (its
      patch types as read), the model's coefficients from the case's
      segregationFlux dictionary (shearInducedCoeffs).
    - netOutflow (the species' face sums) divided by the cell volumes
      against fvc::surfaceIntegrate, for a random face flux.

    Printed: the faces (cells) compared and those on which the two differ
    in any bit, or 1 more if the fluxes' orientation differs (exit 1 if
    any).  -perturb changes U and the flux by one
    part in 1e12 for OpenFOAM's expressions only: a negative control, the
    results must then differ.

Usage
    Test-fusedFluxes [-seed 1] [-perturb]
    mpirun -np 2 Test-fusedFluxes -parallel (after decomposePar)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "granularMixture.H"
#include "segregationFlux.H"
#include "granularSpeciesTransport.H"
#include "Random.H"
#include "differingFaces.H"

#include <cstring>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addOption("seed", "label", "random seed (1)");
    argList::addBoolOption
    (
        "perturb",
        "perturb OpenFOAM's input by 1e-12 (a negative control: the "
        "results must then differ)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "readGravitationalAcceleration.H"

    Random rnd(args.getOrDefault<label>("seed", 1) + Pstream::myProcNo());
    const bool perturb = args.found("perturb");

    // Calculated patches with random values (constraint patches keep their
    // types: wedges, processors)
    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        calculatedFvPatchVectorField::typeName
    );
    auto randomVector = [&rnd]()
    {
        vector v;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            v[d] = 2*rnd.sample01<scalar>() - 1;
        }
        return v;
    };
    forAll(U, celli)
    {
        U[celli] = randomVector();
    }
    forAll(U.boundaryField(), patchi)
    {
        fvPatchVectorField& pp = U.boundaryFieldRef()[patchi];
        if (pp.type() == calculatedFvPatchVectorField::typeName)
        {
            forAll(pp, j)
            {
                pp[j] = randomVector();
            }
        }
    }
    U.correctBoundaryConditions();

    granularMixture mixture(mesh);
    const dictionary& segDict = mixture.subDict("segregationFlux");
    autoPtr<segregationFlux> tseg
    (
        segregationFlux::New("shearInduced", segDict, mixture)
    );
    tseg->correct();

    // The reference: eq. (4b) as the field expressions of OpenFOAM
    const dictionary& coeffs = segDict.subDict("shearInducedCoeffs");
    const dimensionedScalar U0
    (
        dimensionedScalar::lookupOrDefault("U0", coeffs, dimVelocity, 1e-4)
    );
    if (perturb)
    {
        U.primitiveFieldRef() *= 1 + 1e-12;
        U.correctBoundaryConditions();
    }
    const volVectorField dir
    (
        "shearInducedDirection",
        (fvc::grad(U) & vector(1, 1, 1))/(mag(U) + U0)
    );
    surfaceScalarField dirFlux(fvc::interpolate(dir) & mesh.Sf());
    forAll(dirFlux.boundaryField(), patchi)
    {
        if (!dirFlux.boundaryField()[patchi].coupled())
        {
            dirFlux.boundaryFieldRef()[patchi] = 0;
        }
    }

    label nDrift = 0;
    label nSpecies = 0;
    forAll(mixture.names(), i)
    {
        if (!tseg->hasDrift(i))
        {
            continue;
        }
        ++nSpecies;
        const dimensionedScalar eta
        (
            "eta",
            dimArea/dimTime,
            coeffs.subDict("eta").get<scalar>(mixture.names()[i])
        );
        nDrift += differingFaces(tseg->phiDrift(i), eta*dirFlux);
    }

    // netOutflow against fvc::surfaceIntegrate
    surfaceScalarField F
    (
        IOobject("F", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimVolume/dimTime, Zero)
    );
    forAll(F, facei)
    {
        F[facei] = 2*rnd.sample01<scalar>() - 1;
    }
    forAll(F.boundaryField(), patchi)
    {
        fvsPatchScalarField& pp = F.boundaryFieldRef()[patchi];
        forAll(pp, j)
        {
            pp[j] = 2*rnd.sample01<scalar>() - 1;
        }
    }
    scalarField sumF(mesh.nCells());
    netOutflow(F, sumF);
    sumF /= mesh.V();
    if (perturb)
    {
        F.primitiveFieldRef() *= 1 + 1e-12;
    }
    const scalarField reference(fvc::surfaceIntegrate(F)().primitiveField());
    label nOutflow = 0;
    forAll(sumF, celli)
    {
        if (std::memcmp(&sumF[celli], &reference[celli], sizeof(scalar)))
        {
            ++nOutflow;
        }
    }
    reduce(nOutflow, sumOp<label>());

    Info<< "faces " << returnReduce(mesh.nFaces(), sumOp<label>()) << nl
        << "cells " << returnReduce(mesh.nCells(), sumOp<label>()) << nl
        << "driftingSpecies " << nSpecies << nl
        << "differingDriftFaces " << nDrift << nl
        << "differingOutflowCells " << nOutflow << endl;

    if (nDrift + nOutflow > 0)
    {
        FatalErrorInFunction
            << "the fused loops and the field expressions differ on "
            << nDrift << " faces and " << nOutflow << " cells"
            << exit(FatalError);
    }

    Info<< "End" << endl;

    return 0;
}


// ************************************************************************* //
