"""Python helpers of granularSegregationFoam: write and run OpenFOAM cases,
read fields and function-object output.  Standard library and numpy only."""
