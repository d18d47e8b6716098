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
    Test-packingLimiter

Description
    \brief The packing limiter alone (src/granularSegregation/packingLimiter)
    on random fields and fluxes of any mesh.

    N species fractions are drawn at random in every cell, with the total
    set exactly to fMax in a share of the cells (packed) and a little above
    it in a few (the continuity error of a bulk flux); random fluxes of
    every species on the internal faces (zero on the boundary, so the mass
    of each species is conserved) with a Courant number up to -amplitude.
    The fluxes are limited and applied over one step, and checked:

    - every species stays >= 0 (to 1e-15),
    - a cell below fMax stays <= fMax, a cell above it does not gain,
    - every species' mass is unchanged (to 1e-13 relative),
    - a limited flux keeps its sign and is not larger than the raw one,
    - an inactive species (-inactive) carries no flux and is unchanged.

    Prints the limiter's result and the measured bounds; exits 1 with a
    FatalError on a failed check (tests/test_packing_limiter.py).

    -noLimit applies the raw fluxes: a negative control, the checks must
    then fail.

    -compareFull limits the same fluxes a second time with the full face
    pass in every iteration (packingLimiter::control::activeSet false) and
    prints the number of face fluxes whose bits differ (fullDiffering) and
    whether the two results agree (fullSameResult): the active set must
    change no bit.

Usage
    Test-packingLimiter [-species 3] [-amplitude 5] [-fMax 0.6] [-nIter 20]
        [-seed 1] [-inactive] [-noLimit] [-compareFull]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "packingLimiter.H"
#include "Random.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addOption("species", "label", "number of species (3)");
    argList::addOption("amplitude", "scalar", "largest Courant number (5)");
    argList::addOption("fMax", "scalar", "packing cap (0.6)");
    argList::addOption("nIter", "label", "limiter iterations (20)");
    argList::addOption("seed", "label", "random seed (1)");
    argList::addBoolOption("inactive", "the last species is inactive");
    argList::addBoolOption
    (
        "compareFull",
        "compare with the full face pass in every iteration, bit for bit"
    );
    argList::addBoolOption
    (
        "noLimit",
        "apply the raw fluxes (a negative control: the checks must fail)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const label N = args.getOrDefault<label>("species", 3);
    const scalar amplitude = args.getOrDefault<scalar>("amplitude", 5);
    const scalar fMax = args.getOrDefault<scalar>("fMax", 0.6);
    const bool inactiveLast = args.found("inactive");

    packingLimiter::control ctrl;
    ctrl.nIter = args.getOrDefault<label>("nIter", 20);

    Random rnd(args.getOrDefault<label>("seed", 1));

    const scalarField& V = mesh.V();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalar deltaT = 1;

    // Species fractions: random, a third of the cells packed to fMax
    // exactly, one in twenty 1e-9 above it
    PtrList<volScalarField> fs(N);
    boolList active(N, true);
    if (inactiveLast)
    {
        active[N-1] = false;
    }

    forAll(fs, i)
    {
        fs.set
        (
            i,
            new volScalarField
            (
                IOobject("f." + Foam::name(i), runTime.timeName(), mesh),
                mesh,
                dimensionedScalar(dimless, Zero),
                zeroGradientFvPatchScalarField::typeName
            )
        );
    }

    forAll(V, celli)
    {
        scalar sum = 0;
        forAll(fs, i)
        {
            fs[i][celli] = active[i] ? rnd.sample01<scalar>() : 0.1;
            sum += fs[i][celli];
        }
        const scalar u = rnd.sample01<scalar>();
        const scalar target =
            (u < 0.05) ? fMax + 1e-9
          : (u < 0.38) ? fMax
          : fMax*rnd.sample01<scalar>();
        forAll(fs, i)
        {
            fs[i][celli] *= target/sum;
        }
    }

    volScalarField f("f", 0*fs[0]);
    forAll(fs, i)
    {
        fs[i].correctBoundaryConditions();
        f += fs[i];
    }

    // Random fluxes on the internal faces, Courant number up to amplitude
    PtrList<surfaceScalarField> F(N);
    forAll(F, i)
    {
        F.set
        (
            i,
            new surfaceScalarField
            (
                IOobject("F." + Foam::name(i), runTime.timeName(), mesh),
                mesh,
                dimensionedScalar(dimVolume/dimTime, Zero)
            )
        );
        if (!active[i])
        {
            continue;
        }
        forAll(own, facei)
        {
            const scalar Vf = min(V[own[facei]], V[nei[facei]]);
            F[i][facei] =
                amplitude*(2*rnd.sample01<scalar>() - 1)*Vf/deltaT
               /mesh.cells()[own[facei]].size();
        }
    }
    const PtrList<surfaceScalarField> F0(F.clone());

    packingLimiter::result res;
    if (!args.found("noLimit"))
    {
        res = packingLimiter::limit(fs, f, fMax, F, deltaT, active, ctrl);
    }

    if (args.found("compareFull"))
    {
        PtrList<surfaceScalarField> Ffull(F0.clone());
        packingLimiter::control full(ctrl);
        full.activeSet = false;
        const packingLimiter::result r =
            packingLimiter::limit(fs, f, fMax, Ffull, deltaT, active, full);

        label nDiffer = 0;
        forAll(F, i)
        {
            forAll(F[i], facei)
            {
                if (F[i][facei] != Ffull[i][facei])
                {
                    ++nDiffer;
                }
            }
            forAll(F[i].boundaryField(), patchi)
            {
                const scalarField& a = F[i].boundaryField()[patchi];
                const scalarField& b = Ffull[i].boundaryField()[patchi];
                forAll(a, j)
                {
                    if (a[j] != b[j])
                    {
                        ++nDiffer;
                    }
                }
            }
        }
        Info<< "fullDiffering " << nDiffer << nl
            << "fullSameResult "
            << (r.nLimited == res.nLimited && r.strict == res.strict) << nl;
    }

    // Apply and check
    scalar minFi = GREAT;
    scalar maxExcess = -GREAT;
    scalar maxGain = -GREAT;
    scalar massError = 0;
    label badFlux = 0;

    volScalarField fNew("fNew", 0*f);
    forAll(fs, i)
    {
        const scalar m0 = gSum(fs[i].primitiveField()*V);
        scalarField fi
        (
            fs[i].primitiveField()
          - deltaT*fvc::surfaceIntegrate(F[i])().primitiveField()
        );
        massError = max(massError, mag(gSum(fi*V) - m0)/m0);
        minFi = min(minFi, gMin(fi));
        fNew.primitiveFieldRef() += fi;

        forAll(own, facei)
        {
            const scalar a = F[i][facei], b = F0[i][facei];
            if (a*b < 0 || mag(a) > mag(b)*(1 + 1e-15))
            {
                ++badFlux;
            }
        }
        if (!active[i] && gMax(mag(F[i].primitiveField())()) > 0)
        {
            ++badFlux;
        }
    }
    forAll(V, celli)
    {
        if (f[celli] <= fMax)
        {
            maxExcess = max(maxExcess, fNew[celli] - fMax);
        }
        else
        {
            maxGain = max(maxGain, fNew[celli] - f[celli]);
        }
    }

    Info<< "nLimited " << res.nLimited << nl
        << "strict " << res.strict << nl
        << "minFi " << minFi << nl
        << "maxExcess " << maxExcess << nl
        << "maxGainAboveCap " << maxGain << nl
        << "massError " << massError << nl
        << "badFluxes " << badFlux << nl;

    if
    (
        minFi < -1e-15 || maxExcess > 1e-12 || maxGain > 1e-12
     || massError > 1e-13 || badFlux > 0
    )
    {
        FatalErrorInFunction
            << "Expected 0 <= f_i, f <= fMax, conserved masses and limited"
            << " fluxes of the raw fluxes' sign" << exit(FatalError);
    }

    Info<< "End" << nl;

    return 0;
}


// ************************************************************************* //
