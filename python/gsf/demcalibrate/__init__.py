"""DEM calibration with LIGGGHTS: small periodic cells measure the
coefficients the continuum needs (``python3 -m gsf.demcalibrate --help``).

Modules by job: ``material`` (the material file and its checks),
``liggghts`` (inputs, seeds, the run with progress), ``chute`` (the inclined
chute cell and its profiles), ``fit`` (mu(I), phi(I) with intervals),
``output`` (calibration.json, the granularProperties fragment, report.md
and its plots)."""
