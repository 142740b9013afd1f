"""MuJoCo's headless OpenGL backend, chosen before mujoco is first imported (it reads MUJOCO_GL
then). Every stadium module that imports mujoco imports this first; importing the stadium
package, or a command that renders nothing, starts no OpenGL probe."""

from robotstadium.stadium.rendering import choose_backend as _choose_backend

try:
    _choose_backend()
except Exception as _exc:  # rendering may be unneeded (physics only); report when a camera is used
    BACKEND_ERROR: Exception | None = _exc
else:
    BACKEND_ERROR = None
