"""behavior stage."""
