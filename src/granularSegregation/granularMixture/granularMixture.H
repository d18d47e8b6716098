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
    Foam::granularMixture

Description
    \brief The bulk mixture of N granular species and air of Christakis et
    al. (2002), read from constant/granularProperties.

    Holds one solids-fraction field \c f.<name> per species, the total solids
    fraction \f$ f = \sum_i f_i \f$, the bulk density and the bulk
    pseudo-viscosity:
    \f[
        \rho_b = \sum_i f_i \rho_i + (1 - f) \rho_{air}, \qquad
        \mu_b = w \mu_{gran} + (1 - f) \mu_{air}
    \f]
    The density is the paper's eq. (1a) generalised to one solids density per
    species: with all \f$\rho_i\f$ equal it is eq. (1a) exactly, otherwise
    \f$\rho_{gran} = \sum_i f_i\rho_i/f\f$.  The viscosity is eq. (1b), with
    \f$\mu_{gran}\f$ and its weight w from the selected
    granularViscosityModel (w = f for the paper's constant model, eq. 1b
    exactly; min(f/f_dense, 1) for mu(I), whose stress is that of the whole
    bulk).

Usage
    \verbatim
    species     (fines coarse);
    fines       { d 0.5e-3; rho 2100; }
    coarse      { d 1e-3;   rho 2100; }
    air         { rho 1.2; mu 1.8e-5; }
    fMax        0.6;
    solidsThreshold 1e-3;
    viscousStress   paper;

    granularViscosity { model constant; constantCoeffs { mu 1.2; } }
    segregationFlux   { model composite; ... }     // read by the transport
    bulkFlow          { model solve; }             // read by the solver
    \endverbatim

    \table
        Property  | Description                              | Required | Default
        species   | list of species names                    | yes |
        \<name\>.d  | particle diameter [m], > 0              | yes |
        \<name\>.rho| solids density [kg/m3], > 0             | yes |
        air.rho   | air density [kg/m3]                      | yes |
        air.mu    | air dynamic viscosity [Pa s]             | yes |
        fMax      | maximum packing fraction, in (0, 1]      | yes |
        solidsThreshold | f below which a cell counts as empty | no | 1e-3
        viscousStress | paper (eq. 1), full (Newtonian deviatoric), fullCompact or fullDivFree | no | paper
        faceViscosity | linear or harmonic face value of mu in the momentum equation | no | linear
    \endtable

    fullCompact is the full stress with the face gradient of its explicit
    transpose part, interpolate(grad U), given the compact face-normal
    derivative snGrad(U) of the two cells (the derivative the implicit
    Laplacian uses, and Basilisk's face-centred stress): the normal stress
    2 mu dU_n/dn on a face is then built from the same two cells in both
    parts, which the wide interpolated stencil is not.

    faceViscosity harmonic takes 1/mu_f as the linear interpolate of 1/mu
    (Patankar 1980, sec. 4.2-3: the face coefficient that keeps the flux, here
    the shear stress, continuous across a face between cells of very
    different viscosity): a face between a capped static cell (mu_max) and a
    flowing one gets about twice the flowing cell's viscosity instead of
    half the cap, so a shear band between a static zone and the flow is
    not widened by half a cell of capped viscosity.

    fullDivFree is the full stress with its transpose part written for a
    solenoidal velocity: div(mu (grad U)^T) = mu grad(div U)
    + (grad U) & grad(mu), and the first term dropped. What remains is
    explicit too, but it vanishes where the viscosity is uniform (a capped
    static zone, a uniform flowing layer): the explicit grad-div operator
    mu grad(div U) of the cell-centred velocity, which is not solenoidal on
    a collocated mesh, is gone (validation/silo/report.md: the sandglass's
    rate moves by 1-3 % and its mesh dependence stays; the part with
    grad(mu) is what falls with refinement).

    The mixture owns its properties and its viscosity model; the
    segregationFlux model is owned by granularSpeciesTransport.  With
    runTimeModifiable, an edit of constant/granularProperties during a run
    re-reads viscousStress and re-creates the viscosity model (and, through
    readIndex(), the transport's segregation model) from the new
    coefficients at the next time step; the species, their diameters and
    densities, air, fMax and solidsThreshold are fixed for a run (a change
    is reported and ignored).

SourceFiles
    granularMixture.C

\*---------------------------------------------------------------------------*/

#ifndef granularMixture_H
#define granularMixture_H

#include "IOdictionary.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"
#include "granularViscosityModel.H"
#include "inputChecks.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{


/*---------------------------------------------------------------------------*\
                        Class granularMixture Declaration
\*---------------------------------------------------------------------------*/

class granularMixture
:
    public IOdictionary
{
public:

    //- Form of the viscous stress of eq. (1)
    enum class viscousStressType
    {
        paper,      //!< div(mu_b grad U), eq. (1) as written
        full,       //!< plus div(mu_b dev2(T(grad U)))
        fullCompact, //!< full, the transpose's face-normal derivative compact
        fullDivFree  //!< full, its transpose part as grad(U) & grad(mu_b)
    };

    //- Names of the viscous stress forms
    static const Enum<viscousStressType> viscousStressTypeNames;

    //- Face value of the bulk viscosity in the momentum equation
    enum class faceViscosityType
    {
        linear,     //!< the mean of the two cells'
        harmonic    //!< 1/mu_f the mean of the two cells' 1/mu
    };

    //- Names of the face viscosity forms
    static const Enum<faceViscosityType> faceViscosityTypeNames;


private:

    // Private Data

        const fvMesh& mesh_;

        //- Species names
        wordList names_;

        //- Particle diameters [m]
        scalarList d_;

        //- Solids densities [kg/m3]
        scalarList rhos_;

        //- Air density and viscosity
        dimensionedScalar rhoAir_;
        dimensionedScalar muAir_;

        //- Maximum packing fraction
        scalar fMax_;

        //- Solids fraction below which a cell counts as empty
        scalar fThreshold_;

        //- Species solids fractions f.<name>
        PtrList<volScalarField> fs_;

        //- Total solids fraction
        volScalarField f_;

        //- Bulk density
        volScalarField rho_;

        //- Bulk viscosity
        volScalarField mu_;

        //- Form of the viscous stress
        viscousStressType viscousStress_;

        //- Face viscosity of the momentum equation
        faceViscosityType faceViscosity_;

        //- Granular pseudo-viscosity model
        autoPtr<granularViscosityModel> viscosity_;

        //- Number of times the dictionary was re-read during the run
        label readIndex_;

        //- Unknown keywords are fatal (strictKeywords), not a warning
        bool strictKeywords_;


    // Private Member Functions

        //- Read a dimensioned property within its range
        dimensionedScalar readBounded
        (
            const dictionary& dict,
            const word& key,
            const dimensionSet& dims,
            const inputChecks::range& r
        ) const;

        //- Check the fields read: 0 <= f_i, sum <= fMax within the
        //- tolerances the solver writes with, in the cells and in the
        //- boundary values that bring material in
        void checkFields() const;

        //- No f.<name> file in the start time for an undeclared species
        void checkSpeciesFiles() const;

        //- Warn if a property that is fixed for a run was edited
        void checkFixedProperties() const;


public:

    //- Runtime type information
    TypeName("granularMixture");


    // Constructors

        //- Construct from mesh (reads constant/granularProperties and the
        //- species fields from the start time)
        explicit granularMixture(const fvMesh& mesh);

        //- No copy construct
        granularMixture(const granularMixture&) = delete;


    //- Destructor
    virtual ~granularMixture();


    // Member Functions

        // Access

            const fvMesh& mesh() const { return mesh_; }

            label nSpecies() const { return names_.size(); }

            const wordList& names() const { return names_; }

            //- Index of a species by name (-1 if not found)
            label index(const word& name) const;

            //- Particle diameter of species i [m]
            dimensionedScalar d(const label i) const
            {
                return dimensionedScalar("d", dimLength, d_[i]);
            }

            //- Solids density of species i [kg/m3]
            dimensionedScalar rhoSpecies(const label i) const
            {
                return dimensionedScalar("rho", dimDensity, rhos_[i]);
            }

            const dimensionedScalar& rhoAir() const { return rhoAir_; }
            const dimensionedScalar& muAir() const { return muAir_; }

            scalar fMax() const { return fMax_; }
            scalar fThreshold() const { return fThreshold_; }

            volScalarField& fi(const label i) { return fs_[i]; }
            const volScalarField& fi(const label i) const { return fs_[i]; }

            PtrList<volScalarField>& fs() { return fs_; }
            const PtrList<volScalarField>& fs() const { return fs_; }

            const volScalarField& f() const { return f_; }
            const volScalarField& rho() const { return rho_; }
            const volScalarField& mu() const { return mu_; }


            const granularViscosityModel& viscosity() const
            {
                return *viscosity_;
            }

            viscousStressType viscousStress() const
            {
                return viscousStress_;
            }

            //- Face viscosity form
            faceViscosityType faceViscosity() const
            {
                return faceViscosity_;
            }

            //- The bulk viscosity on the faces, by faceViscosity
            tmp<surfaceScalarField> muf() const;

            //- Number of re-reads of the dictionary during the run (0:
            //- as read at the start)
            label readIndex() const { return readIndex_; }

            //- Unknown keywords in granularProperties and its model
            //- dictionaries are fatal (strictKeywords yes)
            bool strictKeywords() const { return strictKeywords_; }

            //- Bed indicator on faces: 1 where both sides hold material
            tmp<surfaceScalarField> bedFaces() const;

            //- Total mass of species i in the domain [kg]
            scalar mass(const label i) const;


        // Evolution

            //- Update f, rho from the species fields
            void correctDensity();

            //- Update the viscosity model and mu
            void correctViscosity();

            //- Both of the above
            void correct();


        // IO

            //- Re-read the dictionary (runTimeModifiable): viscousStress
            //- and the viscosity model; increments readIndex()
            virtual bool read();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
