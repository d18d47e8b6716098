// Adjust the time step for both the bulk Courant number (maxCo) and the
// species Courant number of advection + drift (maxSpeciesCo); reduction is
// immediate, increase damped (as interFoam)
if (adjustTimeStep)
{
    maxSpeciesCo =
        runTime.controlDict().getOrDefault<scalar>("maxSpeciesCo", maxCo);

    const scalar speciesCoNum = species.CourantNumber();

    Info<< "Species Courant Number max: " << speciesCoNum << endl;

    const scalar maxDeltaTFact =
        min(maxCo/(CoNum + SMALL), maxSpeciesCo/(speciesCoNum + SMALL));

    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    runTime.setDeltaT(min(deltaTFact*runTime.deltaTValue(), maxDeltaT));

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
