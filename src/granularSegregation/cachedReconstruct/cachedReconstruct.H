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
    Foam::cachedReconstruct

Description
    \brief fvc::reconstruct of a face flux field with the geometric tensor
    inv(sum_f Sf Sf/|Sf|) computed once per mesh (and on mesh motion).

    Same arithmetic as v1912's fvc::reconstruct
    (inv(surfaceSum(SfHat*Sf)) & surfaceSum(SfHat*ssf), extrapolated
    boundary values), without recomputing and inverting the tensor field on
    every call: the solver reconstructs the pressure-gradient flux several
    times per step, and that was measured to be half of the run time of a
    hopper discharge.  Compiled with the project's flags, so it is also free
    of the GCC 12 __restrict__ defect.  The sum and the tensor product are
    one pass over the faces and one over the cells, in surfaceSum's order:
    the same values bit for bit without the intermediate face and cell
    fields (bench/optimisations.md).

SourceFiles
    cachedReconstruct.C

\*---------------------------------------------------------------------------*/

#ifndef cachedReconstruct_H
#define cachedReconstruct_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class cachedReconstruct Declaration
\*---------------------------------------------------------------------------*/

class cachedReconstruct
:
    public MeshObject<fvMesh, MoveableMeshObject, cachedReconstruct>
{
    // Private Data

        //- Unit face normals
        autoPtr<surfaceVectorField> SfHat_;

        //- inv(sum_f SfHat Sf) per cell
        autoPtr<volTensorField> invT_;


    // Private Member Functions

        void calc();


public:

    //- Runtime type information
    TypeName("cachedReconstruct");


    // Constructors

        explicit cachedReconstruct(const fvMesh& mesh);


    //- Destructor
    virtual ~cachedReconstruct() = default;


    // Member Functions

        //- Cell vector field reconstructed from a face flux field
        tmp<volVectorField> reconstruct(const surfaceScalarField& ssf) const;

        tmp<volVectorField> reconstruct
        (
            const tmp<surfaceScalarField>& tssf
        ) const;

        //- Recompute on mesh motion
        virtual bool movePoints();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
