/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
    Copyright (C) 2026 granularSegregationFoam contributors
-------------------------------------------------------------------------------
License
    This file is part of granularSegregationFoam, which derives from and
    links OpenFOAM (https://www.openfoam.com).

    granularSegregationFoam is free software: you can redistribute it and/or
    modify it under the terms of the GNU General Public License as published
    by the Free Software Foundation, either version 3 of the License, or (at
    your option) any later version.

    granularSegregationFoam is distributed in the hope that it will be
    useful, but WITHOUT ANY WARRANTY; without even the implied warranty of
    MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General
    Public License for more details.

    You should have received a copy of the GNU General Public License along
    with granularSegregationFoam (the file LICENSE).  If not, see
    <http://www.gnu.org/licenses/>.

Class
    Foam::granularViscosityModels::muI

Description
    \brief The local mu(I) rheology of Jop, Forterre and Pouliquen (2006) as
    a granular pseudo-viscosity, with a viscosity cap and, optionally, the
    partial regularisation of Barker and Gray (2017).

    The deviatoric stress of the flowing bulk is \f$\mu(I)\,p\f$ in the
    direction of the strain rate, i.e. an effective viscosity
    \f[
        \eta = \min\left(\frac{\mu(I)\,p_s}{|\dot\gamma|},\ \eta_{max}\right),
        \qquad
        I = \frac{|\dot\gamma|\,\bar d}{\sqrt{p_s/\bar\rho_s}},
        \qquad
        |\dot\gamma| = \sqrt{2}\,|\mathrm{symm}(\nabla\mathbf{u})|
    \f]
    with the granular pressure \f$p_s = \max(p - p_{ref}, 0)\f$ taken from
    the bulk pressure, \f$\bar d = \sum_i f_i d_i / f\f$ and
    \f$\bar\rho_s = \sum_i f_i\rho_i / f\f$ the mixture's mean diameter and
    solids density, and
    \f[
        \mu(I) = \frac{\mu_s I_0 + \mu_2 I + \mu_\infty I^2}{I_0 + I}
    \f]
    (\f$\mu_\infty = 0\f$: the law of Jop et al.).  Where the shear rate
    vanishes the viscosity diverges; it is capped at \c muMax (a rigid-plastic
    plug then creeps at \f$|\dot\gamma| \approx \mu_s p_s/\eta_{max}\f$);
    under confinement (\f$p_s > 0\f$) it is floored at \c muMin (default 0;
    Lagree, Staron and Popinet 2011, J. Fluid Mech. 686, sec. 2.3.1, take
    \f$\rho_s d\sqrt{g d}\f$, their silo code \f$\sqrt{d^3}\f$ in units of
    g and rho_s), which bounds the viscous time step of the fastest zones.  With
    <tt>regularisation BarkerGray</tt> the low-I branch is replaced by
    \f$\mu = \sqrt{\alpha/\ln(A/I)}\f$ for \f$I < I_1\f$, which makes the
    incompressible equations well posed for all I up to the high-I limit set by
    \f$\mu_\infty\f$; \f$I_1\f$ and \f$A\f$ follow from continuity of
    \f$\mu\f$ and \f$\mu'\f$ at \f$I_1\f$ and are printed at start-up.

    In the bulk viscosity the granular part is weighted by
    \f$w = \min(f/f_{dense}, 1)\f$: a cell holding material at its bulk
    density carries the full \f$\mu(I)\,p\f$ stress (eq. 1b's factor f would
    reduce it to \f$f\mu(I)p\f$), partly filled free-surface cells a share,
    and air keeps its own viscosity: \f$\mu_b = w\eta + (1-f)\mu_{air}\f$.

    Default coefficients: glass beads, d = 0.5 mm, of Jop, Forterre and
    Pouliquen (2005, J. Fluid Mech. 541, 167-192; used in Nature 441, 727,
    2006): mu_s = tan(20.9 deg), mu_2 = tan(32.76 deg), I_0 = 0.279; alpha =
    1.9 as fitted to the same beads by Barker and Gray (2017, J. Fluid Mech.
    828, 5-32).

Usage
    \verbatim
    granularViscosity
    {
        model       muI;
        muICoeffs
        {
            mus         0.382;      // tan(20.9 deg)
            mu2         0.643;      // tan(32.76 deg)
            I0          0.279;
            muMax       100;        // [Pa s] cap for vanishing shear rate
            // optional
            muInf       0;          // high-I growth (Barker & Gray: 0.05)
            muMin       0;          // [Pa s] floor where p_s > 0
            regularisation none;    // none | BarkerGray
            alpha       1.9;        // BarkerGray only
            fDense      0.3;        // f carrying the full stress (0.5 fMax)
            pRef        0;          // [Pa] ambient pressure level
            p           p;
            U           U;
            writeFields false;      // write granularViscosity:I and :mu
        }
    }
    \endverbatim

SourceFiles
    muI.C

\*---------------------------------------------------------------------------*/

#ifndef granularViscosityModels_muI_H
#define granularViscosityModels_muI_H

#include "granularViscosityModel.H"
#include "dimensionedScalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularViscosityModels
{

/*---------------------------------------------------------------------------*\
                             Class muI Declaration
\*---------------------------------------------------------------------------*/

class muI
:
    public granularViscosityModel
{
    // Private Data

        //- Static friction coefficient
        scalar mus_;

        //- Limiting friction coefficient at high I (mu_inf = 0)
        scalar mu2_;

        //- Inertial number scale
        scalar I0_;

        //- Coefficient of the I^2 growth (0: Jop et al.)
        scalar muInf_;

        //- Viscosity cap [Pa s]
        scalar muMax_;

        //- Viscosity floor under confinement [Pa s]
        scalar muMin_;

        //- Barker-Gray partial regularisation
        bool barkerGray_;

        //- Barker-Gray coefficient alpha and the derived I_1, A
        scalar alpha_;
        scalar I1_;
        scalar A_;

        //- Solids fraction from which the full stress is carried
        scalar fDense_;

        //- Ambient pressure [Pa]
        scalar pRef_;

        //- Names of the pressure and velocity fields
        word pName_;
        word UName_;

        //- Inertial number
        volScalarField I_;

        //- Effective viscosity eta
        volScalarField mu_;

        //- Volume-mean diameter and solids density of the cells, and the
        //  time index they were computed at
        scalarField dMean_;
        scalarField rhoMean_;
        label meansTimeIndex_;


    // Private Member Functions

        //- The unregularised law
        scalar muJop(const scalar I) const;

        //- Its derivative
        scalar dMuJop(const scalar I) const;

        //- Solve for I_1 and A of the Barker-Gray branch
        void calcBarkerGray();

        //- Update dMean_ and rhoMean_ once per time step
        void updateMeans();

        //- eta and I from shear rate, granular pressure, diameter, density
        void calc
        (
            const scalarField& gammaDot,
            const scalarField& ps,
            const scalarField& d,
            const scalarField& rhos,
            scalarField& I,
            scalarField& eta
        ) const;


public:

    //- Runtime type information
    TypeName("muI");


    // Constructors

        muI(const dictionary& dict, const granularMixture& mixture);


    //- Destructor
    virtual ~muI() = default;


    // Member Functions

        //- Friction coefficient mu(I), regularised if selected
        scalar mu(const scalar I) const;

        //- Inertial number field
        const volScalarField& I() const { return I_; }

        virtual tmp<volScalarField> muGran() const;

        virtual tmp<volScalarField> solidsWeight() const;

        //- Update I and eta from the current U and p
        virtual void correct();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularViscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
