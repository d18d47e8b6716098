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

Function
    Foam::limitedFaceValues

Description
    \brief A TVD scheme's face values, LimitedScheme<scalar, Limiter,
    limitFuncs::magSqr>::interpolate(vf) with the face flux faceFlux, in one
    loop over the faces: the same values bit for bit.

    Each face's limiter (the Limiter's own function on vf and its gradient
    fvc::grad(vf), as LimitedScheme::calcLimiter), its weight
    \f$ w = \lambda w_{CD} + (1 - \lambda)\,\mathrm{pos0}(F) \f$ and value
    \f$ w (\psi_P - \psi_N) + \psi_N \f$ (coupled patch faces
    \f$ w \psi_P + (1 - w) \psi_N \f$, the other patch faces the patch
    value), without the limiter and weight fields.  The flux-form closures'
    shares from below and above with the vanLeer scheme
    (pairwiseSegregation); limitedCubicFlux has the same loop with the
    product by the flux inside it (cheaper than a second pass).

SourceFiles
    limitedFaceValues.H

\*---------------------------------------------------------------------------*/

#ifndef limitedFaceValues_H
#define limitedFaceValues_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvcGrad.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The face values with the gradient of vf given (the one fvc::grad(vf)
//- returns: the caller's cached gradient, without the cache's lookup)
template<class Limiter>
tmp<surfaceScalarField> limitedFaceValues
(
    const surfaceScalarField& faceFlux,
    const volScalarField& vf,
    const Limiter& lim,
    const volVectorField& gradc
)
{
    const fvMesh& mesh = vf.mesh();

    const surfaceScalarField& CDweights = mesh.surfaceInterpolation::weights();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& C = mesh.C();
    const scalarField& v = vf.primitiveField();
    const vectorField& g = gradc.primitiveField();

    tmp<surfaceScalarField> tvff
    (
        new surfaceScalarField
        (
            IOobject
            (
                "interpolate(" + vf.name() + ')',
                vf.instance(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            vf.dimensions()
        )
    );
    surfaceScalarField& vff = tvff.ref();
    scalarField& vI = vff.primitiveFieldRef();

    forAll(own, facei)
    {
        const label P = own[facei];
        const label N = nei[facei];
        const scalar l = lim.limiter
        (
            CDweights[facei], faceFlux[facei], v[P], v[N], g[P], g[N],
            C[N] - C[P]
        );
        const scalar w =
            l*CDweights[facei] + (1.0 - l)*pos0(faceFlux[facei]);
        vI[facei] = w*(v[P] - v[N]) + v[N];
    }

    surfaceScalarField::Boundary& vB = vff.boundaryFieldRef();
    forAll(vB, patchi)
    {
        const fvPatchScalarField& pv = vf.boundaryField()[patchi];
        scalarField& pf = vB[patchi];

        if (pf.size() == 0)
        {
            continue;
        }

        if (pv.coupled())
        {
            const scalarField& pCDweights = CDweights.boundaryField()[patchi];
            const scalarField& pFlux = faceFlux.boundaryField()[patchi];
            const scalarField vP(pv.patchInternalField());
            const scalarField vN(pv.patchNeighbourField());
            const fvPatchVectorField& pg = gradc.boundaryField()[patchi];
            const vectorField gP(pg.patchInternalField());
            const vectorField gN(pg.patchNeighbourField());
            const vectorField pd
            (
                CDweights.boundaryField()[patchi].patch().delta()
            );

            forAll(pf, j)
            {
                const scalar l = lim.limiter
                (
                    pCDweights[j], pFlux[j], vP[j], vN[j], gP[j], gN[j], pd[j]
                );
                const scalar w = l*pCDweights[j] + (1.0 - l)*pos0(pFlux[j]);
                pf[j] = w*vP[j] + (1.0 - w)*vN[j];
            }
        }
        else
        {
            pf = pv;
        }
    }

    return tvff;
}

//- The face values with the gradient fvc::grad(vf)
template<class Limiter>
tmp<surfaceScalarField> limitedFaceValues
(
    const surfaceScalarField& faceFlux,
    const volScalarField& vf,
    const Limiter& lim
)
{
    const tmp<volVectorField> tgradc(fvc::grad(vf));
    return limitedFaceValues(faceFlux, vf, lim, tgradc());
}


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
