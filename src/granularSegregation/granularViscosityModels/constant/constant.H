/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::granularViscosityModels::constant

Description
    \brief A constant granular pseudo-viscosity, the paper's choice: a value
    calibrated to the measured discharge rate.

Usage
    \verbatim
    granularViscosity
    {
        model           constant;
        constantCoeffs  { mu 1.2; }     // [Pa s], > 0
    }
    \endverbatim

SourceFiles
    constant.C

\*---------------------------------------------------------------------------*/

#ifndef granularViscosityModels_constant_H
#define granularViscosityModels_constant_H

#include "granularViscosityModel.H"
#include "dimensionedScalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularViscosityModels
{

/*---------------------------------------------------------------------------*\
                          Class constant Declaration
\*---------------------------------------------------------------------------*/

class constant
:
    public granularViscosityModel
{
    // Private Data

        //- The pseudo-viscosity
        dimensionedScalar mu_;


public:

    //- Runtime type information
    TypeName("constant");


    // Constructors

        constant(const dictionary& dict, const granularMixture& mixture);


    //- Destructor
    virtual ~constant() = default;


    // Member Functions

        virtual tmp<volScalarField> muGran() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularViscosityModels
} // End namespace Foam

#endif

// ************************************************************************* //
