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
    Foam::inputChecks

Description
    \brief Checks of the input before the first time step: every bad value a
    clear fatal error naming the file and the keyword, unknown keywords a
    warning (fatal with strictKeywords), and the solver's controls
    (controlDict, fvSolution) in the ranges where it runs, and the gradient
    schemes of fvSchemes (constructed once before the first step).

    - range, get, getOrDefault: a scalar within a documented range;
    - checkKeywords: the keywords of a dictionary against the valid ones
      (granularProperties and its model sub-dictionaries; \c strictKeywords
      \c yes in granularProperties makes an unknown keyword fatal);
    - checkControlDict, checkSolution: time step, Courant limits, write
      controls and precision, tolerances, PIMPLE counts and the linear
      solvers' tolerances;
    - checkFunctionObjects: every enabled function object's library loads
      and its type exists (OpenFOAM only warns and runs without it);
    - checkGradSchemes: every gradient scheme of fvSchemes constructs
      (OpenFOAM builds a scheme at its first use, inside a time step);
    - checkFieldDimensions: a field file's dimensions.

SourceFiles
    inputChecks.C

\*---------------------------------------------------------------------------*/

#ifndef inputChecks_H
#define inputChecks_H

#include "dictionary.H"
#include "Time.H"
#include "dimensionSet.H"
#include "wordList.H"
#include "argList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fvMesh;

namespace inputChecks
{

/*---------------------------------------------------------------------------*\
                           Struct range Declaration
\*---------------------------------------------------------------------------*/

//- An interval of allowed values
struct range
{
    scalar lo;
    scalar hi;
    bool loOpen;
    bool hiOpen;

    range(scalar l, scalar h, bool lOpen = false, bool hOpen = false)
    :
        lo(l), hi(h), loOpen(lOpen), hiOpen(hOpen)
    {}

    //- Finite and inside
    bool contains(const scalar v) const;

    //- "in (0, 1]" etc.
    string str() const;
};

//- (0, hi]
inline range positive(const scalar hi) { return range(0, hi, true); }

//- [0, hi]
inline range nonNegative(const scalar hi) { return range(0, hi); }


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- Unknown keywords are fatal: the process-wide switch strictKeywords of
//- constant/granularProperties (set by granularMixture, like OpenFOAM's
//- debug switches), used by every model's keyword check
bool strict();

//- Set the switch
void setStrict(const bool on);

//- FatalIOError naming the file and keyword unless r contains value
void check
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const range& r,
    const string& why = ""
);

//- A required scalar within r
scalar get(const dictionary& dict, const word& key, const range& r);

//- An optional scalar within r
scalar getOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const range& r
);

//- An optional label within [lo, hi]
label getOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lo,
    const label hi
);

//- Keywords of dict not in valid (and, if allowCoeffs, not '<x>Coeffs'
//- sub-dictionaries): a warning that names them and the valid ones, a
//- fatal error if strict.  FoamFile is always valid.
void checkKeywords
(
    const dictionary& dict,
    const wordList& valid,
    const bool strict,
    const bool allowCoeffs = false
);

//- The controls of system/controlDict that OpenFOAM's Time divides by
//- or reads as it is constructed (deltaT, writeInterval, writePrecision),
//- checked from the file before the Time exists (a writeInterval of 0
//- ends v1912's Time constructor with SIGFPE)
void checkControlDictFile(const argList& args);

//- The mesh files exist (v1912 builds a mesh without its owner file and
//- crashes reading the first field)
void checkMeshFiles(const Time& runTime);

//- system/controlDict: deltaT, endTime, write controls and precision,
//- maxCo, maxSpeciesCo, maxDeltaT, minDeltaT, the species bounds
//- tolerances
void checkControlDict(const Time& runTime);

//- system/fvSolution: PIMPLE counts; the linear solvers' tolerances for
//- the named fields (and their Final variants where present)
void checkSolution
(
    const dictionary& pimpleDict,
    const dictionary& solutionDict,
    const wordList& fieldNames
);

//- controlDict's function objects: libraries load, types exist
void checkFunctionObjects(const Time& runTime);

//- fvSchemes' gradSchemes: every entry (default included) constructs as a
//- scalar and a vector gradient scheme (unknown schemes, bad arguments)
void checkGradSchemes(const fvMesh& mesh);

//- After the function objects were started (the first runTime.run()):
//- each enabled one was created.  OpenFOAM turns an error in a function
//- object's constructor into a warning and runs without it.
void checkFunctionObjectsCreated(const Time& runTime);

//- The dimensions of a field read from a file
void checkFieldDimensions
(
    const dimensionSet& found,
    const dimensionSet& expected,
    const fileName& file
);

} // End namespace inputChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
