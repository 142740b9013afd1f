"""stadium stage."""
