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


Application
    Test-fusedGaussGrad

Description
    \brief The fused Gauss linear gradient
    (src/granularSegregation/fusedGaussGrad) against OpenFOAM's
    gaussGrad with linear interpolation on random scalar and vector fields
    of any mesh (wedges, processor patches): the same cell and patch values
    bit for bit.

    The fields have zeroGradient patches, or fixedValue ones with random
    values (-fixedValue); constraint patches (wedge, empty, processor)
    their own types.  Printed: the cells, the gradient's largest magnitude
    and the values (cell and patch, per component) on which the two differ
    in any bit; exit 1 if any do.  -perturb changes the field by one part
    in 1e12 for OpenFOAM's gradient only: a negative control, the results
    must then differ.

Usage
    Test-fusedGaussGrad [-seed 1] [-fixedValue] [-perturb]
    mpirun -np 2 Test-fusedGaussGrad -parallel (after decomposePar)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "gaussGrad.H"
#include "fusedGaussGrad.H"
#include "Random.H"
#include "fixedValueFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"

#include <cstring>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Values (components of cells and patch faces) that differ in any bit
template<class GradType>
label nDiffering
(
    const GeometricField<GradType, fvPatchField, volMesh>& a,
    const GeometricField<GradType, fvPatchField, volMesh>& b
)
{
    label n = 0;
    auto count = [&n](const Field<GradType>& x, const Field<GradType>& y)
    {
        forAll(x, i)
        {
            for (direction d = 0; d < pTraits<GradType>::nComponents; ++d)
            {
                const scalar u = component(x[i], d);
                const scalar v = component(y[i], d);
                if (std::memcmp(&u, &v, sizeof(scalar)) != 0)
                {
                    ++n;
                }
            }
        }
    };
    count(a.primitiveField(), b.primitiveField());
    forAll(a.boundaryField(), patchi)
    {
        count(a.boundaryField()[patchi], b.boundaryField()[patchi]);
    }
    return returnReduce(n, sumOp<label>());
}


//- A random field of Type: cells and fixed-value patch values in [-1, 1)
template<class Type>
tmp<GeometricField<Type, fvPatchField, volMesh>> randomField
(
    const fvMesh& mesh,
    const word& name,
    const bool fixedValue,
    Random& rnd
)
{
    typedef GeometricField<Type, fvPatchField, volMesh> FieldType;

    tmp<FieldType> tvf
    (
        new FieldType
        (
            IOobject(name, mesh.time().timeName(), mesh),
            mesh,
            dimensioned<Type>(dimless, Zero),
            fixedValue
          ? fixedValueFvPatchField<Type>::typeName
          : zeroGradientFvPatchField<Type>::typeName
        )
    );
    FieldType& vf = tvf.ref();

    auto draw = [&rnd]()
    {
        Type v;
        for (direction d = 0; d < pTraits<Type>::nComponents; ++d)
        {
            setComponent(v, d) = 2*rnd.sample01<scalar>() - 1;
        }
        return v;
    };

    forAll(vf, celli)
    {
        vf[celli] = draw();
    }
    forAll(vf.boundaryField(), patchi)
    {
        fvPatchField<Type>& pf = vf.boundaryFieldRef()[patchi];
        if (pf.fixesValue())
        {
            forAll(pf, j)
            {
                pf[j] = draw();
            }
        }
    }
    vf.correctBoundaryConditions();

    return tvf;
}


//- Both gradients of a random field; the differing values
template<class Type>
label compare
(
    const fvMesh& mesh,
    const word& name,
    const bool fixedValue,
    const bool perturb,
    Random& rnd
)
{
    typedef GeometricField<Type, fvPatchField, volMesh> FieldType;

    tmp<FieldType> tvf(randomField<Type>(mesh, name, fixedValue, rnd));
    FieldType& vf = tvf.ref();

    const auto fused =
        fv::fusedGaussGrad<Type>::gaussLinear(vf, "grad(" + name + ')');

    if (perturb)
    {
        vf.primitiveFieldRef() *= 1 + 1e-12;
        vf.correctBoundaryConditions();
    }

    const fv::gaussGrad<Type> stock(mesh);
    const auto reference = stock.calcGrad(vf, "grad(" + name + ')');

    const label n = nDiffering(reference(), fused());

    Info<< "gradient of a " << pTraits<Type>::typeName
        << ": max |grad| " << gMax(mag(reference().primitiveField())) << nl
        << "differing." << pTraits<Type>::typeName << ' ' << n << endl;

    return n;
}

} // End namespace Foam


int main(int argc, char *argv[])
{
    argList::addOption("seed", "label", "random seed (1)");
    argList::addBoolOption("fixedValue", "fixedValue patches");
    argList::addBoolOption
    (
        "perturb",
        "perturb OpenFOAM's input by 1e-12 (a negative control: the "
        "results must then differ)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    Random rnd(args.getOrDefault<label>("seed", 1) + Pstream::myProcNo());
    const bool fixedValue = args.found("fixedValue");
    const bool perturb = args.found("perturb");

    Info<< "cells " << returnReduce(mesh.nCells(), sumOp<label>()) << endl;

    const label n =
        compare<scalar>(mesh, "s", fixedValue, perturb, rnd)
      + compare<vector>(mesh, "v", fixedValue, perturb, rnd);

    Info<< "differingValues " << n << endl;

    if (n > 0)
    {
        FatalErrorInFunction
            << "fusedGauss and Gauss linear differ in " << n << " values"
            << exit(FatalError);
    }

    Info<< "End" << endl;

    return 0;
}


// ************************************************************************* //
