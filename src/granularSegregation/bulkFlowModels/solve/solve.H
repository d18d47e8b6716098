/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::bulkFlowModels::solve

Description
    \brief The bulk flow of the PIMPLE solution of the momentum equation
    (eq. 1): the default.

Usage
    \verbatim
    bulkFlow { model solve; }
    \endverbatim

SourceFiles
    solve.C

\*---------------------------------------------------------------------------*/

#ifndef bulkFlowModels_solve_H
#define bulkFlowModels_solve_H

#include "bulkFlowModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bulkFlowModels
{

/*---------------------------------------------------------------------------*\
                           Class solve Declaration
\*---------------------------------------------------------------------------*/

class solve
:
    public bulkFlowModel
{
public:

    //- Runtime type information
    TypeName("solve");


    // Constructors

        solve
        (
            const dictionary& dict,
            volVectorField& U,
            surfaceScalarField& phi
        );


    //- Destructor
    virtual ~solve() = default;


    // Member Functions

        virtual bool solvesMomentum() const { return true; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bulkFlowModels
} // End namespace Foam

#endif

// ************************************************************************* //
