/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::coulombWallFrictionFvPatchVectorField

Description
    \brief Coulomb wall friction for the bulk velocity: the wall sticks while
    the no-slip wall shear stress is below mu_w times the normal stress, and
    slips with the traction mu_w sigma_n above it.

    A partialSlip condition whose value fraction is set every time step:
    \f[
        \tau_{ns} = \mu_b \,|u_{t,c}|\,\Delta^{-1}, \quad
        \tau_{max} = \mu_w \max(p - p_{ref}, 0), \quad
        w = \min(1, \tau_{max}/\tau_{ns})
    \f]
    and the wall velocity \f$ u_w = (1-w)\, u_{t,c} \f$ makes the viscous
    traction \f$ \mu_b (u_{t,c} - u_w)\Delta^{-1} \f$ equal
    \f$ \min(\tau_{ns}, \tau_{max}) \f$.  The normal stress is the bulk
    pressure above the reference (the wall-normal viscous stress of an
    incompressible bulk is zero at a wall).  This is the paper's
    normal-stress-dependent wall friction in eq. (1).

Usage
    \verbatim
    walls
    {
        type    coulombWallFriction;
        muW     0.3;        // wall friction coefficient, >= 0
        pRef    0;          // optional: reference pressure [Pa]
        p       p;          // optional: pressure field name
        mu      mu;         // optional: bulk viscosity field name
        value   uniform (0 0 0);
    }
    \endverbatim

SourceFiles
    coulombWallFrictionFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef coulombWallFrictionFvPatchVectorField_H
#define coulombWallFrictionFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
              Class coulombWallFrictionFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class coulombWallFrictionFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    // Private Data

        //- Wall friction coefficient
        scalar muW_;

        //- Reference pressure
        scalar pRef_;

        //- Field names
        word pName_;
        word muName_;


public:

    //- Runtime type information
    TypeName("coulombWallFriction");


    // Constructors

        coulombWallFrictionFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        coulombWallFrictionFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        coulombWallFrictionFvPatchVectorField
        (
            const coulombWallFrictionFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        coulombWallFrictionFvPatchVectorField
        (
            const coulombWallFrictionFvPatchVectorField&
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new coulombWallFrictionFvPatchVectorField(*this)
            );
        }

        coulombWallFrictionFvPatchVectorField
        (
            const coulombWallFrictionFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new coulombWallFrictionFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- Set the slip fraction from the Coulomb criterion
        virtual void updateCoeffs();

        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
