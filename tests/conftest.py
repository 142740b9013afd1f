"""Shared test set-up."""

# The stadium chooses the headless OpenGL backend (EGL, then OSMesa); that must happen before any
# test module imports mujoco.
import robotstadium.stadium.mujoco_gl  # noqa: F401
