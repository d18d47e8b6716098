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
    Foam::packingLimiter

Description
    \brief Face-flux limiter that keeps N species fractions bounded,
    \f$ 0 \le f_i \f$ and \f$ \sum_i f_i \le f_{max} \f$, when explicit face
    fluxes are applied to them over a time step.

    Free functions with a control struct, after OpenFOAM's MULES
    (MULES::limiter, MULES::limitSum): the limiter works on the fields and
    fluxes it is given, so any transport can use it and it can be tested
    alone (applications/test/packingLimiter).

    For fluxes \f$F_i\f$ [m3/s] (one per species, positive out of the owner)
    applied over \f$\Delta t\f$:
    - outflow limiter \f$\lambda^{out}_{i,c}\f$: the outflow of species i
      from cell c never exceeds its content \f$ \max(f_i, 0) V_c \f$;
    - inflow limiter \f$\lambda^{in}_c\f$: the inflow of solids into a cell
      is cut to the room left below \f$f_{max}\f$ plus its (limited)
      outflow; iterated, since a face takes the smaller of its donor's
      outflow limiter and its acceptor's inflow limiter, so that the inflow
      limiter compounds on the inflow with the current face limiters and
      flow through a packed cell (inflow = outflow) is counted;
    - strict fallback, if the iterations do not converge: the inflow
      limiter scaled on the raw (unlimited) inflow with the outflow not
      counted, which always holds the bound.

    The iterations after the first work on an active set: a face's limiter
    changes only with its acceptor's inflow limiter, so only the cells
    whose inflow limiter changed and their face neighbours (and the cells
    of coupled patches, whose neighbours' limiters are not known locally)
    are balanced anew, each summing its faces in the order of the full
    face loop.  The result is the same bits as a pass over every face in
    each iteration, at a cost that follows the packed zone, not the mesh
    (bench/optimisations.md).

    If no species' outflow limiter is below 1 and no cell goes over the cap
    with the raw fluxes, the fluxes are returned as they are: what the
    first iteration gives then, without its face fields.

    A cell already above \f$f_{max}\f$ (by the continuity error of the bulk
    flux) may not gain solids, but is not counted as a violation.  Species
    that are not active carry no flux and are skipped.

Usage
    \verbatim
    const packingLimiter::control ctrl(mesh.solverDict("f.fines"));
    const packingLimiter::result r =
        packingLimiter::limit(fs, f, fMax, F, deltaT, active, ctrl);
    \endverbatim

    \table
        Property          | Description                       | Required | Default
        nDriftLimiterIter | iterations before the strict fallback (>= 0) | no | 20
    \endtable

SourceFiles
    packingLimiter.C

\*---------------------------------------------------------------------------*/

#ifndef packingLimiter_H
#define packingLimiter_H

#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace packingLimiter
{

/*---------------------------------------------------------------------------*\
                          Struct control Declaration
\*---------------------------------------------------------------------------*/

//- Controls of the limiter, read from a field's solver dictionary
struct control
{
    //- Iterations of the inflow limiter before the strict fallback
    label nIter;

    //- Allowed excess of a cell's solids over the cap, per cell volume
    scalar tolerance;

    //- Iterate on the active set: after the first pass over all faces,
    //- balance anew only the cells next to a changed inflow limiter (and
    //- the cells of coupled patches).  The same bits as passing over every
    //- face in every iteration (false: kept as the reference for
    //- Test-packingLimiter -compareFull)
    bool activeSet;

    //- Default controls
    control();

    //- Read nDriftLimiterIter (default 20, >= 0) from dict
    explicit control(const dictionary& dict);
};


/*---------------------------------------------------------------------------*\
                          Struct result Declaration
\*---------------------------------------------------------------------------*/

//- What the limiter did
struct result
{
    //- Largest number of cells over the cap in any iteration (0: the
    //- packing limit did not act)
    label nLimited;

    //- The iterations did not converge and the strict fallback acted
    bool strict;

    result() : nLimited(0), strict(false) {}
};


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- Outflow limiter of one species per cell: outflow over deltaT <= content;
//- calculated boundary values, coupled ones from the neighbours
tmp<volScalarField> outflowLimiter
(
    const volScalarField& fi,
    const surfaceScalarField& Fi,
    const scalar deltaT
);

//- Limit the face fluxes F (one per species, m3/s) in place so that over
//- deltaT, starting from fs (f their sum), no species becomes negative and
//- f does not exceed fMax
result limit
(
    const PtrList<volScalarField>& fs,
    const volScalarField& f,
    const scalar fMax,
    PtrList<surfaceScalarField>& F,
    const scalar deltaT,
    const boolList& active,
    const control& ctrl
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace packingLimiter
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
