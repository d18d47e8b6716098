/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::fv::scalarFieldSource

Group
    grpFvOptionsSources

Description
    \brief Explicit volumetric source of a scalar equation given as a field,
    read once from the start time directory (and written with the fields,
    so that a restart finds it).

    Made for manufactured solutions (validation/verification): the source
    S(x) of a steady manufactured f(x) is evaluated analytically at the cell
    centres and written as a volScalarField; this option adds it to the
    equation of the named field, \f$ \partial f/\partial t + ... = S \f$.
    The species transport of granularSegregationFoam adds it inside its
    implicit diffusion solve (so a steady solution does not depend on the
    time step) and then explicitly to the species.

Usage
    In constant/fvOptions (or system/fvOptions):
    \verbatim
    mmsFines
    {
        type            scalarFieldSource;
        scalarFieldSourceCoeffs
        {
            fields      (f.fines);
            source      S.fines;    // volScalarField in the start time, [f/s]
        }
    }
    \endverbatim

SourceFiles
    scalarFieldSource.C

\*---------------------------------------------------------------------------*/

#ifndef scalarFieldSource_H
#define scalarFieldSource_H

#include "fvOption.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                      Class scalarFieldSource Declaration
\*---------------------------------------------------------------------------*/

class scalarFieldSource
:
    public option
{
    // Private Data

        //- The source field [field units/s]
        volScalarField S_;


public:

    //- Runtime type information
    TypeName("scalarFieldSource");


    // Constructors

        scalarFieldSource
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );

        //- No copy construct
        scalarFieldSource(const scalarFieldSource&) = delete;


    //- Destructor
    virtual ~scalarFieldSource() = default;


    // Member Functions

        //- The source field
        const volScalarField& S() const { return S_; }

        //- Add the explicit source
        virtual void addSup(fvMatrix<scalar>& eqn, const label fieldi);

        //- Not re-read
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

#endif

// ************************************************************************* //
