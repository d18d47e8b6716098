/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::segregationFluxes::none

Description
    \brief No segregation: all species follow the bulk.

Usage
    \verbatim
    segregationFlux { model none; }
    \endverbatim

SourceFiles
    none.C

\*---------------------------------------------------------------------------*/

#ifndef segregationFluxes_none_H
#define segregationFluxes_none_H

#include "segregationFlux.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationFluxes
{

/*---------------------------------------------------------------------------*\
                          Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public segregationFlux
{


public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        none(const dictionary& dict, const granularMixture& mixture);


    //- Destructor
    virtual ~none() = default;


    // Member Functions

};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace segregationFluxes
} // End namespace Foam

#endif

// ************************************************************************* //
