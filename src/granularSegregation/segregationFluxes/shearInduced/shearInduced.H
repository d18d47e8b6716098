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
    Foam::segregationFluxes::shearInduced

Description
    \brief Shear-induced segregation, eq. (4b), exactly as written:
    \f[
        v_{S,i} = \frac{\eta_i}{|u_b| + U_0}
        \left(\nabla(u_b\cdot i) + \nabla(u_b\cdot j) + \nabla(u_b\cdot k)\right)
    \f]
    i.e. \f$ \eta_i/(|u_b|+U_0)\,(\nabla u_b \cdot (1,1,1)) \f$, computed per
    cell from the Gauss gradient (scheme grad(U)) and interpolated linearly to
    the faces.  The paper divides by \f$|u_b|\f$, singular where the bulk is
    at rest; \f$U_0\f$ regularises that (default 1e-4 m/s; U0 0 is refused).
    The expression depends on the orientation of the coordinate axes (it is
    not frame-invariant): it is kept because it is the published model.

Usage
    \verbatim
    shearInducedCoeffs
    {
        eta { fines 2.1e-7; coarse 2.5e-6; }    // [m2/s], >= 0, every species
        U0  1e-4;                               // [m/s], > 0, optional
    }
    \endverbatim

SourceFiles
    shearInduced.C

\*---------------------------------------------------------------------------*/

#ifndef segregationFluxes_shearInduced_H
#define segregationFluxes_shearInduced_H

#include "segregationFlux.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationFluxes
{

/*---------------------------------------------------------------------------*\
                          Class shearInduced Declaration
\*---------------------------------------------------------------------------*/

class shearInduced
:
    public segregationFlux
{
    // Private Data

        //- Coefficient per species [m2/s]
        scalarList eta_;

        //- Regularising velocity [m/s]
        scalar U0_;

        //- Name of the velocity field
        word UName_;

        //- eta-free drift face flux: interpolate((grad(U) & (1 1 1))
        //  /(|U| + U0)) & Sf [m], zero on the boundary; the same for every
        //  species, so built in the constructor and updated once per
        //  correct()
        autoPtr<surfaceScalarField> dirFlux_;


    // Private Member Functions

        //- The eta-free face flux of the current velocity: the loops of
        //- calcDirFlux for linear interpolation (the default), bitwise the
        //- same as calcDirFluxFields
        tmp<surfaceScalarField> calcDirFlux() const;

        //- The same by OpenFOAM's field expressions (any interpolation
        //- scheme)
        tmp<surfaceScalarField> calcDirFluxFields() const;


public:

    //- Runtime type information
    TypeName("shearInduced");


    // Constructors

        shearInduced(const dictionary& dict, const granularMixture& mixture);


    //- Destructor
    virtual ~shearInduced() = default;


    // Member Functions

        virtual void correct();

        virtual bool hasDrift(const label i) const { return eta_[i] > 0; }

        virtual tmp<surfaceScalarField> phiDrift(const label i) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace segregationFluxes
} // End namespace Foam

#endif

// ************************************************************************* //
