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
    Foam::fv::fusedGaussGrad

Description
    \brief OpenFOAM's "Gauss linear" gradient computed in fused loops: the
    same cell and boundary values bit for bit, without the face field of
    the interpolated values and the temporaries of the boundary correction.

    Gauss' theorem with linear face values,
    \f[ (\nabla\phi)_c = \frac{1}{V_c}\sum_f \vec{S}_f \phi_f, \quad
        \phi_f = w_f(\phi_P - \phi_N) + \phi_N \f]
    (coupled patch faces w_f phi_P + (1 - w_f) phi_N, the other patch faces
    their patch value), then the gradient's boundary conditions and
    gaussGrad's correction of the uncoupled patch values to the patch's own
    normal gradient.  Each value is computed with the operations of
    gaussGrad<Type>::calcGrad on linear<Type> in the same order, so the
    fields are those of "Gauss linear" in every bit
    (tests/test_fused_gauss_grad.py); what is saved is the surface field of
    face values and five temporary fields per uncoupled patch.  The
    gradients of the species fractions (the limitedCubic limiters), of the
    solids fraction (the free-surface compression) and of U are the
    gradients the solver computes most (bench/optimisations.md).

    Only linear interpolation: any other scheme is a fatal error naming the
    dictionary and the keyword.

Usage
    In system/fvSchemes:
    \verbatim
    gradSchemes { default fusedGauss linear; }
    \endverbatim

SourceFiles
    fusedGaussGrad.C
    fusedGaussGrads.C

\*---------------------------------------------------------------------------*/

#ifndef fusedGaussGrad_H
#define fusedGaussGrad_H

#include "gradScheme.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                       Class fusedGaussGrad Declaration
\*---------------------------------------------------------------------------*/

template<class Type>
class fusedGaussGrad
:
    public fv::gradScheme<Type>
{
    // Private Member Functions

        //- No copy construct
        fusedGaussGrad(const fusedGaussGrad&) = delete;

        //- No copy assignment
        void operator=(const fusedGaussGrad&) = delete;


public:

    //- Runtime type information
    TypeName("fusedGauss");


    // Constructors

        //- Construct from mesh and Istream (the interpolation: linear)
        fusedGaussGrad(const fvMesh& mesh, Istream& is);


    // Member Functions

        //- "Gauss linear"'s gradient of vf, named name, in fused loops (also
        //- for callers with their own caching, e.g. the closures' shares)
        static tmp
        <
            GeometricField
            <typename outerProduct<vector, Type>::type, fvPatchField, volMesh>
        > gaussLinear
        (
            const GeometricField<Type, fvPatchField, volMesh>& vf,
            const word& name
        );

        //- The gradient of vsf, to gradScheme::grad for optional caching
        virtual tmp
        <
            GeometricField
            <typename outerProduct<vector, Type>::type, fvPatchField, volMesh>
        > calcGrad
        (
            const GeometricField<Type, fvPatchField, volMesh>& vsf,
            const word& name
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "fusedGaussGrad.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
