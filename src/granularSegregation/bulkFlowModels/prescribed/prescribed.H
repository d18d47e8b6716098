/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::bulkFlowModels::prescribed

Description
    \brief An analytic bulk velocity, set every time step, with the face
    flux phi = u(x_f).S_f of the exact field.

    The profiles are linear in x, so the flux through a plane face is exact
    and the discrete divergence vanishes to round-off (printed at start-up):
    - \c uniform: u = value;
    - \c simpleShear: u = shearRate(t) ((x - origin).normal) direction;
    - \c solidBodyRotation: u = omega(t) axis ^ (x - origin) (a rotating
      drum or cylinder filled with rigidly turning material).
    shearRate and omega are Function1s of time (a constant, a table, ...).
    The boundary values of U are set to the profile on every non-coupled
    patch.

Usage
    \verbatim
    bulkFlow
    {
        model       prescribed;
        prescribedCoeffs
        {
            profile     solidBodyRotation;
            origin      (0 0 0);
            axis        (0 1 0);
            omega       constant 1.0;       // [rad/s]
        }
    }
    \endverbatim

SourceFiles
    prescribed.C

\*---------------------------------------------------------------------------*/

#ifndef bulkFlowModels_prescribed_H
#define bulkFlowModels_prescribed_H

#include "bulkFlowModel.H"
#include "Function1.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bulkFlowModels
{

/*---------------------------------------------------------------------------*\
                         Class prescribed Declaration
\*---------------------------------------------------------------------------*/

class prescribed
:
    public bulkFlowModel
{
public:

    //- The analytic profiles
    enum class profileType { uniform, simpleShear, solidBodyRotation };

    static const Enum<profileType> profileTypeNames;


private:

    // Private Data

        profileType profile_;

        //- uniform: the velocity
        vector value_;

        //- Reference point (shear, rotation)
        vector origin_;

        //- simpleShear: unit gradient and flow directions
        vector normal_;
        vector direction_;

        //- solidBodyRotation: unit axis
        vector axis_;

        //- shearRate or omega against time
        autoPtr<Function1<scalar>> rate_;


    // Private Member Functions

        //- The velocity at points x and time t
        tmp<vectorField> velocity(const vectorField& x, const scalar t) const;

        //- A unit vector from the keyword, fatal if zero
        vector unitVector(const word& key) const;


public:

    //- Runtime type information
    TypeName("prescribed");


    // Constructors

        prescribed
        (
            const dictionary& dict,
            volVectorField& U,
            surfaceScalarField& phi
        );


    //- Destructor
    virtual ~prescribed() = default;


    // Member Functions

        virtual bool solvesMomentum() const { return false; }

        //- Set U and phi from the profile at the current time
        virtual void correct();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bulkFlowModels
} // End namespace Foam

#endif

// ************************************************************************* //
