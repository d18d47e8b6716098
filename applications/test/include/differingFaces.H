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
    Foam::differingFaces

Description
    The faces (internal and patch, over all ranks) on which two face
    fields differ in any bit, plus 1 if their flux orientation differs
    (an unoriented flux would stop the next oriented operation): the
    comparison of the test applications' fused kernels with OpenFOAM's
    code.

\*---------------------------------------------------------------------------*/

#ifndef differingFaces_H
#define differingFaces_H

#include "surfaceFields.H"

#include <cstring>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

inline label differingFaces
(
    const surfaceScalarField& a,
    const surfaceScalarField& b
)
{
    label n = (a.oriented().oriented() == b.oriented().oriented()) ? 0 : 1;

    forAll(a, facei)
    {
        if (std::memcmp(&a[facei], &b[facei], sizeof(scalar)) != 0)
        {
            ++n;
        }
    }
    forAll(a.boundaryField(), patchi)
    {
        const scalarField& ap = a.boundaryField()[patchi];
        const scalarField& bp = b.boundaryField()[patchi];
        forAll(ap, j)
        {
            if (std::memcmp(&ap[j], &bp[j], sizeof(scalar)) != 0)
            {
                ++n;
            }
        }
    }
    return returnReduce(n, sumOp<label>());
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
