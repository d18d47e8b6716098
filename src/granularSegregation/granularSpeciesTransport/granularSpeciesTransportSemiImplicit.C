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
    The semi-implicit species transport (MULESCorr yes), after interFoam's
    semi-implicit MULES: the bulk advection stage (implicit upwind predictor,
    limited high-order corrections) and the drift-diffusion solve of the
    drifting species (implicit upwind drift, deferred high-order
    correction, re-solves with the packing limiter's factors); the stages
    call them from granularSpeciesTransportAdvect.C and
    granularSpeciesTransportDrift.C.

    Implicit upwind with Euler time stepping gives an M-matrix for any time
    step (the drift's matrix is column diagonally dominant even where the
    drift converges), so the predicted f_i are >= 0 to the solver's
    tolerance; the sum over the species of the advection predictors is the
    same equation for f, bounded by fMax where phi is divergence free.  Each
    predictor is applied in flux form with the matrix's face fluxes, so that
    the mass of every species closes to round-off.

\*---------------------------------------------------------------------------*/

#include "granularSpeciesTransport.H"
#include "limitedCubicFlux.H"
#include "fvm.H"
#include "fvc.H"
#include "gaussConvectionScheme.H"
#include "upwind.H"
#include "surfaceInterpolationScheme.H"
#include "IStringStream.H"
#include "CMULES.H"
#include "geometricOneField.H"
#include "zeroField.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::granularSpeciesTransport::advectSemiImplicit(const scalar deltaT)
{
    const label N = mixture_.nSpecies();
    PtrList<volScalarField>& fs = mixture_.fs();
    const scalar fMax = mixture_.fMax();
    const dimensionedScalar rDeltaT("rDeltaT", inv(dimTime), 1.0/deltaT);
    const scalar theta = 1/(1 + controls_.crankNicolson);

    // The start of the (sub-)step, with its boundary values
    PtrList<volScalarField> f0(N + 1);
    forAll(fs, i)
    {
        f0.set(i, new volScalarField("f0." + mixture_.names()[i], fs[i]));
    }
    f0.set(N, new volScalarField("f0.air", air_));


    // 1. Predictor: the implicit upwind equation of each present species,
    //    applied in flux form with the matrix's face fluxes

    const fv::gaussConvectionScheme<scalar> upwindConvection
    (
        mesh_,
        phi_,
        tmp<surfaceInterpolationScheme<scalar>>
        (
            new upwind<scalar>(mesh_, phi_)
        )
    );

    forAll(fs, i)
    {
        volScalarField& fi = fs[i];
        surfaceScalarField& alphaPhi = alphaPhis_[i];

        if (!present_[i])
        {
            alphaPhi = dimensionedScalar(alphaPhi.dimensions(), Zero);
            continue;
        }

        fvScalarMatrix fEqn
        (
            fvm::Sp(rDeltaT, fi)
          + upwindConvection.fvmDiv(phi_, fi)
         ==
            rDeltaT*f0[i]
        );

        fEqn.solve(controls_.semiImplicitSolver);

        alphaPhi = fEqn.flux();

        fi.primitiveFieldRef() =
            f0[i].primitiveField()
          - deltaT*fvc::surfaceIntegrate(alphaPhi)().primitiveField();
        fi.correctBoundaryConditions();
    }
    mixture_.correctDensity();


    // 2. Corrections: the high-order fluxes of theta times the latest
    //    solution plus (1 - theta) times the start, less the fluxes applied
    //    so far, limited against the latest solution (MULES::limitCorr:
    //    local extrema and the bounds; MULES::limitSum; the packing
    //    limiter) and applied; repeated nSpeciesCorr times, each from the
    //    corrected fields (interFoam's nAlphaCorr)

    const label nCells = mesh_.nCells();
    const scalarField fHi(nCells, fMax), fLo(nCells, Zero);
    const scalarField airHi(nCells, 1.0), airLo(nCells, 1 - fMax);

    advectLimited_ = packingLimiter::result();

    PtrList<volScalarField> fTheta(N + 1);
    UPtrList<const volScalarField> fRefs(N);

    for (label corr = 0; corr < controls_.nSpeciesCorr; ++corr)
    {
        correctAir();

        forAll(fs, i)
        {
            fTheta.set
            (
                i,
                new volScalarField
                (
                    "fTheta." + mixture_.names()[i],
                    theta*fs[i] + (1 - theta)*f0[i]
                )
            );
            fRefs.set(i, &fTheta[i]);
        }
        fTheta.set
        (
            N,
            new volScalarField("fTheta.air", theta*air_ + (1 - theta)*f0[N])
        );

        PtrList<surfaceScalarField> corrs(highOrderFluxes(fRefs, fTheta[N]));

        // Air carries phi less the species' fluxes
        surfaceScalarField airPhi(phi_);
        forAll(fs, i)
        {
            if (present_[i])
            {
                airPhi -= alphaPhis_[i];
            }
        }
        corrs[N] -= airPhi;

        forAll(fs, i)
        {
            if (!present_[i])
            {
                continue;
            }
            corrs[i] -= alphaPhis_[i];
            MULES::limitCorr
            (
                rDeltaT.value(), geometricOneField(), fs[i], phi_, corrs[i],
                zeroField(), zeroField(), fHi, fLo
            );
        }
        MULES::limitCorr
        (
            rDeltaT.value(), geometricOneField(), air_, phi_, corrs[N],
            zeroField(), zeroField(), airHi, airLo
        );

        MULES::limitSum(corrs);

        corrs.setSize(N);
        const packingLimiter::result r = limit(corrs, deltaT);
        advectLimited_.nLimited = max(advectLimited_.nLimited, r.nLimited);
        advectLimited_.strict = advectLimited_.strict || r.strict;

        applyFluxes(corrs, deltaT);
    }
}


Foam::tmp<Foam::fvScalarMatrix> Foam::granularSpeciesTransport::driftMatrix
(
    const surfaceScalarField& phiD,
    const volScalarField& fi
) const
{
    return fv::gaussConvectionScheme<scalar>
    (
        mesh_,
        phiD,
        tmp<surfaceInterpolationScheme<scalar>>
        (
            new upwind<scalar>(mesh_, phiD)
        )
    ).fvmDiv(phiD, fi);
}


Foam::tmp<Foam::surfaceScalarField> Foam::granularSpeciesTransport::driftFlux
(
    const surfaceScalarField& phiD,
    const volScalarField& fi
) const
{
    if (controls_.driftScheme)
    {
        return limitedCubicFlux(phiD, fi, word("div(phiDrift,f)"));
    }

    // as Gauss limitedCubic 1: the flux times its face values
    IStringStream scheme("limitedCubic 1");
    return
        phiD
       *surfaceInterpolationScheme<scalar>::New
        (
            mesh_, phiD, scheme
        )().interpolate(fi);
}



Foam::packingLimiter::result Foam::granularSpeciesTransport::semiImplicitDrift
(
    PtrList<surfaceScalarField>& F,
    const PtrList<surfaceScalarField>& phiDs,
    const PtrList<scalarField>& sources,
    const surfaceScalarField& bed,
    const scalar deltaT
)
{
    PtrList<volScalarField>& fs = mixture_.fs();
    const segregationFlux& seg = *segregation_;
    const dimensionedScalar rDeltaT("rDeltaT", inv(dimTime), 1.0/deltaT);
    const scalar theta = 1/(1 + controls_.crankNicolson);

    // The explicit part of each drifting species' flux (flux-form models),
    // its state before the stage, its latest iterate (the high-order
    // correction is evaluated on it), and the packing factor of its drift
    PtrList<surfaceScalarField> F0(fs.size());
    PtrList<volScalarField> fStars(fs.size());
    PtrList<volScalarField> fIters(fs.size());
    PtrList<surfaceScalarField> lambdas(fs.size());
    PtrList<surfaceScalarField> gammas(fs.size());

    // The fluxes of the species without a drift, as they came in: each
    // re-solve limits them again from these, not from the last limited ones
    PtrList<surfaceScalarField> Fother(fs.size());

    forAll(fs, i)
    {
        if (!phiDs.set(i))
        {
            Fother.set(i, new surfaceScalarField("phiSegOther", F[i]));
        }
        else
        {
            F0.set(i, new surfaceScalarField("phiSeg0", F[i]));
            fStars.set(i, new volScalarField("fStar", fs[i]));
            if (seg.D(i) > 0)
            {
                // Diffusion coefficient on the faces, from f* (the same in
                // every re-solve)
                gammas.set
                (
                    i,
                    new surfaceScalarField
                    (
                        "Dface",
                        dimensionedScalar("D", dimArea/dimTime, seg.D(i))
                       *fvc::interpolate(fs[i])*bed
                    )
                );
            }
            fIters.set(i, new volScalarField("fIter", fs[i]));
            lambdas.set
            (
                i,
                new surfaceScalarField
                (
                    IOobject("lambdaDrift", mesh_.time().timeName(), mesh_),
                    mesh_,
                    dimensionedScalar("one", dimless, 1)
                )
            );
        }
    }

    packingLimiter::result r;

    for (label corr = 0; ; ++corr)
    {
        PtrList<surfaceScalarField> Fraw(fs.size());

        forAll(fs, i)
        {
            if (!phiDs.set(i))
            {
                F[i] = Fother[i];
                continue;
            }

            volScalarField& fi = fs[i];
            const volScalarField& fStar = fStars[i];
            const surfaceScalarField phiD(lambdas[i]*phiDs[i]);

            // The high-order correction of the drift (deferred: from the
            // latest iterate), so that a steady state is that of the
            // explicit scheme whatever the step
            const surfaceScalarField phiCorr
            (
                driftFlux(phiD, theta*fIters[i] + (1 - theta)*fStar)
              - upwind<scalar>(mesh_, phiD).flux(fIters[i])
            );

            // Implicit upwind drift (and the diffusion) from f*
            tmp<fvScalarMatrix> tEqn(driftMatrix(phiD, fi));
            fvScalarMatrix& fEqn = tEqn.ref();

            fEqn += fvm::Sp(rDeltaT, fi);

            if (gammas.set(i))
            {
                fEqn -= fvm::laplacian(gammas[i], fi);
            }

            fEqn -= rDeltaT*fStar - fvc::div(F0[i] + phiCorr);

            if (sources.set(i))
            {
                fEqn.source() += sources[i]*mesh_.V();
            }

            fEqn.solve(controls_.semiImplicitSolver);

            F[i] = F0[i] + phiCorr + fEqn.flux();

            // Applied to f* in flux form (exact conservation)
            fIters[i] = fi;
            fi = fStar;

            Fraw.set(i, new surfaceScalarField(F[i]));
        }

        r = limit(F, deltaT);

        if (corr >= controls_.nDriftCorr)
        {
            break;
        }

        // Again from the new iterate (the correction converges), and where
        // the packing limiter cut a drift flux with the drift velocity
        // scaled alike, so that the packed front is found by the implicit
        // step rather than cut after it
        forAll(fs, i)
        {
            if (!phiDs.set(i))
            {
                continue;
            }

            surfaceScalarField& lambda = lambdas[i];
            const surfaceScalarField& Fl = F[i];
            const surfaceScalarField& Fr = Fraw[i];

            forAll(lambda, facei)
            {
                if (mag(Fr[facei]) > VSMALL)
                {
                    lambda[facei] *= min(max(Fl[facei]/Fr[facei], 0), 1);
                }
            }
        }
    }

    return r;
}

// ************************************************************************* //
