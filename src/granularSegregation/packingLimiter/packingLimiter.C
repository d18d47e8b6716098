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

#include "packingLimiter.H"
#include "scratchIOobject.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace packingLimiter
{

//- A face's limiter: the smaller of its donor's outflow limiter and its
//- acceptor's inflow limiter (the owner o donates a positive flux Ff)
static inline scalar faceLimiter
(
    const scalar Ff,
    const scalarField& lo,
    const scalarField& li,
    const label o,
    const label n
)
{
    return (Ff > 0) ? min(lo[o], li[n]) : min(lo[n], li[o]);
}


//- A boundary face's limited flux lp*Fp added to its cell's outflow (Fp
//- out of the cell) or inflow
static inline void addPatchFlux
(
    const scalar Fp,
    const scalar lp,
    scalar& in,
    scalar& out
)
{
    if (Fp > 0)
    {
        out += lp*Fp;
    }
    else
    {
        in -= lp*Fp;
    }
}


//- One patch's face limiters of a species: on a coupled patch the smaller
//- of the donor's outflow and the acceptor's inflow limiter from both
//- sides, elsewhere the owner's outflow limiter for an outflow (1 for an
//- inflow)
static void patchLimiters
(
    const fvsPatchScalarField& Fp,
    const volScalarField& lamOut,
    const volScalarField& lamIn,
    const label patchi,
    scalarField& lp
)
{
    const fvPatch& p = lamIn.mesh().boundary()[patchi];

    if (p.coupled())
    {
        const fvPatchScalarField& loB = lamOut.boundaryField()[patchi];
        const fvPatchScalarField& liB = lamIn.boundaryField()[patchi];
        const scalarField loP(loB.patchInternalField());
        const scalarField loN(loB.patchNeighbourField());
        const scalarField liP(liB.patchInternalField());
        const scalarField liN(liB.patchNeighbourField());

        forAll(lp, j)
        {
            lp[j] = (Fp[j] > 0) ? min(loP[j], liN[j]) : min(loN[j], liP[j]);
        }
    }
    else
    {
        const labelUList& fc = p.faceCells();
        const scalarField& lo = lamOut.primitiveField();

        forAll(lp, j)
        {
            lp[j] = (Fp[j] > 0) ? lo[fc[j]] : 1.0;
        }
    }
}


//- Face limiters per species on the internal faces (lamI) and the patch
//- faces (lamB): the donor's outflow limiter, the acceptor's inflow limiter
static void faceLimiters
(
    const PtrList<surfaceScalarField>& F,
    const boolList& active,
    const PtrList<volScalarField>& lamOut,
    const volScalarField& lamIn,
    PtrList<scalarField>& lamI,
    PtrList<FieldField<Field, scalar>>& lamB
)
{
    const fvMesh& mesh = lamIn.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& li = lamIn.primitiveField();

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
            lf[facei] = faceLimiter(Fi[facei], lo, li, own[facei], nei[facei]);
        }

        forAll(mesh.boundary(), patchi)
        {
            patchLimiters
            (
                F[i].boundaryField()[patchi], lamOut[i], lamIn, patchi,
                lamB[i][patchi]
            );
        }
    }
}


//- The face limiters (as faceLimiters) and the solids in- and outflow per
//- cell over deltaT [m3] with them, in one pass over the faces of each
//- species (one face loop instead of two, and no re-reading of the face
//- limiters; bench/optimisations.md)
static void limitAndBalance
(
    const PtrList<surfaceScalarField>& F,
    const boolList& active,
    const PtrList<volScalarField>& lamOut,
    const volScalarField& lamIn,
    const scalar deltaT,
    PtrList<scalarField>& lamI,
    PtrList<FieldField<Field, scalar>>& lamB,
    scalarField& in,
    scalarField& out
)
{
    const fvMesh& mesh = lamIn.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& li = lamIn.primitiveField();

    in = 0;
    out = 0;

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
            const scalar Ff = Fi[facei];
            const label o = own[facei];
            const label n = nei[facei];

            const scalar l = faceLimiter(Ff, lo, li, o, n);
            lf[facei] = l;

            if (Ff > 0)
            {
                out[o] += l*Ff;
                in[n] += l*Ff;
            }
            else
            {
                out[n] -= l*Ff;
                in[o] -= l*Ff;
            }
        }

        forAll(mesh.boundary(), patchi)
        {
            const fvsPatchScalarField& Fp = F[i].boundaryField()[patchi];
            const labelUList& fc = mesh.boundary()[patchi].faceCells();
            scalarField& lp = lamB[i][patchi];

            patchLimiters(Fp, lamOut[i], lamIn, patchi, lp);

            forAll(fc, j)
            {
                addPatchFlux(Fp[j], lp[j], in[fc[j]], out[fc[j]]);
            }
        }
    }

    in *= deltaT;
    out *= deltaT;
}


//- The face limiters and the solids in- and outflow over deltaT of the
//- given cells only (limitAndBalance's sums for these cells, bit for bit:
//- each cell's faces are visited species by species in ascending face
//- order, the order of limitAndBalance's face loop, so every sum adds the
//- same terms in the same order).  The coupled patches' face limiters are
//- evaluated anew (the neighbours' inflow limiters may have changed);
//- the other patches' are those of the first pass (they do not depend on
//- the inflow limiter)
static void rebalance
(
    const PtrList<surfaceScalarField>& F,
    const boolList& active,
    const PtrList<volScalarField>& lamOut,
    const volScalarField& lamIn,
    const scalar deltaT,
    const labelUList& cells,
    PtrList<scalarField>& lamI,
    PtrList<FieldField<Field, scalar>>& lamB,
    scalarField& in,
    scalarField& out
)
{
    const fvMesh& mesh = lamIn.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const label nInternal = mesh.nInternalFaces();
    const labelList& patchID = mesh.boundaryMesh().patchID();
    const cellList& cellFaces = mesh.cells();
    const scalarField& li = lamIn.primitiveField();

    forAll(F, i)
    {
        if (!active[i])
        {
            continue;
        }
        forAll(mesh.boundary(), patchi)
        {
            if (mesh.boundary()[patchi].coupled())
            {
                patchLimiters
                (
                    F[i].boundaryField()[patchi], lamOut[i], lamIn, patchi,
                    lamB[i][patchi]
                );
            }
        }
    }

    DynamicList<label> faces(32);

    for (const label celli : cells)
    {
        faces = cellFaces[celli];
        std::sort(faces.begin(), faces.end());

        scalar inC = 0;
        scalar outC = 0;

        forAll(F, i)
        {
            if (!active[i])
            {
                continue;
            }
            const scalarField& Fi = F[i];
            const scalarField& lo = lamOut[i].primitiveField();
            scalarField& lf = lamI[i];

            for (const label facei : faces)
            {
                if (facei < nInternal)
                {
                    const scalar Ff = Fi[facei];
                    const label o = own[facei];
                    const label n = nei[facei];
                    const scalar l = faceLimiter(Ff, lo, li, o, n);
                    lf[facei] = l;

                    // l*|Ff| is -(l*Ff) for Ff <= 0 exactly: the same
                    // sums as limitAndBalance's -= l*Ff
                    const scalar q = l*mag(Ff);
                    if (((Ff > 0) ? o : n) == celli)
                    {
                        outC += q;
                    }
                    else
                    {
                        inC += q;
                    }
                }
                else
                {
                    const label patchi = patchID[facei - nInternal];
                    const fvPatch& p = mesh.boundary()[patchi];

                    // An empty patch has no fv faces
                    if (p.size())
                    {
                        const label j = facei - p.start();
                        addPatchFlux
                        (
                            F[i].boundaryField()[patchi][j],
                            lamB[i][patchi][j],
                            inC,
                            outC
                        );
                    }
                }
            }
        }

        in[celli] = inC*deltaT;
        out[celli] = outC*deltaT;
    }
}


//- Solids in- and outflow per cell over deltaT [m3] of the unlimited
//- fluxes (the face limiters all 1: bitwise the same sums as
//- limitAndBalance's then, 1*F being F)
static void rawBalance
(
    const PtrList<surfaceScalarField>& F,
    const boolList& active,
    const scalar deltaT,
    scalarField& in,
    scalarField& out
)
{
    const fvMesh& mesh = F[0].mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();

    in = 0;
    out = 0;

    forAll(F, i)
    {
        if (!active[i])
        {
            continue;
        }
        const scalarField& Fi = F[i];

        forAll(own, facei)
        {
            const scalar Ff = Fi[facei];

            if (Ff > 0)
            {
                out[own[facei]] += Ff;
                in[nei[facei]] += Ff;
            }
            else
            {
                out[nei[facei]] -= Ff;
                in[own[facei]] -= Ff;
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
                else
                {
                    in[fc[j]] -= Fp[j];
                }
            }
        }
    }

    in *= deltaT;
    out *= deltaT;
}


//- Would the cell's solids exceed the cap (or its current value, if it is
//- already above the cap) with this in- and outflow?
static inline bool overCap
(
    const scalar f,
    const scalar V,
    const scalar in,
    const scalar out,
    const scalar fCap,
    const scalar tol
)
{
    return f*V + in - out > (max(fCap, f) + tol)*V;
}


//- The outflow limiter (outflowLimiter); its boundary values evaluated only
//- if asked (limit reads them on coupled patches only, and evaluates them
//- only if the mesh has any)
static tmp<volScalarField> outflowLimiterField
(
    const volScalarField& fi,
    const surfaceScalarField& Fi,
    const scalar deltaT,
    const bool evaluate
)
{
    const fvMesh& mesh = fi.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& V = mesh.V();

    tmp<volScalarField> tlamOut
    (
        new volScalarField
        (
            scratchIOobject("lamOut", mesh),
            mesh,
            dimensionedScalar("one", dimless, 1.0),
            calculatedFvPatchScalarField::typeName
        )
    );
    volScalarField& lamOut = tlamOut.ref();

    scalarField out(mesh.nCells(), Zero);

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
        const fvsPatchScalarField& Fp = Fi.boundaryField()[patchi];

        forAll(fc, j)
        {
            if (Fp[j] > 0)
            {
                out[fc[j]] += Fp[j];
            }
        }
    }

    const scalarField& fI = fi.primitiveField();
    scalarField& lo = lamOut.primitiveFieldRef();

    forAll(lo, celli)
    {
        const scalar q = out[celli]*deltaT;
        const scalar content = max(fI[celli], scalar(0))*V[celli];
        lo[celli] = (q > content) ? content/q : 1.0;
    }

    if (evaluate)
    {
        lamOut.correctBoundaryConditions();
    }

    return tlamOut;
}


//- Has the mesh (on any rank) a coupled patch?  The limiter reads its
//- fields' boundary values there only
static bool anyCoupled(const fvMesh& mesh)
{
    bool coupled = false;
    forAll(mesh.boundary(), patchi)
    {
        if (mesh.boundary()[patchi].coupled())
        {
            coupled = true;
        }
    }
    reduce(coupled, orOp<bool>());
    return coupled;
}

} // End namespace packingLimiter
} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::packingLimiter::control::control()
:
    nIter(20),
    tolerance(1e-12),
    activeSet(true)
{}


Foam::packingLimiter::control::control(const dictionary& dict)
:
    nIter(dict.getOrDefault<label>("nDriftLimiterIter", 20)),
    tolerance(1e-12),
    activeSet(true)
{
    if (nIter < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'nDriftLimiterIter' in " << dict.name()
            << " must be >= 0, found " << nIter << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::packingLimiter::outflowLimiter
(
    const volScalarField& fi,
    const surfaceScalarField& Fi,
    const scalar deltaT
)
{
    return outflowLimiterField(fi, Fi, deltaT, true);
}


Foam::packingLimiter::result Foam::packingLimiter::limit
(
    const PtrList<volScalarField>& fs,
    const volScalarField& fField,
    const scalar fMax,
    PtrList<surfaceScalarField>& F,
    const scalar deltaT,
    const boolList& active,
    const control& ctrl
)
{
    const fvMesh& mesh = fField.mesh();
    const label N = F.size();
    const label nCells = mesh.nCells();
    const scalarField& V = mesh.V();
    const scalarField& f = fField.primitiveField();
    const scalar tol = ctrl.tolerance;

    // Boundary values are read on coupled patches only: evaluated if any
    const bool coupled = anyCoupled(mesh);

    // Outflow limiters per species and cell: outflow <= content
    PtrList<volScalarField> lamOut(N);
    forAll(F, i)
    {
        if (active[i])
        {
            lamOut.set
            (
                i,
                outflowLimiterField(fs[i], F[i], deltaT, coupled).ptr()
            );
        }
    }

    // No species' outflow limited (on any rank): the first iteration's
    // face limiters are then all 1, its in- and outflow those of the raw
    // fluxes, and if no cell goes over the cap the fluxes are left as they
    // are (the same bits as multiplying them by 1)
    {
        bool outflowLimited = false;
        forAll(lamOut, i)
        {
            if (!lamOut.set(i))
            {
                continue;
            }
            const scalarField& lo = lamOut[i].primitiveField();
            forAll(lo, celli)
            {
                if (lo[celli] < 1)
                {
                    outflowLimited = true;
                    break;
                }
            }
        }
        reduce(outflowLimited, orOp<bool>());

        if (!outflowLimited)
        {
            scalarField in(nCells), out(nCells);
            rawBalance(F, active, deltaT, in, out);

            label nViolated = 0;
            forAll(in, celli)
            {
                if
                (
                    overCap(f[celli], V[celli], in[celli], out[celli], fMax, tol)
                )
                {
                    ++nViolated;
                }
            }
            reduce(nViolated, sumOp<label>());

            if (nViolated == 0)
            {
                return result();
            }
        }
    }

    // Inflow limiter of solids per cell: f stays <= fMax
    volScalarField lamIn
    (
        scratchIOobject("lamIn", mesh),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        calculatedFvPatchScalarField::typeName
    );
    scalarField& li = lamIn.primitiveFieldRef();

    // Face limiters per species
    PtrList<scalarField> lamI(N);
    PtrList<FieldField<Field, scalar>> lamB(N);
    forAll(F, i)
    {
        if (!active[i])
        {
            continue;
        }
        lamI.set(i, new scalarField(mesh.nInternalFaces(), 1.0));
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

    scalarField in(nCells), out(nCells);
    result res;
    bool converged = false;

    // The cells over the cap, and (active set) the cells whose balance is
    // computed anew in the next iteration: those whose inflow limiter
    // changed, their face neighbours and the cells of coupled patches.
    // The other cells keep their face limiters and balance, and so
    // whether they are over the cap
    DynamicList<label> violated;
    DynamicList<label> changed;
    DynamicList<label> dirty;
    labelList stamp(ctrl.activeSet ? nCells : 0, -1);

    labelList coupledCells;
    if (ctrl.activeSet && coupled)
    {
        DynamicList<label> cc;
        forAll(mesh.boundary(), patchi)
        {
            if (mesh.boundary()[patchi].coupled())
            {
                cc.append(mesh.boundary()[patchi].faceCells());
            }
        }
        coupledCells.transfer(cc);
    }

    for (label iter = 0; iter <= ctrl.nIter; ++iter)
    {
        if (iter == 0 || !ctrl.activeSet)
        {
            limitAndBalance
            (
                F, active, lamOut, lamIn, deltaT, lamI, lamB, in, out
            );

            violated.clear();
            forAll(li, celli)
            {
                if
                (
                    overCap(f[celli], V[celli], in[celli], out[celli], fMax, tol)
                )
                {
                    violated.append(celli);
                }
            }
        }
        else
        {
            rebalance
            (
                F, active, lamOut, lamIn, deltaT, dirty, lamI, lamB, in, out
            );

            // Still over the cap: the cells not balanced anew as they were,
            // the others as their new balance says
            label n = 0;
            forAll(violated, k)
            {
                if (stamp[violated[k]] != iter)
                {
                    violated[n++] = violated[k];
                }
            }
            violated.resize(n);
            for (const label celli : dirty)
            {
                if
                (
                    overCap(f[celli], V[celli], in[celli], out[celli], fMax, tol)
                )
                {
                    violated.append(celli);
                }
            }
        }

        const label nViolated = returnReduce(violated.size(), sumOp<label>());

        if (nViolated == 0)
        {
            converged = true;
            break;
        }

        res.nLimited = max(res.nLimited, nViolated);

        if (iter == ctrl.nIter)
        {
            break;
        }

        changed.clear();
        for (const label celli : violated)
        {
            // A cell already above the cap (by the continuity error of
            // phi in the upwind step) may not gain, but is not a
            // violation of this limiter
            const scalar room =
                max((fMax - f[celli])*V[celli], scalar(0))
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
                const scalar l = min
                (
                    li[celli],
                    (1 - 1e-6)*li[celli]*room/in[celli]
                );
                if (l != li[celli])
                {
                    li[celli] = l;
                    changed.append(celli);
                }
            }
        }
        if (coupled)
        {
            lamIn.correctBoundaryConditions();
        }

        if (ctrl.activeSet)
        {
            // Balanced anew in the next iteration (stamped with it)
            const label next = iter + 1;
            dirty.clear();
            const auto add = [&](const label celli)
            {
                if (stamp[celli] != next)
                {
                    stamp[celli] = next;
                    dirty.append(celli);
                }
            };
            const labelUList& own = mesh.owner();
            const labelUList& nei = mesh.neighbour();
            const label nInternal = mesh.nInternalFaces();
            const cellList& cellFaces = mesh.cells();

            for (const label celli : changed)
            {
                add(celli);
                for (const label facei : cellFaces[celli])
                {
                    if (facei < nInternal)
                    {
                        add(own[facei] == celli ? nei[facei] : own[facei]);
                    }
                }
            }
            for (const label celli : coupledCells)
            {
                add(celli);
            }
        }
    }

    if (!converged)
    {
        // Strict pass: inflow limited to the room left, outflow not
        // counted.  The inflow limiter is scaled on the raw inflow: a face
        // takes min(donor's limiter, acceptor's), so with the donors'
        // limited inflow as the reference a cell whose donors are limited
        // below its own limiter would still take in more than its room
        // (a 3D hopper mapped onto a finer mesh packed to fMax + 0.048 so)
        rawBalance(F, active, deltaT, in, out);

        forAll(li, celli)
        {
            const scalar room = max((fMax - f[celli])*V[celli], scalar(0));
            if (in[celli] > room)
            {
                li[celli] = min(li[celli], room/in[celli]);
            }
        }
        if (coupled)
        {
            lamIn.correctBoundaryConditions();
        }
        faceLimiters(F, active, lamOut, lamIn, lamI, lamB);

        res.strict = true;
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

    return res;
}


// ************************************************************************* //
