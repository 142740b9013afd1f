"""Tools that need the stadium: calibration and benchmarks (never imported by the player)."""
