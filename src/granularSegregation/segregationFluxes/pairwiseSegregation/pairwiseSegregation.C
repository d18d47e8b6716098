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

#include "pairwiseSegregation.H"
#include "granularMixture.H"
#include "inputChecks.H"
#include "gravityMeshObject.H"
#include "surfaceInterpolationScheme.H"
#include "IStringStream.H"
#include "fvc.H"
#include "limitedFaceValues.H"
#include "NVDTVD.H"
#include "vanLeer.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationFluxes
{
    defineTypeNameAndDebug(pairwiseSegregation, 0);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::segregationFluxes::pairwiseSegregation::pairwiseSegregation
(
    const word& type,
    const dictionary& dict,
    const granularMixture& mixture,
    const scalar gammaDotMinDefault
)
:
    segregationFlux(type, dict, mixture, false),
    S_(mixture.nSpecies(), Zero),
    SDims_(dimless),
    kappa_(0),
    gammaDotMin_
    (
        readCoeff("gammaDotMin", inv(dimTime), gammaDotMinDefault, 1e6, false)
    ),
    UName_(coeffs_.getOrDefault<word>("U", "U")),
    scheme_(coeffs_.getOrDefault<word>("scheme", "vanLeer")),
    gHat_(Zero)
{
    // The face-share scheme: any flux-direction scheme of OpenFOAM's
    // (upwind, vanLeer, MUSCL, limitedLinear 1, ...), checked before any step
    typedef surfaceInterpolationScheme<scalar> schemeType;
    {
        IStringStream is(scheme_);
        const word name(is);
        if (!schemeType::MeshFluxConstructorTablePtr_->found(name))
        {
            FatalIOErrorInFunction(coeffs_)
                << "Keyword 'scheme' in " << coeffs_.name() << ": unknown"
                << " interpolation scheme '" << name << "'; valid schemes: "
                << schemeType::MeshFluxConstructorTablePtr_->sortedToc()
                << nl << exit(FatalIOError);
        }
    }

    const meshObjects::gravity& g =
        meshObjects::gravity::New(mixture.mesh().time());

    if (mag(g.value()) < VSMALL)
    {
        FatalIOErrorInFunction(coeffs_)
            << "The " << type << " segregation acts along gravity, but g"
            << " (constant/g) is zero" << nl << exit(FatalIOError);
    }
    gHat_ = g.value()/mag(g.value());
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

const Foam::surfaceScalarField&
Foam::segregationFluxes::pairwiseSegregation::rate() const
{
    if (!rate_.valid())
    {
        FatalErrorInFunction
            << type() << ": fluxes asked for before correct()"
            << abort(FatalError);
    }

    return rate_();
}


const Foam::surfaceScalarField&
Foam::segregationFluxes::pairwiseSegregation::upFaces() const
{
    // -(g^ . S_f) and its negative, made once while the mesh is unchanged
    const fvMesh& mesh = mixture_.mesh();
    if (!up_.valid() || mesh.changing())
    {
        up_.reset(new surfaceScalarField("up", -(gHat_ & mesh.Sf())));
        down_.reset(new surfaceScalarField("down", -up_()));
    }

    return up_();
}


Foam::scalar Foam::segregationFluxes::pairwiseSegregation::Smax() const
{
    scalar s = 0;
    for (label a = 0; a < S_.m(); ++a)
    {
        for (label b = 0; b < S_.n(); ++b)
        {
            s = max(s, S_(a, b));
        }
    }

    return s;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::segregationFluxes::pairwiseSegregation::correct()
{
    rate_.reset(calcRate().ptr());
}


bool Foam::segregationFluxes::pairwiseSegregation::hasFluxes() const
{
    for (label a = 0; a < S_.m(); ++a)
    {
        for (label b = 0; b < S_.n(); ++b)
        {
            if (S_(a, b) != 0)
            {
                return true;
            }
        }
    }

    return false;
}


void Foam::segregationFluxes::pairwiseSegregation::addFluxes
(
    PtrList<surfaceScalarField>& F
) const
{
    const fvMesh& mesh = mixture_.mesh();
    const label N = mixture_.nSpecies();

    // Face area along -g: > 0 where the neighbour is above the owner, and
    // its negative: the flux direction of the shares from above
    const surfaceScalarField& up = upFaces();
    const surfaceScalarField& down = down_();

    const surfaceScalarField& r = rate();
    const tmp<surfaceScalarField> tfs(faceSolids());
    const surfaceScalarField& fs = tfs();

    const PtrList<volScalarField>& c = shares();

    // Each share from below (the rising species' upwind side) and from
    // above (the sinking species'), reconstructed with the scheme
    IStringStream isBelow(scheme_);
    IStringStream isAbove(scheme_);
    tmp<surfaceInterpolationScheme<scalar>> fromBelow
    (
        surfaceInterpolationScheme<scalar>::New(mesh, up, isBelow)
    );
    tmp<surfaceInterpolationScheme<scalar>> fromAbove
    (
        surfaceInterpolationScheme<scalar>::New(mesh, down, isAbove)
    );

    // Only the face shares that a pair uses: the rising species' from
    // below, the sinking species' from above (a binary needs two of the
    // four; each costs a gradient and a limiter)
    PtrList<surfaceScalarField> cBelow(N);
    PtrList<surfaceScalarField> cAbove(N);

    // A scheme other than upwind reconstructs with the cell gradient
    const bool needGrad = (word(IStringStream(scheme_)()) != "upwind");

    // vanLeer (the default): the face values in one face loop, bitwise
    // those of the scheme's interpolate (limitedFaceValues)
    const bool fusedVanLeer = (scheme_ == "vanLeer");
    IStringStream noCoeffs("");
    const vanLeerLimiter<NVDTVD> vanLeer(noCoeffs);
    // The fused loops take the share's gradient from shareGrad (the
    // cached field that the scheme's fvc::grad returns, without the
    // cache's lookup)
    auto below = [&](const volScalarField& ci)
    {
        return fusedVanLeer
          ? limitedFaceValues(up, ci, vanLeer, shareGrad(ci)())
          : fromBelow().interpolate(ci);
    };
    auto above = [&](const volScalarField& ci)
    {
        return fusedVanLeer
          ? limitedFaceValues(down, ci, vanLeer, shareGrad(ci)())
          : fromAbove().interpolate(ci);
    };

    for (label a = 0; a < N; ++a)
    {
        for (label b = 0; b < N; ++b)
        {
            if (S_(a, b) <= 0)
            {
                continue;
            }

            if (!cBelow.set(a))
            {
                // The share's gradient (cached), for the scheme's limiter
                // (the fused loops get it themselves)
                if (needGrad && !fusedVanLeer)
                {
                    shareGrad(c[a]);
                }
                cBelow.set(a, below(c[a]).ptr());
            }
            if (!cAbove.set(b))
            {
                if (needGrad && !fusedVanLeer)
                {
                    shareGrad(c[b]);
                }
                cAbove.set(b, above(c[b]).ptr());
            }

            // Face fluxes are oriented (they change sign with S_f)
            F[a].setOriented();
            F[b].setOriented();

            // G = S_ab r min(f_P, f_N) (-g^ . S_f) c_a c_b [1 - kappa c_b
            // / (c_a + c_b)], added to a and taken from b: one pass over
            // the faces, the same operations in the same order as the
            // field expression (bitwise the same fluxes, no temporaries)
            const scalar Sab = S_(a, b);
            const scalar kappa = kappa_;
            auto pairFlux = [Sab, kappa]
            (
                const scalar upf,
                const scalar rf,
                const scalar fsf,
                const scalar cb,
                const scalar ca,
                scalar& Fa,
                scalar& Fb
            )
            {
                scalar G = ((Sab*((rf*fsf)*upf))*cb)*ca;
                if (kappa > 0)
                {
                    G *= 1 - (kappa*ca)/max(cb + ca, VSMALL);
                }
                Fa += G;
                Fb -= G;
            };

            {
                const scalarField& upI = up.primitiveField();
                const scalarField& rI = r.primitiveField();
                const scalarField& fsI = fs.primitiveField();
                const scalarField& cbI = cBelow[a].primitiveField();
                const scalarField& caI = cAbove[b].primitiveField();
                scalarField& FaI = F[a].primitiveFieldRef();
                scalarField& FbI = F[b].primitiveFieldRef();
                forAll(FaI, facei)
                {
                    pairFlux
                    (
                        upI[facei], rI[facei], fsI[facei], cbI[facei],
                        caI[facei], FaI[facei], FbI[facei]
                    );
                }
            }

            surfaceScalarField::Boundary& FaB = F[a].boundaryFieldRef();
            surfaceScalarField::Boundary& FbB = F[b].boundaryFieldRef();
            forAll(FaB, patchi)
            {
                const scalarField& upP = up.boundaryField()[patchi];
                const scalarField& rP = r.boundaryField()[patchi];
                const scalarField& fsP = fs.boundaryField()[patchi];
                const scalarField& cbP = cBelow[a].boundaryField()[patchi];
                const scalarField& caP = cAbove[b].boundaryField()[patchi];
                scalarField& FaP = FaB[patchi];
                scalarField& FbP = FbB[patchi];
                forAll(FaP, facei)
                {
                    pairFlux
                    (
                        upP[facei], rP[facei], fsP[facei], cbP[facei],
                        caP[facei], FaP[facei], FbP[facei]
                    );
                }
            }
        }
    }
}


Foam::tmp<Foam::surfaceScalarField>
Foam::segregationFluxes::pairwiseSegregation::fluxRate() const
{
    // Outflow of species i through a face over its upwind fraction is at
    // most Smax r |g^ . S_f| (sum_j c_j <= 1); twice that, as the Courant
    // number takes half the sum of |flux| over the faces
    tmp<surfaceScalarField> trate(zeroFlux("pairwiseSegregationRate"));
    surfaceScalarField& sr = trate.ref();
    sr.dimensions().reset(SDims_*rate().dimensions()*dimArea);

    // One pass: (2 Smax r) |g^ . S_f| pos(f_face), the operations of the
    // field expression in its order (bitwise the same)
    const scalar S2 = 2*Smax();
    const surfaceScalarField& r = rate();
    const tmp<surfaceScalarField> tfs(faceSolids());
    const surfaceScalarField& fs = tfs();
    // |g^ . S_f| = |up| (the cached face area along -g; mag of the
    // negation is the same number)
    const surfaceScalarField& up = upFaces();
    auto faceRate = [S2](const scalar upf, const scalar rf, const scalar fsf)
    {
        return ((S2*rf)*mag(upf))*pos(fsf);
    };

    {
        scalarField& srI = sr.primitiveFieldRef();
        forAll(srI, facei)
        {
            srI[facei] = faceRate(up[facei], r[facei], fs[facei]);
        }
    }
    forAll(sr.boundaryField(), patchi)
    {
        scalarField& srP = sr.boundaryFieldRef()[patchi];
        const scalarField& upP = up.boundaryField()[patchi];
        const scalarField& rP = r.boundaryField()[patchi];
        const scalarField& fsP = fs.boundaryField()[patchi];
        forAll(srP, facei)
        {
            srP[facei] = faceRate(upP[facei], rP[facei], fsP[facei]);
        }
    }

    trate.ref().rename("pairwiseSegregationRate");
    trate.ref().setOriented(false);

    return trate;
}


// ************************************************************************* //
