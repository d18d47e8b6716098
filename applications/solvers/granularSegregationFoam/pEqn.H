// Pressure corrector (p_rgh formulation, as interFoam); with
// PIMPLE { consistent yes; } the SIMPLEC form of pimpleFoam: the pressure
// equation uses 1/(A - H1) instead of 1/A, which keeps the pressure-velocity
// coupling well conditioned where the viscous number mu dt/(rho dx^2) is large
// (capped mu(I) viscosity in static zones)
{
    volScalarField rAU("rAU", 1.0/UEqn.A());
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p_rgh));
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + fvc::interpolate(rho*rAU)*fvc::ddtCorr(U, phi)
    );

    if (p_rgh.needReference())
    {
        adjustPhi(phiHbyA, U, p_rgh);
    }

    tmp<volScalarField> rAtU(rAU);

    if (pimple.consistent())
    {
        rAtU = 1.0/max(1.0/rAU - UEqn.H1(), 0.1/rAU);

        const surfaceScalarField snGradp(fvc::snGrad(p_rgh)*mesh.magSf());
        phiHbyA += fvc::interpolate(rAtU() - rAU)*snGradp;
        HbyA -= (rAU - rAtU())*recon.reconstruct(snGradp);
    }

    surfaceScalarField rAUf("rAUf", fvc::interpolate(rAtU()));

    surfaceScalarField phig(-ghf*fvc::snGrad(rho)*rAUf*mesh.magSf());

    phiHbyA += phig;

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p_rgh, U, phiHbyA, rAUf);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAUf, p_rgh) == fvc::div(phiHbyA)
        );

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA + rAtU()*recon.reconstruct((phig - p_rghEqn.flux())/rAUf);
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    #include "continuityErrs.H"

    p == p_rgh + rho*gh;

    #include "setPressureLevel.H"
}
