/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
\*---------------------------------------------------------------------------*/

#include "percolation.H"
#include "granularMixture.H"
#include "gravityMeshObject.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace segregationFluxes
{
    defineTypeNameAndDebug(percolation, 0);
    addToRunTimeSelectionTable(segregationFlux, percolation, dictionary);
}
}

Foam::segregationFluxes::percolation::percolation
(
    const dictionary& dict,
    const granularMixture& mixture
)
:
    segregationFlux(typeName, dict, mixture),
    K_(readSpeciesCoeffs("K", dimTime)),
    coarse_(-1)
{
    if (coeffs_.found("coarse"))
    {
        const word coarseName(coeffs_.get<word>("coarse"));
        coarse_ = mixture.index(coarseName);

        if (coarse_ < 0)
        {
            FatalIOErrorInFunction(coeffs_)
                << "Keyword 'coarse' in " << coeffs_.name() << ": '"
                << coarseName << "' is not a species " << mixture.names()
                << nl << exit(FatalIOError);
        }
    }
    else
    {
        coarse_ = 0;
        for (label i = 1; i < mixture.nSpecies(); ++i)
        {
            if (mixture.d(i).value() > mixture.d(coarse_).value())
            {
                coarse_ = i;
            }
        }
    }

    if (K_[coarse_] != 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword '" << mixture.names()[coarse_] << "' in "
            << coeffs_.name() << "/K: the coarse species does not percolate"
            << " (paper: K_coarse = 0), found " << K_[coarse_] << nl
            << exit(FatalIOError);
    }

    forAll(K_, i)
    {
        if (K_[i] > 0 && mixture.d(i).value() >= mixture.d(coarse_).value())
        {
            FatalIOErrorInFunction(coeffs_)
                << "Keyword '" << mixture.names()[i] << "' in "
                << coeffs_.name() << "/K: species '" << mixture.names()[i]
                << "' (d = " << mixture.d(i).value() << " m) percolates but "
                << "is not smaller than the coarse species '"
                << mixture.names()[coarse_] << "' (d = "
                << mixture.d(coarse_).value() << " m): the fines must be "
                << "the smaller species" << nl << exit(FatalIOError);
        }
    }
}


Foam::tmp<Foam::surfaceScalarField>
Foam::segregationFluxes::percolation::phiDrift(const label i) const
{
    const fvMesh& mesh = mixture_.mesh();

    if (K_[i] <= 0)
    {
        return zeroFlux("phiPercolation." + mixture_.names()[i]);
    }

    const meshObjects::gravity& g = meshObjects::gravity::New(mesh.time());

    const dimensionedScalar Kr
    (
        "Kr",
        dimTime,
        K_[i]*(1 - mixture_.d(i).value()/mixture_.d(coarse_).value())
    );

    tmp<surfaceScalarField> tphi
    (
        Kr*fvc::interpolate(1 - mixture_.f())*(g & mesh.Sf())
    );
    tphi.ref().rename("phiPercolation." + mixture_.names()[i]);
    zeroBoundaries(tphi.ref());

    return tphi;
}

// ************************************************************************* //
