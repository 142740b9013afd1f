"""gamecontroller stage."""
