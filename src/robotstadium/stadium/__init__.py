"""The stadium: field, ball and Nao robots in MuJoCo, with the robot/world boundary.

The OpenGL backend must be chosen before MuJoCo is imported, so it happens here.
"""

from robotstadium.stadium.rendering import choose_backend as _choose_backend

try:
    _choose_backend()
except Exception as _exc:  # rendering may be unneeded (physics only); report when a camera is used
    _BACKEND_ERROR: Exception | None = _exc
else:
    _BACKEND_ERROR = None
