/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "prescribed.H"
#include "fvcDiv.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bulkFlowModels
{
    defineTypeNameAndDebug(prescribed, 0);
    addToRunTimeSelectionTable(bulkFlowModel, prescribed, dictionary);
}
}

const Foam::Enum<Foam::bulkFlowModels::prescribed::profileType>
Foam::bulkFlowModels::prescribed::profileTypeNames
({
    { profileType::uniform, "uniform" },
    { profileType::simpleShear, "simpleShear" },
    { profileType::solidBodyRotation, "solidBodyRotation" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::bulkFlowModels::prescribed::unitVector
(
    const word& key
) const
{
    const vector v(coeffs_.get<vector>(key));
    if (mag(v) < SMALL)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword '" << key << "' in " << coeffs_.name()
            << " must be a non-zero vector, found " << v << nl
            << exit(FatalIOError);
    }
    return v/mag(v);
}


Foam::tmp<Foam::vectorField>
Foam::bulkFlowModels::prescribed::velocity
(
    const vectorField& x,
    const scalar t
) const
{
    switch (profile_)
    {
        case profileType::uniform:
        {
            return tmp<vectorField>::New(x.size(), value_);
        }
        case profileType::simpleShear:
        {
            return rate_->value(t)*((x - origin_) & normal_)*direction_;
        }
        case profileType::solidBodyRotation:
        {
            return rate_->value(t)*(axis_ ^ (x - origin_));
        }
    }
    return tmp<vectorField>::New(x.size(), Zero);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bulkFlowModels::prescribed::prescribed
(
    const dictionary& dict,
    volVectorField& U,
    surfaceScalarField& phi
)
:
    bulkFlowModel(typeName, dict, U, phi),
    profile_(profileTypeNames.get("profile", coeffs_)),
    value_(Zero),
    origin_(coeffs_.getOrDefault<vector>("origin", Zero)),
    normal_(Zero),
    direction_(Zero),
    axis_(Zero)
{
    switch (profile_)
    {
        case profileType::uniform:
        {
            value_ = coeffs_.get<vector>("value");
            break;
        }
        case profileType::simpleShear:
        {
            normal_ = unitVector("normal");
            direction_ = unitVector("direction");
            if (mag(normal_ & direction_) > 1e-9)
            {
                FatalIOErrorInFunction(coeffs_)
                    << "Keywords 'normal' and 'direction' in "
                    << coeffs_.name() << " must be orthogonal" << nl
                    << exit(FatalIOError);
            }
            rate_ = Function1<scalar>::New("shearRate", coeffs_);
            break;
        }
        case profileType::solidBodyRotation:
        {
            axis_ = unitVector("axis");
            rate_ = Function1<scalar>::New("omega", coeffs_);
            break;
        }
    }

    correct();

    const scalarField divPhi(mag(fvc::div(phi_))().primitiveField());
    Info<< "    prescribed bulk flow " << profileTypeNames[profile_]
        << ": max |div(phi)| = " << gMax(divPhi) << " 1/s" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bulkFlowModels::prescribed::correct()
{
    const fvMesh& mesh = U_.mesh();
    const scalar t = mesh.time().value();

    U_.primitiveFieldRef() = velocity(mesh.C().primitiveField(), t);
    phi_.primitiveFieldRef() =
        velocity(mesh.Cf().primitiveField(), t) & mesh.Sf().primitiveField();

    volVectorField::Boundary& Ub = U_.boundaryFieldRef();
    surfaceScalarField::Boundary& phib = phi_.boundaryFieldRef();

    forAll(Ub, patchi)
    {
        const fvPatch& p = mesh.boundary()[patchi];
        const vectorField up(velocity(p.Cf(), t));

        phib[patchi] = up & p.Sf();

        if (!Ub[patchi].coupled())
        {
            Ub[patchi] == up;
        }
    }

    U_.correctBoundaryConditions();
}


// ************************************************************************* //
