"""robotstadium: a humanoid (Nao) soccer player and the MuJoCo stadium it plays in."""

__version__ = "0.1.0"
