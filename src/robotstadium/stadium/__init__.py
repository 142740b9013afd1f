"""The stadium: field, ball and Nao robots in MuJoCo, with the robot/world boundary.

MuJoCo's OpenGL backend is chosen by `mujoco_gl`, which the modules that import mujoco import
first; this package itself starts nothing.
"""
