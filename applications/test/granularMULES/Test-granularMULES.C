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
    Test-granularMULES

Description
    \brief The species advection's MULES limiter
    (src/granularSegregation/granularMULES) against OpenFOAM's
    MULES::limit on random fields and fluxes of any mesh, serial or
    parallel: the limited fluxes must be the same bit for bit.

    psi (field "psi", its MULES controls from system/fvSolution's solver
    entry "psi") and its old time are drawn in [0, psiMax] (psiMax 0.6,
    psiMin 0, as the species); the flux phi and the high-order flux phiPsi
    (the upwind flux of psi plus a random correction) at random, with
    Courant numbers up to -amplitude, on every face the mesh has (the
    uncoupled patches included).  Both limiters get the same input, with
    returnCorr (the transport's call) and without.  Printed: the passes
    granularMULES took, the faces whose correction the limiter reduced and
    the faces on which the two results differ in any bit (exit 1 if any).

    -perturb changes psi's old time by one part in 1e12 for OpenFOAM's
    limiter only: a negative control, the results must then
    differ.  -fixedValue gives psi fixedValue patches (the fixed-value
    branch of the bounds) instead of zeroGradient ones.

Usage
    Test-granularMULES [-amplitude 2] [-seed 1] [-fixedValue] [-perturb]
    mpirun -np 2 Test-granularMULES -parallel (after decomposePar)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "MULES.H"
#include "granularMULES.H"
#include "upwind.H"
#include "Random.H"
#include "fixedValueFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"
#include "differingFaces.H"


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addOption("amplitude", "scalar", "largest Courant number (2)");
    argList::addOption("seed", "label", "random seed (1)");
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

    const scalar amplitude = args.getOrDefault<scalar>("amplitude", 2);
    Random rnd(args.getOrDefault<label>("seed", 1) + Pstream::myProcNo());

    const scalar psiMaxValue = 0.6;
    const scalar deltaT = 1;
    const scalar rDeltaT = 1/deltaT;
    const scalarField& V = mesh.V();

    volScalarField psi
    (
        IOobject("psi", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero),
        args.found("fixedValue")
      ? fixedValueFvPatchScalarField::typeName
      : zeroGradientFvPatchScalarField::typeName
    );
    psi.oldTime();

    forAll(psi, celli)
    {
        psi[celli] = psiMaxValue*rnd.sample01<scalar>();
    }
    forAll(psi.boundaryField(), patchi)
    {
        fvPatchScalarField& pp = psi.boundaryFieldRef()[patchi];
        if (pp.fixesValue())
        {
            forAll(pp, j)
            {
                pp[j] = psiMaxValue*rnd.sample01<scalar>();
            }
        }
    }
    psi.correctBoundaryConditions();

    // The old time: the current one moved a little, so that the bounds act
    scalarField& psi0 = psi.oldTime().primitiveFieldRef();
    forAll(psi0, celli)
    {
        psi0[celli] =
            min
            (
                max(psi[celli] + 0.2*(rnd.sample01<scalar>() - 0.5), 0.0),
                psiMaxValue
            );
    }

    // Random fluxes on every face, Courant number up to amplitude
    surfaceScalarField phi
    (
        IOobject("phi", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimVolume/dimTime, Zero)
    );
    phi.setOriented();  // a flux, as the solver's phi
    {
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        forAll(own, facei)
        {
            const scalar Vf = min(V[own[facei]], V[nei[facei]]);
            phi[facei] =
                amplitude*(2*rnd.sample01<scalar>() - 1)*Vf/deltaT
               /mesh.cells()[own[facei]].size();
        }
        forAll(phi.boundaryField(), patchi)
        {
            fvsPatchScalarField& pp = phi.boundaryFieldRef()[patchi];
            const labelUList& fc = mesh.boundary()[patchi].faceCells();
            forAll(pp, j)
            {
                pp[j] =
                    amplitude*(2*rnd.sample01<scalar>() - 1)*V[fc[j]]/deltaT
                   /mesh.cells()[fc[j]].size();
            }
        }
    }

    // The high-order flux: the upwind flux plus a random correction of up
    // to the face flux times psiMax
    surfaceScalarField phiPsi(upwind<scalar>(mesh, phi).flux(psi));
    forAll(phiPsi, facei)
    {
        phiPsi[facei] +=
            psiMaxValue*(2*rnd.sample01<scalar>() - 1)*mag(phi[facei]);
    }
    forAll(phiPsi.boundaryField(), patchi)
    {
        fvsPatchScalarField& pp = phiPsi.boundaryFieldRef()[patchi];
        forAll(pp, j)
        {
            pp[j] +=
                psiMaxValue*(2*rnd.sample01<scalar>() - 1)
               *mag(phi.boundaryField()[patchi][j]);
        }
    }

    const scalarField psiMax(mesh.nCells(), psiMaxValue);
    const scalarField psiMin(mesh.nCells(), Zero);

    label nDiffer = 0;
    label nPasses = 0;
    label nLimited = 0;

    for (const bool returnCorr : {true, false})
    {
        surfaceScalarField phiOF("phiOF", phiPsi);
        surfaceScalarField phiGranular("phiGranular", phiPsi);

        // The granular limiter first, on the unperturbed input
        nPasses = max
        (
            nPasses,
            granularMULES::limit
            (
                rDeltaT, psi, phi, phiGranular, psiMax, psiMin, returnCorr
            )
        );

        if (args.found("perturb"))
        {
            psi.oldTime().primitiveFieldRef() *= 1 + 1e-12;
        }

        MULES::limit
        (
            rDeltaT, geometricOneField(), psi, phi, phiOF,
            zeroField(), zeroField(), psiMax, psiMin, returnCorr
        );

        if (args.found("perturb"))
        {
            psi.oldTime().primitiveFieldRef() = psi0;
        }

        nDiffer += differingFaces(phiOF, phiGranular);

        if (returnCorr)
        {
            // Faces whose correction the limiter reduced by more than
            // round-off
            const surfaceScalarField upwindFlux
            (
                upwind<scalar>(mesh, phi).flux(psi)
            );
            forAll(phiOF, facei)
            {
                const scalar raw = phiPsi[facei] - upwindFlux[facei];
                if (mag(phiOF[facei]) < (1 - 1e-9)*mag(raw))
                {
                    ++nLimited;
                }
            }
            reduce(nLimited, sumOp<label>());
        }
    }

    reduce(nPasses, maxOp<label>());

    Info<< "nLimiterIter "
        << mesh.solverDict("psi").getOrDefault<label>("nLimiterIter", 3) << nl
        << "passes " << nPasses << nl
        << "limitedFaces " << nLimited << nl
        << "differingFaces " << nDiffer << endl;

    if (nDiffer > 0)
    {
        FatalErrorInFunction
            << "granularMULES::limit and MULES::limit differ on " << nDiffer
            << " faces" << exit(FatalError);
    }

    Info<< "End" << endl;

    return 0;
}


// ************************************************************************* //
