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

Class
    Foam::burstCheck

Description
    \brief Stop a run whose bulk flow erupted, before it writes: material
    thrown out of an open patch that is not an outlet (the open top of a
    hopper), or a flow that runs away, which collapses the time step.

    Two measures, each checked after every time step (before the write, so
    that the last written time stays the restart point):
    - the solids volume that left through the burst patches since the start
      of the run, as a fraction of the solids inventory at the start
      (outflowing part of sum_i alphaPhi.<species> on the patch faces);
    - the largest speed in the domain against the speed gravity can give
      over the domain's height plus the fastest moving wall or fixed inflow,
      U_ref = sqrt(2 |g| H) + max |U_b|: a time step that collapses
      (Courant-limited) means a speed many times U_ref somewhere.  A wall
      counts in U_b only with a fixed value (noSlip, a moving or rotating
      wall): a slipping wall's velocity (coulombWallFriction, slip) is the
      flow's own.

    Controls (system/controlDict, all optional):
    \verbatim
    burstCheck
    {
        // Patches through which no solids may leave.  Default: every open
        // patch (neither a wall nor a constraint type) that no
        // granularDischarge function object lists as an outlet; none if
        // the case has no granularDischarge
        patches         (top);

        // Solids lost through them, of the inventory at the start of the
        // run, that stops it
        maxLostFraction 1e-4;

        // Largest speed over U_ref that stops it (0: no speed check)
        maxSpeedRatio   100;
    }
    \endverbatim

    The speed check needs a solved momentum equation (a frozen or
    prescribed flow is not checked).  Both measures start again at a
    restart.

SourceFiles
    burstCheck.C

\*---------------------------------------------------------------------------*/

#ifndef burstCheck_H
#define burstCheck_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class granularMixture;
class granularSpeciesTransport;

/*---------------------------------------------------------------------------*\
                         Class burstCheck Declaration
\*---------------------------------------------------------------------------*/

class burstCheck
{
    // Private Data

        const fvMesh& mesh_;

        //- Number of species
        const label nSpecies_;

        //- The burst patches
        labelList patches_;

        //- Lost solids fraction that stops the run
        scalar maxLostFraction_;

        //- Speed ratio that stops the run (0: off)
        scalar maxSpeedRatio_;

        //- Solids volume at the start of the run [m3]
        scalar inventory0_;

        //- Solids volume lost through each burst patch so far [m3]
        scalarField lost_;

        //- sqrt(2 |g| H) [m/s]
        scalar freeFallSpeed_;


    // Private Member Functions

        //- The open patches that no granularDischarge lists
        labelList defaultPatches(const dictionary& controlDict) const;

        //- No copy construct
        burstCheck(const burstCheck&) = delete;

        //- No copy assignment
        void operator=(const burstCheck&) = delete;


public:

    // Constructors

        //- Construct from the controlDict's burstCheck entry, checked (a
        //- FatalIOError names the file and keyword)
        burstCheck(const fvMesh& mesh, const granularMixture& mixture);


    // Member Functions

        //- The burst patches
        const labelList& patches() const { return patches_; }

        //- Add this step's outflow through the burst patches and stop the
        //- run (FatalError naming the time, the patch or the place, and
        //- the last written time) if a limit is passed.  U is checked if
        //- checkSpeed (a solved momentum equation)
        void check
        (
            const granularSpeciesTransport& species,
            const volVectorField& U,
            const bool checkSpeed
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
