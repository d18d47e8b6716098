/*---------------------------------------------------------------------------*\
  granularSegregationFoam: continuum size segregation of granular mixtures
-------------------------------------------------------------------------------
Class
    Foam::granularSpeciesTransport

Description
    \brief Bounded, conservative solution of the species transport equations,
    eq. (2) of Christakis et al. (2002), for all species of a granularMixture.

    One time step is split into two stages, each in flux form, so that the
    mass of every species changes only through boundary fluxes (closed
    domains: to round-off):

    1. Bulk advection as an N+1-phase problem (the N species and air): each
       phase's high-resolution flux (scheme div(phi,f), plus an optional
       interface-compression flux on the free surface) is limited with
       MULES against its upwind flux (bounds 0 <= f_i <= fMax, air between
       1 - fMax and 1), MULES::limitSum makes the corrections of all phases
       add up to zero so that the phase fluxes sum to phi.  Each species is
       updated with its upwind flux, then with its limited correction; a
       last pass of limitDrift (below) on the corrections makes 0 <= f_i and
       f <= fMax exact, since MULES's iterated limiter is only approximately
       bounded (overshoots of 1e-7 were measured without it).

    2. Drift and diffusion: the advective drift flux phiDrift_i f_i of the
       segregationFlux model (shear-induced, percolation), with f_i upwind
       or, if fvSchemes has an entry div(phiDrift,f), interpolated by that
       scheme (a TVD limiter makes it second order on smooth fields), and the
       diffusion flux -D_i f_i grad f_i, the latter obtained from an implicit
       solve of
       \f[ (f_i - f_i^*)/\Delta t - \nabla\cdot(D_i f_{i,f} \nabla f_i)
           = -\nabla\cdot(\phi_{drift,i} f_i) \f]
       Both vanish on non-coupled boundaries and on faces next to empty cells
       (f < solidsThreshold).  The resulting face fluxes are then limited
       face by face so that no species goes negative and the total solids
       fraction does not exceed fMax (limitDrift: the outflow of a species
       from a cell never exceeds its content; inflow of solids into a cell is
       cut to the room left below fMax, iterated so that outflow through a
       packed cell is counted, with a strict non-counting pass as a fallback),
       and applied explicitly.

    The net drift flux sum_i J_i is not forced to vanish: the paper does not
    require it, and the volume it moves is exchanged with air (the bulk flux
    phi stays divergence free).  Packing above fMax is prevented by the
    limiter above, not by the model.

    The fluxes actually applied are stored as alphaPhi.<name> (volumetric,
    m3/s, averaged over the step) and give the bulk mass flux rhoPhi used by
    the momentum equation and the outflow totals of the granularDischarge
    function object, so the mass balance closes to round-off.

    A species that is absent (f_i = 0 in every cell and on every boundary,
    no source) is not transported: no fluxes are computed for it and it
    stays exactly zero, so absent species cost nothing.

    Time step: both stages are explicit in the fluxes, bounded for a
    species Courant number (advection + drift) up to 1.  Above
    maxSubCycleCo (default 1) the transport is sub-cycled, with a warning;
    alphaPhi is then the average over the sub-steps.

    Sources of fvOptions for a species field (e.g. scalarFieldSource, used
    by the manufactured solutions of validation/verification) enter the
    implicit diffusion solve, so that a steady solution does not depend on
    the time step, and are then added explicitly (not in flux form: a
    source changes the species' mass by its integral).

Usage
    Controls in system/fvSolution:
    \verbatim
    solvers
    {
        "f\..*"
        {
            solver          PCG;        // implicit diffusion (symmetric)
            preconditioner  DIC;
            tolerance       1e-12;
            relTol          0;
            nLimiterIter    3;          // MULES
            cAlpha          0;          // free-surface compression (0: off)
            fCompression    0.6;        // solids fraction of a full bed
            nDriftLimiterIter 20;
            maxSubCycleCo   1;          // sub-cycle above this Courant no.
        }
    }
    \endverbatim

SourceFiles
    granularSpeciesTransport.C

\*---------------------------------------------------------------------------*/

#ifndef granularSpeciesTransport_H
#define granularSpeciesTransport_H

#include "granularMixture.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class granularSpeciesTransport Declaration
\*---------------------------------------------------------------------------*/

class granularSpeciesTransport
{
    // Private Data

        granularMixture& mixture_;

        const fvMesh& mesh_;

        //- Bulk volumetric flux
        const surfaceScalarField& phi_;

        //- Air fraction 1 - f, as a phase for MULES
        volScalarField air_;

        //- Species fluxes applied in the last step [m3/s]
        PtrList<surfaceScalarField> alphaPhis_;

        //- Bulk mass flux consistent with the species fluxes [kg/s]
        surfaceScalarField rhoPhi_;

        //- Per cell: max over species of sum_faces |phi + phiDrift_i|
        scalarField sumPhiMax_;

        //- Statistics of the last step: cells where the packing limit acted
        label nAdvectLimited_;
        label nDriftLimited_;

        //- The sub-cycling warning was given
        bool subCycleWarned_;

        //- Species present this step: some f_i > 0 inside or on a
        //- boundary, or a source; absent ones are skipped (they cost
        //- nothing and stay zero exactly)
        boolList present_;


    // Private Member Functions

        //- Bulk advection stage over deltaT
        void advect(const scalar deltaT);

        //- Drift and diffusion stage over deltaT
        void driftAndDiffuse(const scalar deltaT);

        //- Update present_
        void findPresent();

        //- Sub-steps for the species Courant number (the bulk flux, given
        //- as sum |phi| per cell, and the last step's drift) to stay below
        //- maxSubCycleCo
        label nSubCycles
        (
            const scalar deltaT,
            const scalarField& sumPhi
        ) const;

        //- Update air = 1 - f including the boundary values
        void correctAir();

        //- Rate of the fvOptions sources of a species per cell [1/s];
        //- invalid if no option applies to it
        tmp<scalarField> sourceRate(volScalarField& fi) const;

        //- Add deltaT times the sources to the species that have one
        void applySources
        (
            const PtrList<scalarField>& sources,
            const scalar deltaT
        );

        //- Apply limited face fluxes (one per species) over deltaT, add
        //- them to alphaPhi and update the mixture
        void applyFluxes
        (
            const PtrList<surfaceScalarField>& F,
            const scalar deltaT
        );


public:

    //- Runtime type information
    ClassName("granularSpeciesTransport");


    // Constructors

        granularSpeciesTransport
        (
            granularMixture& mixture,
            const surfaceScalarField& phi
        );

        //- No copy construct
        granularSpeciesTransport(const granularSpeciesTransport&) = delete;


    // Member Functions

        //- Advance all species by one time step (uses the old-time fields)
        void solve();

        //- Species Courant number of the last step's fluxes for deltaT
        scalar CourantNumber() const;

        const surfaceScalarField& alphaPhi(const label i) const
        {
            return alphaPhis_[i];
        }

        const surfaceScalarField& rhoPhi() const { return rhoPhi_; }


        //- Limit face fluxes F (one per species, m3/s) so that over deltaT
        //- no species becomes negative and sum f_i does not exceed fMax,
        //- starting from the current fields.  Returns the number of cells
        //- where the packing limit acted, as -(n+1) if the strict fallback
        //- was needed.  Species not active carry no flux and are skipped.
        static label limitDrift
        (
            const granularMixture& mixture,
            PtrList<surfaceScalarField>& F,
            const scalar deltaT,
            const label nIter,
            const boolList& active
        );

};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
