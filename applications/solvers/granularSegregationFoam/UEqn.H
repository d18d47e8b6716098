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

Description
    Momentum predictor: bulk momentum, eq. (1), with the mass flux of the
    species step (rhoPhi) for consistent advection across the free surface

\*---------------------------------------------------------------------------*/

runState::setStage(runTime, "momentum predictor");

mixture.correctViscosity();

const surfaceScalarField muf("muf", mixture.muf());

fvVectorMatrix UEqn
(
    fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
  - fvm::laplacian(muf, U)
 ==
    fvOptions(rho, U)
);

if (mixture.viscousStress() == granularMixture::viscousStressType::full)
{
    UEqn -= fvc::div(muf*(mesh.Sf() & fvc::interpolate(dev2(T(fvc::grad(U))))));
}
else if
(
    mixture.viscousStress() == granularMixture::viscousStressType::fullCompact
)
{
    // The face gradient with its normal row from the two cells (snGrad):
    // the boundary faces of fvc::grad are already corrected this way
    surfaceTensorField gradUf(fvc::interpolate(fvc::grad(U)));
    const surfaceVectorField nf(mesh.Sf()/mesh.magSf());
    gradUf += nf*(fvc::snGrad(U) - (nf & gradUf));
    UEqn -= fvc::div(muf*(mesh.Sf() & dev2(T(gradUf))));
}
else if
(
    mixture.viscousStress() == granularMixture::viscousStressType::fullDivFree
)
{
    // div(mu (grad U)^T) = mu grad(div U) + (grad U) & grad(mu): the first
    // term is zero for a solenoidal velocity and is dropped; grad(mu) from
    // the face viscosity of the Laplacian
    UEqn -= (fvc::grad(U) & fvc::grad(muf));
}

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        recon.reconstruct
        (
            (
              - ghf*fvc::snGrad(rho)
              - fvc::snGrad(p_rgh)
            )*mesh.magSf()
        )
    );

    fvOptions.correct(U);
}
