// Species transport (eq. 2) for all species and the mixture update
// (rho_b, f); the viscosity follows in UEqn.H
{
    species.solve();
}
