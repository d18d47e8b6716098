/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::segregationFluxes::composite

Description
    \brief The paper's composite drift flux, eq. (3): a list of mechanisms
    whose drift velocities add, \f$ J_i = f_i (v_D + v_S + v_P) \f$.

    The advective drift fluxes of the mechanisms are summed, and so are their
    diffusion coefficients.  Each mechanism reads its own <name>Coeffs from
    the segregationFlux dictionary.  A mechanism may appear once.

Usage
    \verbatim
    segregationFlux
    {
        model           composite;
        compositeCoeffs { mechanisms (diffusion shearInduced percolation); }
        diffusionCoeffs    { ... }
        shearInducedCoeffs { ... }
        percolationCoeffs  { ... }
    }
    \endverbatim

SourceFiles
    composite.C

\*---------------------------------------------------------------------------*/

#ifndef segregationFluxes_composite_H
#define segregationFluxes_composite_H

#include "segregationFlux.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationFluxes
{

/*---------------------------------------------------------------------------*\
                          Class composite Declaration
\*---------------------------------------------------------------------------*/

class composite
:
    public segregationFlux
{
    // Private Data

        //- The mechanisms
        PtrList<segregationFlux> mechanisms_;


public:

    //- Runtime type information
    TypeName("composite");


    // Constructors

        composite(const dictionary& dict, const granularMixture& mixture);


    //- Destructor
    virtual ~composite() = default;


    // Member Functions

        virtual void correct();

        virtual bool hasDrift(const label i) const;

        virtual tmp<surfaceScalarField> phiDrift(const label i) const;

        virtual scalar D(const label i) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace segregationFluxes
} // End namespace Foam

#endif

// ************************************************************************* //
