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
\*---------------------------------------------------------------------------*/

#include "fusedGaussGrad.H"
#include "extrapolatedCalculatedFvPatchField.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Type>
Foam::fv::fusedGaussGrad<Type>::fusedGaussGrad
(
    const fvMesh& mesh,
    Istream& is
)
:
    gradScheme<Type>(mesh)
{
    if (!is.eof())
    {
        const word interpolation(is);

        if (interpolation != "linear")
        {
            FatalIOErrorInFunction(is)
                << "gradSchemes in system/fvSchemes: fusedGauss takes only "
                << "linear interpolation, found '" << interpolation << "'"
                << nl << "    (Gauss " << interpolation
                << " is OpenFOAM's Gauss gradient with that interpolation)"
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::tmp
<
    Foam::GeometricField
    <
        typename Foam::outerProduct<Foam::vector, Type>::type,
        Foam::fvPatchField,
        Foam::volMesh
    >
>
Foam::fv::fusedGaussGrad<Type>::gaussLinear
(
    const GeometricField<Type, fvPatchField, volMesh>& vf,
    const word& name
)
{
    typedef typename outerProduct<vector, Type>::type GradType;
    typedef GeometricField<GradType, fvPatchField, volMesh> GradFieldType;

    const fvMesh& mesh = vf.mesh();
    const surfaceScalarField& w = mesh.surfaceInterpolation::weights();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& Sf = mesh.Sf();

    // gaussGrad::gradf's field: the name, the instance of the interpolated
    // field (vf's), extrapolatedCalculated patches (constraint types on
    // constraint patches)
    tmp<GradFieldType> tg
    (
        new GradFieldType
        (
            IOobject
            (
                name,
                vf.instance(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensioned<GradType>(vf.dimensions()/dimLength, Zero),
            extrapolatedCalculatedFvPatchField<GradType>::typeName
        )
    );
    GradFieldType& g = tg.ref();
    Field<GradType>& ig = g.primitiveFieldRef();
    const Field<Type>& vi = vf.primitiveField();

    // Internal faces: linear's face value w (P - N) + N
    forAll(own, facei)
    {
        const label P = own[facei];
        const label N = nei[facei];
        const Type vff = w[facei]*(vi[P] - vi[N]) + vi[N];
        const GradType Sfv = Sf[facei]*vff;
        ig[P] += Sfv;
        ig[N] -= Sfv;
    }

    // Patch faces: coupled ones interpolated with the patch weights, the
    // others take the patch value
    forAll(mesh.boundary(), patchi)
    {
        const fvPatchField<Type>& pv = vf.boundaryField()[patchi];
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        const vectorField& pSf = mesh.Sf().boundaryField()[patchi];

        if (pv.coupled())
        {
            const scalarField& pw = w.boundaryField()[patchi];
            const Field<Type> pvf
            (
                pw*pv.patchInternalField()
              + (1.0 - pw)*pv.patchNeighbourField()
            );
            forAll(fc, j)
            {
                ig[fc[j]] += pSf[j]*pvf[j];
            }
        }
        else
        {
            forAll(fc, j)
            {
                ig[fc[j]] += pSf[j]*pv[j];
            }
        }
    }

    ig /= mesh.V();

    g.correctBoundaryConditions();

    // gaussGrad::correctBoundaryConditions, one pass per patch: on the
    // uncoupled patches the normal component from the patch's snGrad,
    // g += n (snGrad - n & g), n = S_f/|S_f|
    typename GradFieldType::Boundary& gbf = g.boundaryFieldRef();
    forAll(vf.boundaryField(), patchi)
    {
        const fvPatchField<Type>& pv = vf.boundaryField()[patchi];
        if (pv.coupled())
        {
            continue;
        }
        const vectorField& pSf = mesh.Sf().boundaryField()[patchi];
        const scalarField& pmagSf = mesh.magSf().boundaryField()[patchi];
        const tmp<Field<Type>> tsn(pv.snGrad());
        const Field<Type>& sn = tsn();
        Field<GradType>& pg = gbf[patchi];
        forAll(pg, j)
        {
            const vector n(pSf[j]/pmagSf[j]);
            pg[j] += n*(sn[j] - (n & pg[j]));
        }
    }

    return tg;
}


template<class Type>
Foam::tmp
<
    Foam::GeometricField
    <
        typename Foam::outerProduct<Foam::vector, Type>::type,
        Foam::fvPatchField,
        Foam::volMesh
    >
>
Foam::fv::fusedGaussGrad<Type>::calcGrad
(
    const GeometricField<Type, fvPatchField, volMesh>& vf,
    const word& name
) const
{
    return gaussLinear(vf, name);
}


// ************************************************************************* //
