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

Namespace
    Foam::granularMULES

Description
    \brief The MULES flux limiter of the explicit species advection (stage 1
    of the transport, eq. 2 without the drift flux) for a unit density, no
    sources and a scalar time step, stopped at its fixed point.

    The limiter is OpenFOAM's (MULES::limiter, Zalesak's limiter iterated):
    the bounds of each cell from its neighbours and the given bounds, then
    nLimiterIter passes that lower the face limiters lambda from the
    limited in- and outflow of their cells.  The passes carry nothing but
    lambda from one to the next, and a pass only ever lowers it: once a pass
    leaves every lambda as it was (compared exactly, coupled faces after
    their synchronisation, every rank), each further pass would compute the
    same values again, so the iteration stops there.  The limited
    corrections are therefore bitwise those of MULES::limit with the same
    nLimiterIter, and a field whose corrections need no limiting costs one
    pass instead of nLimiterIter.  The cell and face arithmetic is that of
    MULES::limiter term by term (the same operations in the same order).
    On the uncoupled patches (walls, outlets, wedges) the correction is
    zero exactly (the bounded flux there is the high-order one), so the
    passes skip them: their lambda*phiCorr = +0 leaves every sum as it is,
    and their lambda only ever multiplies that zero.

    applications/test/granularMULES compares it with MULES::limit bit for
    bit on random fields, serial and parallel (tests/test_granular_mules.py).

    On a moving mesh OpenFOAM's MULES::limit is called instead.

Usage
    \verbatim
    const label nPasses = granularMULES::limit
    (
        rDeltaT, f, phi, phiCorr, fMax, fMin, true
    );
    \endverbatim

    Reads nLimiterIter (default 3), smoothLimiter, extremaCoeff and
    boundaryExtremaCoeff from the field's solver dictionary, as MULES does.

SourceFiles
    granularMULES.C

\*---------------------------------------------------------------------------*/

#ifndef granularMULES_H
#define granularMULES_H

#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularMULES
{

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- Limit the high-order flux phiPsi of psi (advected by phi) so that the
//- update from psi's old time stays within [psiMin, psiMax]; with
//- returnCorr phiPsi becomes the limited correction to the upwind flux,
//- otherwise the limited flux.  The limiter passes it took (0: OpenFOAM's
//- MULES::limit on a moving mesh).
label limit
(
    const scalar rDeltaT,
    const volScalarField& psi,
    const surfaceScalarField& phi,
    surfaceScalarField& phiPsi,
    const scalarField& psiMax,
    const scalarField& psiMin,
    const bool returnCorr
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularMULES
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
