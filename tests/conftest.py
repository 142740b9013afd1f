"""Shared test set-up."""

# The stadium chooses the headless OpenGL backend (EGL, then OSMesa); that must happen before any
# test module imports mujoco.
import robotstadium.stadium.mujoco_gl  # noqa: F401


import ast  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402


def _module_imports(path: Path) -> set[str]:
    """Every module a source file imports (absolute names), read from its syntax tree."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(Path(path).read_text())):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


@pytest.fixture
def module_imports():
    """The import-boundary tests' one reader of a file's imports."""
    return _module_imports
