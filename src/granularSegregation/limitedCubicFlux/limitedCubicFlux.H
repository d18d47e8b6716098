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
    Foam::limitedCubicFlux

Description
    \brief fvc::flux(phi, vf, name) for the scheme "Gauss limitedCubic k"
    in one loop over the faces: the same face fluxes bit for bit.

    OpenFOAM builds four face fields for it (the limiter, the weights, the
    face values, the flux); here each face's limiter (limitedCubicLimiter's
    own function, on vf and its gradient, the gradient scheme "grad(<vf>)"
    as LimitedScheme has it), weight
    \f$ w = \lambda w_{CD} + (1 - \lambda)\,\mathrm{pos0}(\phi) \f$, value
    \f$ w (\psi_P - \psi_N) + \psi_N \f$ and flux are computed in the same
    operations and order, coupled patch faces likewise, the other patch
    faces taking the patch value.  It is the species transport's TVD flux:
    the bulk advection of each species and of air (div(phi,f)) and the
    drift (div(phiDrift,f)) (bench/optimisations.md).

    Any other scheme for that name: fvc::flux itself.  The loop is that of
    limitedFaceValues with the product by phi inside it: phi times
    limitedFaceValues' field gives the same fluxes but was measured 0.08 M
    instructions per step dearer on the benchmark wedge (the extra face
    field and pass; 43.98 against 44.06 M).

SourceFiles
    limitedCubicFlux.C

\*---------------------------------------------------------------------------*/

#ifndef limitedCubicFlux_H
#define limitedCubicFlux_H

#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The convective face flux of vf by phi with the divScheme name: fused
//- for "Gauss limitedCubic k", fvc::flux otherwise
tmp<surfaceScalarField> limitedCubicFlux
(
    const surfaceScalarField& phi,
    const volScalarField& vf,
    const word& name
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
