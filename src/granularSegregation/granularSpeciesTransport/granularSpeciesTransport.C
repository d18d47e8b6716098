/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "granularSpeciesTransport.H"
#include "segregationFlux.H"
#include "fvCFD.H"
#include "MULES.H"
#include "upwind.H"
#include "geometricOneField.H"
#include "zeroField.H"
#include "fvOptions.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(granularSpeciesTransport, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- Sum over faces of |flux| per cell, added to sumPhi
static void addMagSum(const surfaceScalarField& F, scalarField& sumPhi)
{
    const fvMesh& mesh = F.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();

    forAll(own, facei)
    {
        const scalar m = mag(F[facei]);
        sumPhi[own[facei]] += m;
        sumPhi[nei[facei]] += m;
    }

    forAll(mesh.boundary(), patchi)
    {
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        const fvsPatchScalarField& Fp = F.boundaryField()[patchi];

        forAll(fc, i)
        {
            sumPhi[fc[i]] += mag(Fp[i]);
        }
    }
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularSpeciesTransport::granularSpeciesTransport
(
    granularMixture& mixture,
    const surfaceScalarField& phi
)
:
    mixture_(mixture),
    mesh_(mixture.mesh()),
    phi_(phi),
    air_
    (
        IOobject
        (
            "f.air",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        1 - mixture.f()
    ),
    alphaPhis_(mixture.nSpecies()),
    rhoPhi_
    (
        IOobject
        (
            "rhoPhi",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        fvc::interpolate(mixture.rho())*phi
    ),
    sumPhiMax_(mesh_.nCells(), Zero),
    nAdvectLimited_(0),
    nDriftLimited_(0),
    subCycleWarned_(false),
    present_(mixture.nSpecies(), true)
{
    forAll(alphaPhis_, i)
    {
        alphaPhis_.set
        (
            i,
            new surfaceScalarField
            (
                IOobject
                (
                    "alphaPhi." + mixture.names()[i],
                    mesh_.time().timeName(),
                    mesh_,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE
                ),
                mesh_,
                dimensionedScalar(dimVolume/dimTime, Zero)
            )
        );
    }

    addMagSum(phi_, sumPhiMax_);

    // The diffusion step applies its matrix's face flux (fvMatrix::flux)
    forAll(mixture.fs(), i)
    {
        mesh_.setFluxRequired(mixture.fs()[i].name());
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::granularSpeciesTransport::correctAir()
{
    air_ = 1 - mixture_.f();
}


void Foam::granularSpeciesTransport::findPresent()
{
    const PtrList<volScalarField>& fs = mixture_.fs();
    fv::options& fvOptions = fv::options::New(mesh_);

    forAll(fs, i)
    {
        const volScalarField& fi = fs[i];
        bool present =
            gMax(mag(fi.primitiveField())()) > 0
         || fvOptions.appliesToField(fi.name());

        forAll(fi.boundaryField(), patchi)
        {
            const fvPatchScalarField& fp = fi.boundaryField()[patchi];
            if (fp.size() && max(mag(fp)) > 0)
            {
                present = true;
            }
        }

        present_[i] = returnReduce(present, orOp<bool>());
    }
}


Foam::tmp<Foam::scalarField>
Foam::granularSpeciesTransport::sourceRate(volScalarField& fi) const
{
    fv::options& fvOptions = fv::options::New(mesh_);

    if (!fvOptions.appliesToField(fi.name()))
    {
        return tmp<scalarField>();
    }

    // The options' matrix on the right-hand side of df/dt + ... = S:
    // S = (diag f - source)/V (fvOptions add no off-diagonal coefficients)
    tmp<fvScalarMatrix> tS(fvOptions(fi));
    const fvScalarMatrix& S = tS();

    tmp<scalarField> trate(new scalarField(-S.source()));
    if (S.hasDiag())
    {
        trate.ref() += S.diag()*fi.primitiveField();
    }
    trate.ref() /= mesh_.V();

    return trate;
}


void Foam::granularSpeciesTransport::applyFluxes
(
    const PtrList<surfaceScalarField>& F,
    const scalar deltaT
)
{
    PtrList<volScalarField>& fs = mixture_.fs();

    forAll(fs, i)
    {
        if (!present_[i])
        {
            continue;
        }
        volScalarField& fi = fs[i];
        fi.primitiveFieldRef() -=
            deltaT*fvc::surfaceIntegrate(F[i])().primitiveField();
        fi.correctBoundaryConditions();
        alphaPhis_[i] += F[i];
    }

    mixture_.correctDensity();
}


void Foam::granularSpeciesTransport::applySources
(
    const PtrList<scalarField>& sources,
    const scalar deltaT
)
{
    PtrList<volScalarField>& fs = mixture_.fs();
    bool any = false;

    forAll(fs, i)
    {
        if (sources.set(i))
        {
            fs[i].primitiveFieldRef() += deltaT*sources[i];
            fs[i].correctBoundaryConditions();
            any = true;
        }
    }

    if (any)
    {
        mixture_.correctDensity();
    }
}


void Foam::granularSpeciesTransport::advect(const scalar deltaT)
{
    const label N = mixture_.nSpecies();
    PtrList<volScalarField>& fs = mixture_.fs();
    const scalar fMax = mixture_.fMax();
    const scalar rDeltaT = 1.0/deltaT;

    const dictionary& controls = mesh_.solverDict(fs[0].name());
    const scalar cAlpha = controls.getOrDefault<scalar>("cAlpha", 0);
    const scalar fRef = controls.getOrDefault<scalar>("fCompression", fMax);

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

    const word fScheme("div(phi,f)");
    const word rScheme("div(phirb,f)");

    // High-resolution fluxes of the N species and air (last)
    PtrList<surfaceScalarField> corrs(N + 1);

    forAll(fs, i)
    {
        corrs.set
        (
            i,
            present_[i]
          ? new surfaceScalarField
            (
                "phiCorr." + mixture_.names()[i],
                fvc::flux(phi_, fs[i], fScheme)
            )
          : new surfaceScalarField
            (
                IOobject("phiCorr." + mixture_.names()[i], mesh_.time().timeName(), mesh_),
                mesh_,
                dimensionedScalar(phi_.dimensions(), Zero)
            )
        );
    }
    corrs.set
    (
        N,
        new surfaceScalarField("phiCorr.air", fvc::flux(phi_, air_, fScheme))
    );

    // Free-surface compression of the total solids (interFoam's cAlpha),
    // shared among the species in proportion to their fractions; air takes
    // the opposite flux
    if (cAlpha > 0)
    {
        const volScalarField& f = mixture_.f();
        const surfaceScalarField phic(cAlpha*mag(phi_/mesh_.magSf()));
        const volVectorField gradf(fvc::grad(f));
        const surfaceVectorField gradff(fvc::interpolate(gradf));
        const dimensionedScalar deltaN
        (
            "deltaN",
            1e-8/cbrt(average(mesh_.V()))
        );
        const surfaceScalarField nHatf
        (
            (gradff/(mag(gradff) + deltaN)) & mesh_.Sf()
        );
        const surfaceScalarField phir(phic*nHatf);

        // Void room of a face: the smaller of its two cells', so that no
        // compression flux enters or leaves a full cell (f >= fRef)
        const volScalarField voids(max(1 - f/fRef, scalar(0)));
        surfaceScalarField voidsf
        (
            "voidsf",
            fvc::interpolate(voids, "interpolate(voids)")
        );
        {
            const labelUList& own = mesh_.owner();
            const labelUList& nei = mesh_.neighbour();
            forAll(own, facei)
            {
                voidsf[facei] = min(voids[own[facei]], voids[nei[facei]]);
            }
            forAll(voidsf.boundaryField(), patchi)
            {
                const fvPatchScalarField& vp = voids.boundaryField()[patchi];
                if (vp.coupled())
                {
                    voidsf.boundaryFieldRef()[patchi] =
                        min(vp.patchInternalField(), vp.patchNeighbourField());
                }
            }
        }
        const surfaceScalarField phirVoids(phir*voidsf);

        forAll(fs, i)
        {
            if (!present_[i])
            {
                continue;
            }
            tmp<surfaceScalarField> tc(fvc::flux(phirVoids, fs[i], rScheme));
            corrs[i] += tc();
            corrs[N] -= tc;
        }
    }

    const label nCells = mesh_.nCells();
    const scalarField fHi(nCells, fMax), fLo(nCells, Zero);
    const scalarField airHi(nCells, 1.0), airLo(nCells, 1 - fMax);

    forAll(fs, i)
    {
        if (!present_[i])
        {
            continue;
        }
        MULES::limit
        (
            rDeltaT, geometricOneField(), fs[i], phi_, corrs[i],
            zeroField(), zeroField(), fHi, fLo, true
        );
    }
    MULES::limit
    (
        rDeltaT, geometricOneField(), air_, phi_, corrs[N],
        zeroField(), zeroField(), airHi, airLo, true
    );

    MULES::limitSum(corrs);

    // Upwind (bounded) update from the old time, then the limited
    // high-resolution corrections.  MULES bounds the corrections only
    // approximately (its limiter is iterated a fixed number of times and
    // limitSum rescales it afterwards); limitDrift then guarantees f_i >= 0
    // and f <= fMax exactly, reducing a correction only where needed.
    const upwind<scalar> upwindPhi(mesh_, phi_);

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

        fi.primitiveFieldRef() =
            fi.oldTime().primitiveField()
          - deltaT*fvc::surfaceIntegrate(alphaPhi)().primitiveField();
        fi.correctBoundaryConditions();
    }
    mixture_.correctDensity();

    if (debug)
    {
        Info<< "granularSpeciesTransport: max f after upwind "
            << gMax(mixture_.f().primitiveField()) << endl;
    }

    corrs.setSize(N);
    nAdvectLimited_ = limitDrift
    (
        mixture_,
        corrs,
        deltaT,
        controls.getOrDefault<label>("nDriftLimiterIter", 20),
        present_
    );

    applyFluxes(corrs, deltaT);

    if (debug)
    {
        Info<< "granularSpeciesTransport: max f after advection "
            << gMax(mixture_.f().primitiveField()) << endl;
    }
}


void Foam::granularSpeciesTransport::driftAndDiffuse(const scalar deltaT)
{
    const label N = mixture_.nSpecies();
    PtrList<volScalarField>& fs = mixture_.fs();
    segregationFlux& seg = mixture_.segregation();
    const dimensionedScalar rDeltaT("rDeltaT", inv(dimTime), 1.0/deltaT);

    // Volumetric sources (fvOptions, e.g. a manufactured solution's):
    // inside the implicit diffusion solve and added after the fluxes
    PtrList<scalarField> sources(N);
    forAll(fs, i)
    {
        tmp<scalarField> tS(sourceRate(fs[i]));
        if (tS.valid())
        {
            sources.set(i, tS.ptr());
        }
    }

    bool any = false;
    forAll(fs, i)
    {
        if (seg.hasDrift(i) || seg.D(i) > 0)
        {
            any = true;
        }
    }

    if (!any)
    {
        applySources(sources, deltaT);
        return;
    }

    seg.correct();

    const surfaceScalarField bed(mixture_.bedFaces());

    // Face values of the drift flux: upwind (first order, the default) or
    // the scheme div(phiDrift,f) if fvSchemes names one (e.g. a TVD
    // limiter: second order where the field is smooth); limitDrift keeps
    // either bounded
    const word driftSchemeName("div(phiDrift,f)");
    const bool driftScheme =
        mesh_.schemesDict().subDict("divSchemes").found(driftSchemeName);

    PtrList<surfaceScalarField> F(N);

    forAll(fs, i)
    {
        volScalarField& fi = fs[i];

        F.set
        (
            i,
            new surfaceScalarField
            (
                IOobject("phiSeg." + mixture_.names()[i], mesh_.time().timeName(), mesh_),
                mesh_,
                dimensionedScalar(dimVolume/dimTime, Zero)
            )
        );

        if (!present_[i])
        {
            continue;
        }

        if (seg.hasDrift(i))
        {
            const surfaceScalarField phiD(bed*seg.phiDrift(i));
            F[i] =
                driftScheme
              ? fvc::flux(phiD, fi, driftSchemeName)
              : upwind<scalar>(mesh_, phiD).flux(fi);
            addMagSum(phiD, sumPhiMax_);
        }

        const scalar D = seg.D(i);

        if (D > 0)
        {
            const volScalarField fStar("fStar", fi);

            const surfaceScalarField gamma
            (
                "Dface",
                dimensionedScalar("D", dimArea/dimTime, D)
               *fvc::interpolate(fi)*bed
            );

            fvScalarMatrix fEqn
            (
                fvm::Sp(rDeltaT, fi)
              - fvm::laplacian(gamma, fi)
             ==
                rDeltaT*fStar
              - fvc::div(F[i])
            );

            if (sources.set(i))
            {
                fEqn.source() += sources[i]*mesh_.V();
            }

            fEqn.solve();

            // The diffusive face flux of the solved matrix, including its
            // non-orthogonal correction: applying it to f* reproduces the
            // solution exactly (recomputing -gamma snGrad(f) would need
            // another gradient per species and differ by the correction's
            // lag on non-orthogonal faces).  fvm::Sp adds no face flux.
            F[i] += fEqn.flux();

            // Keep f* and apply the flux below: exact conservation
            fi = fStar;
        }
    }

    const label nIter =
        mesh_.solverDict(fs[0].name()).getOrDefault<label>
        (
            "nDriftLimiterIter", 20
        );

    nDriftLimited_ = limitDrift(mixture_, F, deltaT, nIter, present_);

    applyFluxes(F, deltaT);
    applySources(sources, deltaT);

    if (debug)
    {
        Info<< "granularSpeciesTransport: max f after drift "
            << gMax(mixture_.f().primitiveField()) << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::granularSpeciesTransport::limitDrift
(
    const granularMixture& mixture,
    PtrList<surfaceScalarField>& F,
    const scalar deltaT,
    const label nIter,
    const boolList& active
)
{
    const scalar fCap = mixture.fMax();
    const fvMesh& mesh = mixture.mesh();
    const label N = mixture.nSpecies();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& V = mesh.V();
    const scalarField& f = mixture.f().primitiveField();
    const label nCells = mesh.nCells();

    // Outflow limiter per species and cell: outflow <= content
    PtrList<volScalarField> lamOut(N);

    forAll(F, i)
    {
        if (!active[i])
        {
            continue;
        }
        lamOut.set
        (
            i,
            new volScalarField
            (
                IOobject("lamOut", mesh.time().timeName(), mesh),
                mesh,
                dimensionedScalar("one", dimless, 1.0),
                calculatedFvPatchScalarField::typeName
            )
        );

        scalarField out(nCells, Zero);
        const scalarField& Fi = F[i];

        forAll(own, facei)
        {
            if (Fi[facei] > 0)
            {
                out[own[facei]] += Fi[facei];
            }
            else
            {
                out[nei[facei]] -= Fi[facei];
            }
        }

        forAll(mesh.boundary(), patchi)
        {
            const labelUList& fc = mesh.boundary()[patchi].faceCells();
            const fvsPatchScalarField& Fp = F[i].boundaryField()[patchi];

            forAll(fc, j)
            {
                if (Fp[j] > 0)
                {
                    out[fc[j]] += Fp[j];
                }
            }
        }

        const scalarField& fi = mixture.fi(i).primitiveField();
        scalarField& lo = lamOut[i].primitiveFieldRef();

        forAll(lo, celli)
        {
            const scalar q = out[celli]*deltaT;
            const scalar content = max(fi[celli], scalar(0))*V[celli];
            lo[celli] = (q > content) ? content/q : 1.0;
        }

        lamOut[i].correctBoundaryConditions();
    }

    // Inflow limiter of solids per cell: f stays <= fMax
    volScalarField lamIn
    (
        IOobject("lamIn", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        calculatedFvPatchScalarField::typeName
    );
    scalarField& li = lamIn.primitiveFieldRef();

    // Face limiter of species i: donor's out-limiter, acceptor's in-limiter
    auto faceLambdas = [&](PtrList<scalarField>& lamI, PtrList<FieldField<Field, scalar>>& lamB)
    {
        forAll(F, i)
        {
            if (!active[i])
            {
                continue;
            }
            const scalarField& Fi = F[i];
            const scalarField& lo = lamOut[i].primitiveField();
            scalarField& lf = lamI[i];

            forAll(own, facei)
            {
                lf[facei] =
                    (Fi[facei] > 0)
                  ? min(lo[own[facei]], li[nei[facei]])
                  : min(lo[nei[facei]], li[own[facei]]);
            }

            forAll(mesh.boundary(), patchi)
            {
                const fvsPatchScalarField& Fp = F[i].boundaryField()[patchi];
                scalarField& lp = lamB[i][patchi];

                if (mesh.boundary()[patchi].coupled())
                {
                    const scalarField loP
                    (
                        lamOut[i].boundaryField()[patchi].patchInternalField()
                    );
                    const scalarField loN
                    (
                        lamOut[i].boundaryField()[patchi].patchNeighbourField()
                    );
                    const scalarField liP
                    (
                        lamIn.boundaryField()[patchi].patchInternalField()
                    );
                    const scalarField liN
                    (
                        lamIn.boundaryField()[patchi].patchNeighbourField()
                    );

                    forAll(lp, j)
                    {
                        lp[j] =
                            (Fp[j] > 0)
                          ? min(loP[j], liN[j])
                          : min(loN[j], liP[j]);
                    }
                }
                else
                {
                    const labelUList& fc =
                        mesh.boundary()[patchi].faceCells();

                    forAll(lp, j)
                    {
                        lp[j] = (Fp[j] > 0) ? lamOut[i][fc[j]] : 1.0;
                    }
                }
            }
        }
    };

    PtrList<scalarField> lamI(N);
    PtrList<FieldField<Field, scalar>> lamB(N);
    forAll(F, i)
    {
        if (!active[i])
        {
            continue;
        }
        lamI.set(i, new scalarField(own.size(), 1.0));
        lamB.set(i, new FieldField<Field, scalar>(mesh.boundary().size()));
        forAll(mesh.boundary(), patchi)
        {
            lamB[i].set
            (
                patchi,
                new scalarField(mesh.boundary()[patchi].size(), 1.0)
            );
        }
    }

    // Solids in- and outflow per cell [m3] with the face limiters; the
    // inflow either limited too or (raw) as the unlimited fluxes bring it
    auto balance =
        [&](scalarField& in, scalarField& out, const bool raw)
    {
        in = 0;
        out = 0;

        forAll(F, i)
        {
            if (!active[i])
            {
                continue;
            }
            const scalarField& Fi = F[i];
            const scalarField& lf = lamI[i];

            forAll(own, facei)
            {
                const scalar Ff = Fi[facei];
                const label o = own[facei];
                const label n = nei[facei];

                if (Ff > 0)
                {
                    out[o] += lf[facei]*Ff;
                    in[n] += (raw ? Ff : lf[facei]*Ff);
                }
                else
                {
                    out[n] -= lf[facei]*Ff;
                    in[o] -= (raw ? Ff : lf[facei]*Ff);
                }
            }

            forAll(mesh.boundary(), patchi)
            {
                const labelUList& fc = mesh.boundary()[patchi].faceCells();
                const fvsPatchScalarField& Fp = F[i].boundaryField()[patchi];
                const scalarField& lp = lamB[i][patchi];

                forAll(fc, j)
                {
                    if (Fp[j] > 0)
                    {
                        out[fc[j]] += lp[j]*Fp[j];
                    }
                    else
                    {
                        in[fc[j]] -= (raw ? Fp[j] : lp[j]*Fp[j]);
                    }
                }
            }
        }

        in *= deltaT;
        out *= deltaT;
    };

    scalarField in(nCells), out(nCells), inRaw(nCells), outDummy(nCells);
    const scalar tol = 1e-12;
    label nLimited = 0;
    bool converged = false;

    for (label iter = 0; iter <= nIter; ++iter)
    {
        faceLambdas(lamI, lamB);
        balance(in, out, false);

        label nViolated = 0;
        forAll(li, celli)
        {
            if
            (
                f[celli]*V[celli] + in[celli] - out[celli]
              > (max(fCap, f[celli]) + tol)*V[celli]
            )
            {
                ++nViolated;
            }
        }
        reduce(nViolated, sumOp<label>());

        if (nViolated == 0)
        {
            converged = true;
            break;
        }

        nLimited = max(nLimited, nViolated);

        if (iter == nIter)
        {
            break;
        }

        forAll(li, celli)
        {
            if
            (
                f[celli]*V[celli] + in[celli] - out[celli]
              > (max(fCap, f[celli]) + tol)*V[celli]
            )
            {
                // a cell already above the cap (by the continuity error of
                // phi in the upwind step) may not gain, but is not a
                // violation of this limiter
                const scalar room =
                    max((fCap - f[celli])*V[celli], scalar(0))
                  + out[celli];
                // Scale the limiter by room/(inflow with the current face
                // limiters): a face takes min(donor's, acceptor's), so the
                // inflow falls by at most this ratio and the limiter
                // compounds over the iterations until it acts below the
                // donors' (scaling on the donors' limited inflow instead
                // makes no progress once every donor is limited more than
                // the acceptor).  in > room here, so the ratio is < 1; cut
                // 1e-6 deeper than the exact ratio so that flow through a
                // packed cell (inflow = outflow) settles in a few
                // iterations instead of creeping towards the limit
                if (in[celli] > room)
                {
                    li[celli] = min
                    (
                        li[celli],
                        (1 - 1e-6)*li[celli]*room/in[celli]
                    );
                }
            }
        }
        lamIn.correctBoundaryConditions();
    }

    if (!converged)
    {
        // Strict pass: inflow limited to the room left, outflow not
        // counted.  The inflow limiter is scaled on the raw inflow: a face
        // takes min(donor's limiter, acceptor's), so with the donors'
        // limited inflow as the reference a cell whose donors are limited
        // below its own limiter would still take in more than its room
        // (a 3D hopper mapped onto a finer mesh packed to fMax + 0.048 so)
        balance(inRaw, outDummy, true);

        forAll(li, celli)
        {
            const scalar room =
                max((fCap - f[celli])*V[celli], scalar(0));
            if (inRaw[celli] > room)
            {
                li[celli] = min(li[celli], room/inRaw[celli]);
            }
        }
        lamIn.correctBoundaryConditions();
        faceLambdas(lamI, lamB);

        if (debug)
        {
            Info<< "limitDrift: not converged in " << nIter
                << " iterations; strict limiting applied" << endl;
        }
        nLimited = -nLimited - 1;
    }

    if (debug)
    {
        faceLambdas(lamI, lamB);
        balance(in, out, false);
        scalar worst = -GREAT;
        forAll(li, celli)
        {
            worst = max(worst, f[celli] + (in[celli] - out[celli])/V[celli] - fCap);
        }
        Info<< "limitDrift: converged " << converged << ", max(f_new - cap) "
            << worst << endl;
    }

    forAll(F, i)
    {
        if (!active[i])
        {
            continue;
        }
        F[i].primitiveFieldRef() *= lamI[i];

        forAll(mesh.boundary(), patchi)
        {
            F[i].boundaryFieldRef()[patchi] *= lamB[i][patchi];
        }
    }

    return nLimited;
}


Foam::label Foam::granularSpeciesTransport::nSubCycles
(
    const scalar deltaT,
    const scalarField& sumPhi
) const
{
    const dictionary& controls = mesh_.solverDict(mixture_.fi(0).name());
    const scalar maxSubCo = controls.getOrDefault<scalar>("maxSubCycleCo", 1);

    if (!(maxSubCo > 0))
    {
        FatalIOErrorInFunction(controls)
            << "Keyword 'maxSubCycleCo' in " << controls.name()
            << " must be > 0, found " << maxSubCo << nl
            << exit(FatalIOError);
    }

    // Courant number of the bulk flux and of the last step's drift
    scalar Co = 0;
    forAll(sumPhi, celli)
    {
        Co = max(Co, max(sumPhi[celli], sumPhiMax_[celli])/mesh_.V()[celli]);
    }
    Co = 0.5*returnReduce(Co, maxOp<scalar>())*deltaT;

    return max(label(1), label(std::ceil(Co/maxSubCo - 1e-12)));
}


void Foam::granularSpeciesTransport::solve()
{
    const scalar deltaT = mesh_.time().deltaTValue();
    // Sum of |phi| per cell: phi is fixed during the species stage
    scalarField sumPhi(mesh_.nCells(), Zero);
    addMagSum(phi_, sumPhi);

    const label nSub = nSubCycles(deltaT, sumPhi);

    sumPhiMax_ = sumPhi;

    if (nSub == 1)
    {
        advect(deltaT);
        driftAndDiffuse(deltaT);
    }
    else
    {
        // Explicit transport is bounded for Courant numbers up to 1 only:
        // sub-cycle, and say so
        if (!subCycleWarned_)
        {
            WarningInFunction
                << "Species Courant number above maxSubCycleCo at time "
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
            // per sub-step: the flux magnitudes of this sub-step only (the
            // last one is kept for the Courant number of the next step)
            if (k > 0)
            {
                sumPhiMax_ = sumPhi;
            }

            advect(dtSub);
            driftAndDiffuse(dtSub);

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

    // Bulk mass flux consistent with the applied species fluxes: air carries
    // the rest of phi
    rhoPhi_ = phi_*mixture_.rhoAir();

    forAll(alphaPhis_, i)
    {
        rhoPhi_ += alphaPhis_[i]*(mixture_.rhoSpecies(i) - mixture_.rhoAir());
    }

    // limitDrift returns -(n+1) when its strict fallback acted
    for (const label n : {nAdvectLimited_, nDriftLimited_})
    {
        if (n > 0)
        {
            Info<< "Packing limiter active in " << n << " cells" << endl;
        }
        else if (n < 0)
        {
            Info<< "Packing limiter active in " << -n - 1 << " cells"
                << " (strict fallback)" << endl;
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


Foam::scalar Foam::granularSpeciesTransport::CourantNumber() const
{
    const scalar deltaT = mesh_.time().deltaTValue();

    scalar Co = 0;
    forAll(sumPhiMax_, celli)
    {
        Co = max(Co, sumPhiMax_[celli]/mesh_.V()[celli]);
    }

    return 0.5*returnReduce(Co, maxOp<scalar>())*deltaT;
}


// ************************************************************************* //
