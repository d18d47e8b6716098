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
    The species time step: controls, the segregation model's re-read,
    sub-cycling above maxSubCycleCo, the bulk mass flux rhoPhi of the
    applied species fluxes, and the log.

\*---------------------------------------------------------------------------*/

#include "granularSpeciesTransport.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::granularSpeciesTransport::updateSegregation()
{
    if (mixture_.readIndex() == segregationReadIndex_)
    {
        return;
    }

    Info<< "Re-reading the segregation flux model from "
        << mixture_.objectPath() << endl;

    segregation_.clear();
    segregation_ =
        segregationFlux::New(mixture_.subDict("segregationFlux"), mixture_);
    segregationReadIndex_ = mixture_.readIndex();
}


Foam::label Foam::granularSpeciesTransport::nSubCycles
(
    const scalar deltaT,
    const scalarField& sumPhi
) const
{
    // Courant number of the bulk flux and of the last step's drift
    scalar Co = 0;
    forAll(sumPhi, celli)
    {
        Co = max(Co, max(sumPhi[celli], sumPhiMax_[celli])/mesh_.V()[celli]);
    }
    Co = 0.5*returnReduce(Co, maxOp<scalar>())*deltaT;

    // SSPRK(s,2) is bounded up to s - 1 times the explicit step's limit
    const scalar CoLimit =
        controls_.maxSubCycleCo*max(label(1), controls_.nStages - 1);

    // Compared as a scalar: a diverging step would overflow a label
    const scalar n = std::ceil(Co/CoLimit - 1e-12);

    if (!(n <= controls_.maxSubCycles))
    {
        FatalErrorInFunction
            << "At time " << mesh_.time().timeName() << " the species Courant"
            << " number " << Co << " (deltaT " << deltaT << " s) needs " << n
            << " sub-cycles, more than maxSubCycles "
            << controls_.maxSubCycles << " (system/fvSolution, solver"
            << " dictionary of " << mixture_.fi(0).name() << "): the time"
            << " step is far above the species transport's limit.  Use"
            << " adjustTimeStep yes with maxSpeciesCo <= " << CoLimit
            << " (the transport's limit), a smaller"
            << " deltaT, or raise maxSubCycles.  Nothing was written for"
            << " this time." << nl << exit(FatalError);
    }

    return max(label(1), label(n));
}


void Foam::granularSpeciesTransport::subCycle
(
    const label nSub,
    const scalar deltaT,
    const scalarField& sumPhi
)
{
    // Explicit transport is bounded for Courant numbers up to 1 only:
    // sub-cycle, and say so
    if (!subCycleWarned_)
    {
        WarningInFunction
            << "Species Courant number above maxSubCycleCo"
            << (controls_.nStages > 1 ? " times (nStages - 1)" : "")
            << " at time "
            << mesh_.time().timeName() << ": the species transport is"
            << " sub-cycled (" << nSub << " sub-steps); reduce maxCo /"
            << " deltaT for accuracy" << endl;
        subCycleWarned_ = true;
    }
    Info<< "Species transport: " << nSub << " sub-cycles" << endl;

    PtrList<volScalarField>& fs = mixture_.fs();
    PtrList<scalarField> old0(fs.size());
    PtrList<surfaceScalarField> sumPhis(fs.size());

    forAll(fs, i)
    {
        old0.set(i, new scalarField(fs[i].oldTime().primitiveField()));
    }

    const scalar dtSub = deltaT/nSub;
    for (label k = 0; k < nSub; ++k)
    {
        // The flux magnitudes of this sub-step only (the last one is kept
        // for the Courant number of the next step)
        if (k > 0)
        {
            sumPhiMax_ = sumPhi;
        }

        step(dtSub);

        forAll(fs, i)
        {
            if (k == 0)
            {
                sumPhis.set(i, new surfaceScalarField(alphaPhis_[i]));
            }
            else
            {
                sumPhis[i] += alphaPhis_[i];
            }
        }
    }

    // Step averages of the applied fluxes; the true old-time fields
    forAll(fs, i)
    {
        alphaPhis_[i] = sumPhis[i]/scalar(nSub);
        fs[i].oldTime().primitiveFieldRef() = old0[i];
    }
}


void Foam::granularSpeciesTransport::step(const scalar deltaT)
{
    const label s = controls_.nStages;

    if (s == 1)
    {
        advect(deltaT);
        driftAndDiffuse(deltaT);
        return;
    }

    // SSPRK(s,2): s explicit steps of h from f^n, each from the last
    PtrList<volScalarField>& fs = mixture_.fs();
    PtrList<scalarField> f0(fs.size());
    PtrList<surfaceScalarField> Fsum(fs.size());
    forAll(fs, i)
    {
        f0.set(i, new scalarField(fs[i].primitiveField()));
    }

    // The bulk part of the Courant sums: each stage adds its drift to it,
    // and the largest stage's is kept
    const scalarField sumPhiMax0(sumPhiMax_);
    scalarField sumPhiMaxStages(sumPhiMax0);

    const scalar h = deltaT/(s - 1);
    for (label k = 0; k < s; ++k)
    {
        sumPhiMax_ = sumPhiMax0;

        advect(h);
        driftAndDiffuse(h);

        forAll(fs, i)
        {
            if (k == 0)
            {
                Fsum.set(i, new surfaceScalarField(alphaPhis_[i]));
            }
            else
            {
                Fsum[i] += alphaPhis_[i];
            }
        }
        sumPhiMaxStages = max(sumPhiMaxStages, sumPhiMax_);
    }

    // f^n+1 = f^n/s + (s - 1) f_s/s: a convex combination of two bounded
    // states, equal to f^n - dt div(mean of the stage fluxes) to round-off
    const scalar w = scalar(s - 1)/s;
    forAll(fs, i)
    {
        scalarField& fI = fs[i].primitiveFieldRef();
        fI = (1 - w)*f0[i] + w*fI;
        fs[i].correctBoundaryConditions();
        fs[i].oldTime().primitiveFieldRef() = f0[i];
        alphaPhis_[i] = Fsum[i]/scalar(s);
    }
    // The Courant sums of the largest stage (the step's Courant number is
    // s - 1 times each stage's)
    sumPhiMax_ = sumPhiMaxStages;
    mixture_.correctDensity();
    correctAir();
}


void Foam::granularSpeciesTransport::report() const
{
    for (const packingLimiter::result& r : {advectLimited_, driftLimited_})
    {
        if (r.nLimited > 0 || r.strict)
        {
            Info<< "Packing limiter active in " << r.nLimited << " cells"
                << (r.strict ? " (strict fallback)" : "") << endl;
        }
    }

    forAll(alphaPhis_, i)
    {
        const volScalarField& fi = mixture_.fi(i);
        Info<< "Species " << mixture_.names()[i]
            << ": mass = " << mixture_.mass(i)
            << "  min = " << gMin(fi.primitiveField())
            << "  max = " << gMax(fi.primitiveField()) << endl;
    }
    Info<< "Solids: max f = " << gMax(mixture_.f().primitiveField())
        << " (fMax " << mixture_.fMax() << ")" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularSpeciesTransport::solve()
{
    controls_ = controls(mesh_, mixture_.fi(0).name(), mixture_.fMax());
    updateSegregation();

    const scalar deltaT = mesh_.time().deltaTValue();

    // Sum of |phi| per cell: phi is fixed during the species stage
    scalarField sumPhi(mesh_.nCells(), Zero);
    addMagSum(phi_, sumPhi);

    const label nSub = nSubCycles(deltaT, sumPhi);

    sumPhiMax_ = sumPhi;

    if (nSub == 1)
    {
        step(deltaT);
    }
    else
    {
        subCycle(nSub, deltaT, sumPhi);
    }

    // Bulk mass flux consistent with the applied species fluxes: air carries
    // the rest of phi
    rhoPhi_ = phi_*mixture_.rhoAir();

    forAll(alphaPhis_, i)
    {
        rhoPhi_ += alphaPhis_[i]*(mixture_.rhoSpecies(i) - mixture_.rhoAir());
    }

    report();
}


// ************************************************************************* //
