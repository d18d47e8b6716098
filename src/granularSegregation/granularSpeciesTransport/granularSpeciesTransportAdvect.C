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

Description
    Stage 1 of the species transport: bulk advection of the N species and
    air as N+1 phases, bounded with MULES, MULES::limitSum and the packing
    limiter (eq. 2 without the drift flux).

\*---------------------------------------------------------------------------*/

#include "granularSpeciesTransport.H"
#include "solidsCompression.H"
#include "fvm.H"
#include "fvc.H"
#include "MULES.H"
#include "granularMULES.H"
#include "limitedCubicFlux.H"
#include "upwind.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::PtrList<Foam::surfaceScalarField>
Foam::granularSpeciesTransport::highOrderFluxes
(
    const UPtrList<const volScalarField>& fs,
    const volScalarField& air
) const
{
    const label N = mixture_.nSpecies();

    const word fScheme("div(phi,f)");
    const word rScheme("div(phirb,f)");

    // High-resolution fluxes of the N species and air (last)
    PtrList<surfaceScalarField> corrs(N + 1);

    forAll(fs, i)
    {
        const word name("phiCorr." + mixture_.names()[i]);
        corrs.set
        (
            i,
            present_[i]
          ? new surfaceScalarField
            (
                name,
                limitedCubicFlux(phi_, fs[i], fScheme)
            )
          : new surfaceScalarField
            (
                IOobject(name, mesh_.time().timeName(), mesh_),
                mesh_,
                dimensionedScalar(phi_.dimensions(), Zero)
            )
        );
    }
    corrs.set
    (
        N,
        new surfaceScalarField
        (
            "phiCorr.air",
            limitedCubicFlux(phi_, air, fScheme)
        )
    );

    // Free-surface compression of the total solids (interFoam's cAlpha),
    // shared among the species in proportion to their fractions; air takes
    // the opposite flux
    if (controls_.cAlpha > 0)
    {
        const surfaceScalarField phirb
        (
            solidsCompressionFlux
            (
                phi_,
                mixture_.f(),
                controls_.cAlpha,
                controls_.fCompression
            )
        );

        forAll(fs, i)
        {
            if (!present_[i])
            {
                continue;
            }
            tmp<surfaceScalarField> tc(fvc::flux(phirb, fs[i], rScheme));
            corrs[i] += tc();
            corrs[N] -= tc;
        }
    }

    return corrs;
}


void Foam::granularSpeciesTransport::advect(const scalar deltaT)
{
    const label N = mixture_.nSpecies();
    PtrList<volScalarField>& fs = mixture_.fs();
    const scalar fMax = mixture_.fMax();
    const scalar rDeltaT = 1.0/deltaT;

    // Boundary values for the current flux: inletOutlet switches on the sign
    // of phi, which the pressure corrector changed since the last step.
    // With stale values an orifice face that turned to outflow would let no
    // material out and pack its cell.
    forAll(fs, i)
    {
        fs[i].correctBoundaryConditions();
    }
    mixture_.correctDensity();
    findPresent();

    correctAir();

    // The state this (sub-)step starts from, for MULES and the upwind
    // update: the old-time fields (equal to the current ones at the start
    // of a time step; the start of the sub-cycle otherwise)
    air_.oldTime().primitiveFieldRef() = air_.primitiveField();
    forAll(fs, i)
    {
        fs[i].oldTime().primitiveFieldRef() = fs[i].primitiveField();
    }

    // Semi-implicit: its own stage (granularSpeciesTransportSemiImplicit.C)
    if (controls_.semiImplicit)
    {
        advectSemiImplicit(deltaT);
        return;
    }

    // High-resolution fluxes of the N species and air (last)
    UPtrList<const volScalarField> fRefs(N);
    forAll(fs, i)
    {
        fRefs.set(i, &fs[i]);
    }
    PtrList<surfaceScalarField> corrs(highOrderFluxes(fRefs, air_));

    const label nCells = mesh_.nCells();
    const scalarField fHi(nCells, fMax), fLo(nCells, Zero);
    const scalarField airHi(nCells, 1.0), airLo(nCells, 1 - fMax);

    forAll(fs, i)
    {
        if (!present_[i])
        {
            continue;
        }
        granularMULES::limit
        (
            rDeltaT, fs[i], phi_, corrs[i], fHi, fLo, true
        );
    }
    granularMULES::limit(rDeltaT, air_, phi_, corrs[N], airHi, airLo, true);

    MULES::limitSum(corrs);

    // Upwind (bounded) update from the old time, then the limited
    // high-resolution corrections.  MULES bounds the corrections only
    // approximately (its limiter is iterated a fixed number of times and
    // limitSum rescales it afterwards); the packing limiter then guarantees
    // f_i >= 0 and f <= fMax exactly, reducing a correction only where
    // needed.
    const upwind<scalar> upwindPhi(mesh_, phi_);
    const scalarField& V = mesh_.V();
    scalarField divF(nCells);

    forAll(fs, i)
    {
        volScalarField& fi = fs[i];
        surfaceScalarField& alphaPhi = alphaPhis_[i];

        if (!present_[i])
        {
            alphaPhi = dimensionedScalar(alphaPhi.dimensions(), Zero);
            continue;
        }

        alphaPhi = upwindPhi.flux(fi);

        // fi0 - deltaT*fvc::surfaceIntegrate(alphaPhi), bit for bit
        netOutflow(alphaPhi, divF);
        const scalarField& f0 = fi.oldTime().primitiveField();
        scalarField& fI = fi.primitiveFieldRef();
        forAll(fI, celli)
        {
            fI[celli] = f0[celli] - deltaT*(divF[celli]/V[celli]);
        }
        fi.correctBoundaryConditions();
    }
    mixture_.correctDensity();

    corrs.setSize(N);
    advectLimited_ = limit(corrs, deltaT);

    applyFluxes(corrs, deltaT);
}


// ************************************************************************* //
