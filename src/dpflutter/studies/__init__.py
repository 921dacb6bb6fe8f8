"""Studies on top of the analysis: convergence, parameter sweeps, layouts, execution."""
