/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::bulkFlowModels::frozen

Description
    \brief A bulk flow read once and kept: the species are transported in a
    known, e.g. converged, velocity and flux without solving eq. (1).

    Without \c time the U and phi of the start time are used (phi = flux(U)
    if no phi file); with \c time they are read from that time directory
    (e.g. the end of a solved run whose flow became steady) and replace the
    start fields, while the species start from the start time.  The flux's
    largest cell divergence is printed.

Usage
    \verbatim
    bulkFlow
    {
        model           frozen;
        frozenCoeffs    { time 2; }     // optional
    }
    \endverbatim

SourceFiles
    frozen.C

\*---------------------------------------------------------------------------*/

#ifndef bulkFlowModels_frozen_H
#define bulkFlowModels_frozen_H

#include "bulkFlowModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bulkFlowModels
{

/*---------------------------------------------------------------------------*\
                           Class frozen Declaration
\*---------------------------------------------------------------------------*/

class frozen
:
    public bulkFlowModel
{
public:

    //- Runtime type information
    TypeName("frozen");


    // Constructors

        frozen
        (
            const dictionary& dict,
            volVectorField& U,
            surfaceScalarField& phi
        );


    //- Destructor
    virtual ~frozen() = default;


    // Member Functions

        virtual bool solvesMomentum() const { return false; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bulkFlowModels
} // End namespace Foam

#endif

// ************************************************************************* //
