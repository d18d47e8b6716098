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

#include "limitedCubicFlux.H"
#include "fvc.H"
#include "NVDTVD.H"
#include "limitedCubic.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::limitedCubicFlux
(
    const surfaceScalarField& phi,
    const volScalarField& vf,
    const word& name
)
{
    const fvMesh& mesh = vf.mesh();

    ITstream& is = mesh.divScheme(name);

    if
    (
        is.size() != 3
     || !is[0].isWord() || is[0].wordToken() != "Gauss"
     || !is[1].isWord() || is[1].wordToken() != "limitedCubic"
     || !is[2].isNumber()
    )
    {
        return fvc::flux(phi, vf, name);
    }

    // The limiter of the scheme entry (reads and checks k)
    is.rewind();
    word gauss, scheme;
    is >> gauss >> scheme;
    const limitedCubicLimiter<NVDTVD> lim(is);
    is.rewind();

    // LimitedScheme::calcLimiter's gradient: fvc::grad of the field itself
    // (limitFuncs::magSqr of a scalar is the field)
    tmp<volVectorField> tgradc(fvc::grad(vf));
    const volVectorField& gradc = tgradc();

    const surfaceScalarField& CDweights = mesh.surfaceInterpolation::weights();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& C = mesh.C();
    const scalarField& v = vf.primitiveField();
    const vectorField& g = gradc.primitiveField();

    tmp<surfaceScalarField> tflux
    (
        new surfaceScalarField
        (
            IOobject
            (
                "flux(" + phi.name() + ',' + vf.name() + ')',
                vf.instance(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            phi.dimensions()*vf.dimensions()
        )
    );
    surfaceScalarField& flux = tflux.ref();
    flux.setOriented();
    scalarField& fI = flux.primitiveFieldRef();

    forAll(own, facei)
    {
        const label P = own[facei];
        const label N = nei[facei];
        const scalar l = lim.limiter
        (
            CDweights[facei], phi[facei], v[P], v[N], g[P], g[N],
            C[N] - C[P]
        );
        const scalar w =
            l*CDweights[facei] + (1.0 - l)*pos0(phi[facei]);
        fI[facei] = phi[facei]*(w*(v[P] - v[N]) + v[N]);
    }

    surfaceScalarField::Boundary& fB = flux.boundaryFieldRef();
    forAll(fB, patchi)
    {
        const fvPatchScalarField& pv = vf.boundaryField()[patchi];
        const scalarField& pphi = phi.boundaryField()[patchi];
        scalarField& pf = fB[patchi];

        if (pf.size() == 0)
        {
            continue;
        }

        if (fB[patchi].coupled())
        {
            const scalarField& pCDweights = CDweights.boundaryField()[patchi];
            const scalarField vP(pv.patchInternalField());
            const scalarField vN(pv.patchNeighbourField());
            const fvPatchVectorField& pg = gradc.boundaryField()[patchi];
            const vectorField gP(pg.patchInternalField());
            const vectorField gN(pg.patchNeighbourField());
            const vectorField pd(CDweights.boundaryField()[patchi].patch().delta());

            forAll(pf, j)
            {
                const scalar l = lim.limiter
                (
                    pCDweights[j], pphi[j], vP[j], vN[j], gP[j], gN[j], pd[j]
                );
                const scalar w =
                    l*pCDweights[j] + (1.0 - l)*pos0(pphi[j]);
                pf[j] = pphi[j]*(w*vP[j] + (1.0 - w)*vN[j]);
            }
        }
        else
        {
            forAll(pf, j)
            {
                pf[j] = pphi[j]*pv[j];
            }
        }
    }

    return tflux;
}


// ************************************************************************* //
