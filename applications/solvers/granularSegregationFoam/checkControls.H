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

Description
    The solver's controls checked before any field is read: system/
    controlDict (time step, end time, write controls and precision, Courant
    limits, tolerances), system/fvSolution (PIMPLE counts, the linear
    solvers' tolerances) and the function objects (each library loads and
    each type exists: OpenFOAM itself only warns and runs without them) and
    the gradient schemes of system/fvSchemes (OpenFOAM builds each at its
    first use, inside a time step).
    Each bad value is a fatal error naming the file and the keyword.

\*---------------------------------------------------------------------------*/

inputChecks::checkControlDict(runTime);
inputChecks::checkSolution
(
    pimple.dict(),
    mesh.solutionDict(),
    wordList({"U", "p_rgh", "pcorr", "f\\..*"})
);
inputChecks::checkFunctionObjects(runTime);
inputChecks::checkGradSchemes(mesh);
