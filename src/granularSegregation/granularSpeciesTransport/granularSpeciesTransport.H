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
    Foam::granularSpeciesTransport

Description
    \brief Bounded, conservative solution of the species transport equations,
    eq. (2) of Christakis et al. (2002), for all species of a granularMixture.

    The transport owns the segregationFlux model (eqs. 3, 4a-4c) read from
    the mixture's segregationFlux dictionary.  One time step is split into
    two stages, each in flux form, so that the mass of every species changes
    only through boundary fluxes (closed domains: to round-off):

    1. Bulk advection (granularSpeciesTransportAdvect.C) as an N+1-phase
       problem (the N species and air): each phase's high-resolution flux
       (scheme div(phi,f), plus the optional free-surface compression flux of
       solidsCompression.H) is limited with MULES against its upwind flux
       (bounds 0 <= f_i <= fMax, air between 1 - fMax and 1),
       MULES::limitSum makes the corrections of all phases add up to zero so
       that the phase fluxes sum to phi.  Each species is updated with its
       upwind flux, then with its limited correction; the packing limiter
       (packingLimiter.H) on the corrections makes 0 <= f_i and f <= fMax
       exact, since MULES's iterated limiter is only approximately bounded
       (overshoots of 1e-7 were measured without it).

    2. Drift and diffusion (granularSpeciesTransportDrift.C): the advective
       drift flux phiDrift_i f_i of the segregationFlux model (shear-induced,
       percolation), with f_i interpolated by the scheme div(phiDrift,f) of
       fvSchemes, limitedCubic 1 if there is none (TVD: second order on
       smooth fields; Gauss upwind is the first-order choice), and the diffusion flux
       -D_i f_i grad f_i, the latter obtained from an implicit solve of
       \f[ (f_i - f_i^*)/\Delta t - \nabla\cdot(D_i f_{i,f} \nabla f_i)
           = -\nabla\cdot(\phi_{drift,i} f_i) \f]
       Both vanish on non-coupled boundaries and on faces next to empty cells
       (f < solidsThreshold).  The resulting face fluxes are limited by the
       packing limiter and applied explicitly.

    The net drift flux sum_i J_i is not forced to vanish: the paper does not
    require it, and the volume it moves is exchanged with air (the bulk flux
    phi stays divergence free).  Packing above fMax is prevented by the
    limiter, not by the model.

    The fluxes actually applied are stored as alphaPhi.<name> (volumetric,
    m3/s, averaged over the step) and give the bulk mass flux rhoPhi used by
    the momentum equation and the outflow totals of the granularDischarge
    function object, so the mass balance closes to round-off.

    A species that is absent (f_i = 0 in every cell and on every boundary,
    no source) is not transported: no fluxes are computed for it and it
    stays exactly zero, so absent species cost nothing.

    Time step (granularSpeciesTransportSolve.C): both stages are explicit in
    the fluxes, bounded for a species Courant number (advection + drift) up
    to 1.  Above maxSubCycleCo (default 1) the transport is sub-cycled, with
    a warning; alphaPhi is then the average over the sub-steps.

    Semi-implicit option (MULESCorr yes, granularSpeciesTransportSemiImplicit.C),
    after interFoam's semi-implicit MULES, for species Courant numbers above 1
    without sub-cycling:
    - advection: each species is predicted from the implicit upwind equation
      (Euler, an M-matrix for any step: f_i >= 0, and f <= fMax where phi is
      divergence free), applied in flux form with the matrix's face fluxes;
      the high-order corrections of the species and air are limited against
      the predicted fields by MULES::limitCorr (local extrema, bounds
      [0, fMax] and [1 - fMax, 1]), MULES::limitSum and the packing limiter,
      nSpeciesCorr times (each from the corrected fields).  Their face values
      are theta f_new + (1 - theta) f_old, theta = 1/(1 + crankNicolson)
      (0, the default: backward Euler as interFoam's MULESCorr; 1: centred);
    - drift: the drift flux phiDrift_i f_i enters the diffusion matrix as
      implicit upwind convection (column diagonally dominant: f_i >= 0 for
      any step) with its high-order correction deferred (evaluated on the
      latest iterate), so that a steady state is the explicit scheme's
      whatever the step; nDriftCorr re-solves update the correction and
      scale the drift by the packing limiter's factors where it acted, and
      the packing limiter bounds the applied fluxes.  The fluxes of the
      flux-form models (shearRateSegregation, shearRateDiffusion,
      grayThornton) stay explicit, bounded by the packing limiter only.
    The matrices are asymmetric: they are solved with the sub-dictionary
    semiImplicitSolver of the species' solver entry (default PBiCGStab, DILU,
    the species' tolerance, relTol 0).  The MULES corrections are limited
    more strongly as the step grows, so a transient front tends to the
    first-order implicit one: accuracy against the step is measured in
    validation/stability (report.md, "Semi-implicit transport").

    Sources of fvOptions for a species field (e.g. scalarFieldSource, used
    by the manufactured solutions of validation/verification) enter the
    implicit diffusion solve, so that a steady solution does not depend on
    the time step, and are then added explicitly (not in flux form: a
    source changes the species' mass by its integral).

Usage
    Controls in system/fvSolution, read once per time step from the solver
    dictionary of the first species (one "f\..*" entry covers them all;
    nLimiterIter is read per field by MULES itself):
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
            nDriftLimiterIter 20;       // packing limiter
            maxSubCycleCo   1;          // sub-cycle above this Courant no.
                                        // (semi-implicit: no default)
            maxSubCycles    100;        // more is a fatal error
            MULESCorr       no;         // semi-implicit transport
            nSpeciesCorr    1;          // its advection corrections
            crankNicolson   0;          // their off-centring (0: Euler)
            nDriftCorr      3;          // its drift re-solves
            semiImplicitSolver          // its asymmetric matrices
            {
                solver          PBiCGStab;
                preconditioner  DILU;
                tolerance       1e-12;  // default: the species' tolerance
                relTol          0;
            }
        }
    }
    \endverbatim

SourceFiles
    granularSpeciesTransport.C
    granularSpeciesTransportAdvect.C
    granularSpeciesTransportDrift.C
    granularSpeciesTransportSemiImplicit.C
    granularSpeciesTransportSolve.C
    solidsCompression.C

\*---------------------------------------------------------------------------*/

#ifndef granularSpeciesTransport_H
#define granularSpeciesTransport_H

#include "granularMixture.H"
#include "segregationFlux.H"
#include "packingLimiter.H"
#include "fvMatrices.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class granularSpeciesTransport Declaration
\*---------------------------------------------------------------------------*/

class granularSpeciesTransport
{
public:

    //- The transport's controls (system/fvSolution), read in one place
    struct controls
    {
        //- MULES limiter iterations (read again per field by MULES)
        label nLimiterIter;

        //- Free-surface compression coefficient (0: off)
        scalar cAlpha;

        //- Solids fraction of a full bed: compression acts below it
        scalar fCompression;

        //- Species Courant number above which the step is sub-cycled
        scalar maxSubCycleCo;

        //- Most sub-cycles of a step (more: the time step is far above
        //- the transport's limit, a fatal error)
        label maxSubCycles;

        //- Semi-implicit transport (MULESCorr, as interFoam): implicit
        //- upwind predictors of advection and drift, then the explicit
        //- high-order corrections limited by MULES and the packing limiter;
        //- bounded at any species Courant number, no sub-cycling unless
        //- maxSubCycleCo is given
        bool semiImplicit;

        //- Explicit transport: stages of the strong-stability-preserving
        //- second-order Runge-Kutta scheme SSPRK(s,2) (timeScheme SSPRK2,
        //- nStages s >= 2; Shu and Osher 1988, Spiteri and Ruuth 2002):
        //- s explicit steps of h = dt/(s - 1) from f^n to f_s, then
        //- f^n+1 = f^n/s + (s - 1) f_s/s.  Each stage is the bounded
        //- explicit step at its Courant number Co/(s - 1), so the step is
        //- bounded up to Co = s - 1 (the SSP coefficient) at s/(s - 1)
        //- stages per unit Courant number; the applied flux is the mean of
        //- the stages' fluxes: conservative.  Second order in time for the
        //- advection and the drift (the implicit diffusion stays first
        //- order).  1: Euler (timeScheme Euler, the default)
        label nStages;

        //- Semi-implicit: off-centring of the high-order corrections'
        //- face values, as OpenFOAM's CrankNicolson ddt scheme (1: centred,
        //- second order in time; 0: backward Euler, interFoam's MULESCorr)
        scalar crankNicolson;

        //- Semi-implicit advection: limited high-order corrections, each
        //- from the corrected fields (interFoam's nAlphaCorr)
        label nSpeciesCorr;

        //- Semi-implicit drift: re-solves with the drift scaled by the
        //- packing limiter's factors (0: the limiter only)
        label nDriftCorr;

        //- Solver of the asymmetric species matrices of the semi-implicit
        //- transport (sub-dictionary semiImplicitSolver; PBiCGStab with
        //- DILU, the species' tolerance, relTol 0 by default)
        dictionary semiImplicitSolver;

        //- Packing limiter controls (nDriftLimiterIter)
        packingLimiter::control limiter;

        //- fvSchemes names a scheme div(phiDrift,f) for the drift faces
        //- (else limitedCubic 1)
        bool driftScheme;

        //- Read from the solver dictionary of the species fields and the
        //- schemes of mesh; fMax is fCompression's default and bound
        controls(const fvMesh& mesh, const word& fieldName, const scalar fMax);
    };


private:

    // Private Data

        granularMixture& mixture_;

        const fvMesh& mesh_;

        //- Bulk volumetric flux
        const surfaceScalarField& phi_;

        //- Segregation (drift) flux model
        autoPtr<segregationFlux> segregation_;

        //- Read count of the mixture's dictionary the model was built from
        label segregationReadIndex_;

        //- Controls of the current step
        controls controls_;

        //- Air fraction 1 - f, as a phase for MULES
        volScalarField air_;

        //- Species fluxes applied in the last step [m3/s]
        PtrList<surfaceScalarField> alphaPhis_;

        //- Bulk mass flux consistent with the species fluxes [kg/s]
        surfaceScalarField rhoPhi_;

        //- Per cell: max over species of sum_faces |phi + phiDrift_i|
        scalarField sumPhiMax_;

        //- What the packing limiter did in the last step's stages
        packingLimiter::result advectLimited_;
        packingLimiter::result driftLimited_;

        //- The sub-cycling warning was given
        bool subCycleWarned_;

        //- Species present this step: some f_i > 0 inside or on a
        //- boundary, or a source; absent ones are skipped (they cost
        //- nothing and stay zero exactly)
        boolList present_;


    // Private Member Functions

        // Stages (granularSpeciesTransportAdvect.C, ...Drift.C)

            //- Bulk advection stage over deltaT
            void advect(const scalar deltaT);

            //- Semi-implicit bulk advection over deltaT: the implicit
            //- upwind predictor of each species, then nSpeciesCorr limited
            //- high-order corrections (granularSpeciesTransportSemiImplicit.C)
            void advectSemiImplicit(const scalar deltaT);

            //- High-order advective fluxes (scheme div(phi,f), plus the
            //- free-surface compression) of the species fields fs and air
            //- (last); zero for absent species (granularSpeciesTransportAdvect.C)
            PtrList<surfaceScalarField> highOrderFluxes
            (
                const UPtrList<const volScalarField>& fs,
                const volScalarField& air
            ) const;

            //- Semi-implicit drift's predictor matrix term: implicit upwind
            //- convection of fi by the drift flux phiD
            //- (granularSpeciesTransportSemiImplicit.C)
            tmp<fvScalarMatrix> driftMatrix
            (
                const surfaceScalarField& phiD,
                const volScalarField& fi
            ) const;

            //- Semi-implicit drift and diffusion of the species with a
            //- drift flux phiDs (the others: not set), adding to F (their
            //- explicit flux-form part); limited by the packing limiter,
            //- with up to nDriftCorr re-solves in which the drift is scaled
            //- by the limiter's factors (granularSpeciesTransportSemiImplicit.C)
            packingLimiter::result semiImplicitDrift
            (
                PtrList<surfaceScalarField>& F,
                const PtrList<surfaceScalarField>& phiDs,
                const PtrList<scalarField>& sources,
                const surfaceScalarField& bed,
                const scalar deltaT
            );

            //- High-order drift flux of fi by phiD: the scheme
            //- div(phiDrift,f) of fvSchemes, limitedCubic 1 if there is
            //- none (granularSpeciesTransportSemiImplicit.C)
            tmp<surfaceScalarField> driftFlux
            (
                const surfaceScalarField& phiD,
                const volScalarField& fi
            ) const;

            //- Drift and diffusion stage over deltaT
            void driftAndDiffuse(const scalar deltaT);

            //- One species step from the current fields: advect and
            //- driftAndDiffuse (Euler), or the stages of SSPRK(s,2) and
            //- their combination
            void step(const scalar deltaT);


        // Time step (granularSpeciesTransportSolve.C)

            //- Re-create the segregation model if the mixture's dictionary
            //- was re-read since it was built
            void updateSegregation();

            //- Sub-steps for the species Courant number (the bulk flux,
            //- given as sum |phi| per cell, and the last step's drift) to
            //- stay below maxSubCycleCo
            label nSubCycles
            (
                const scalar deltaT,
                const scalarField& sumPhi
            ) const;

            //- The step in nSub sub-steps (sumPhi: sum |phi| per cell);
            //- alphaPhi the average
            void subCycle
            (
                const label nSub,
                const scalar deltaT,
                const scalarField& sumPhi
            );

            //- Log the limiter's activity and the species' bounds
            void report() const;


        // Shared by the stages (granularSpeciesTransport.C)

            //- Update present_
            void findPresent();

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

            //- Limit face fluxes (one per species) with the packing limiter
            packingLimiter::result limit
            (
                PtrList<surfaceScalarField>& F,
                const scalar deltaT
            ) const;


public:

    //- Runtime type information
    ClassName("granularSpeciesTransport");


    // Constructors

        //- Construct for the mixture's species, carried by phi; builds the
        //- segregationFlux model of the mixture's dictionary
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

        //- The segregation (drift) flux model
        const segregationFlux& segregation() const { return *segregation_; }

        const surfaceScalarField& alphaPhi(const label i) const
        {
            return alphaPhis_[i];
        }

        const surfaceScalarField& rhoPhi() const { return rhoPhi_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Sum over faces of |flux| per cell, added to sumPhi
void addMagSum(const surfaceScalarField& F, scalarField& sumPhi);

//- Net outflow of the face flux F per cell [F's units]: the sums of
//- fvc::surfaceIntegrate in its order (bitwise the same before its division
//- by the cell volume), without its volField and boundary evaluation
void netOutflow(const surfaceScalarField& F, scalarField& sumF);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
