"""Where commands write: folders checked before any work, never mixed, files written whole.

- `check_folder` / `check_file`: an output that cannot be used (an existing file where a folder is
  wanted, a folder that cannot be written, a system folder such as /proc) is bad input naming the
  option and the path, before anything runs.
- `default_folder`: runs/<kind>-<time stamp>-<random suffix>, a new folder for every invocation.
- `prepare_folder`: a folder that already holds files is refused unless `overwrite` (which clears
  it first) or `resume` (which requires the manifest written at the start to match this run's).
- `atomic_path`, `write_text`, `write_bytes`: a file is written under a temporary name beside its
  target and renamed over it, so an interrupted write never leaves half a file.

Nothing here imports typer: every error is a `BadInput`.
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import shutil
import time
from pathlib import Path
from typing import Iterator, Mapping

from robotstadium.errors import BadInput

#: folders no result is ever written into (pseudo file systems, the system's own files)
SYSTEM_FOLDERS = tuple(Path(p) for p in ("/proc", "/sys", "/dev", "/etc", "/usr", "/bin", "/sbin", "/lib", "/boot"))
MANIFEST_NAME = "manifest.json"
#: a temporary file's name starts so (the target's suffix kept: matplotlib and imageio read it)
PARTIAL_PREFIX = ".partial-"


def _inside_system_folder(path: Path) -> Path | None:
    for system in SYSTEM_FOLDERS:
        if path == system or system in path.parents:
            return system
    return None


def _existing_ancestor(path: Path) -> Path:
    for candidate in (path, *path.parents):
        if candidate.exists():
            return candidate
    return Path("/")


def _check_place(path: Path, option: str, wanted: str) -> Path:
    """What a folder and a file share: not in a system folder; the nearest existing ancestor is a
    folder that can be written (the path itself, if it is a folder)."""
    resolved = path.expanduser().resolve()
    system = _inside_system_folder(resolved)
    if system is not None:
        raise BadInput(f"{option} {path}: inside the system folder {system}, where no results belong")
    if wanted == "folder" and resolved.exists() and not resolved.is_dir():
        raise BadInput(f"{option} {path}: exists and is a file, not a folder")
    if wanted == "file" and resolved.is_dir():
        raise BadInput(f"{option} {path}: is a folder, give a file name")
    ancestor = _existing_ancestor(resolved if wanted == "folder" else resolved.parent)
    if not ancestor.is_dir():
        raise BadInput(f"{option} {path}: {ancestor} is a file, not a folder")
    if not os.access(ancestor, os.W_OK | os.X_OK):
        raise BadInput(f"{option} {path}: the folder {ancestor} is not writable")
    return resolved


def check_folder(path: Path, option: str = "--out") -> Path:
    """`path` can be a results folder: BadInput (exit 2) naming the option and the path if not."""
    path = Path(path)
    _check_place(path, option, "folder")
    return path


def check_file(path: Path, option: str = "--out") -> Path:
    """`path` can be written as one file (it may exist: it is replaced whole)."""
    path = Path(path)
    _check_place(path, option, "file")
    if path.exists() and not os.access(path, os.W_OK):
        raise BadInput(f"{option} {path}: the file is not writable")
    return path


def default_folder(kind: str, root: Path = Path("runs")) -> Path:
    """A folder name no other invocation takes: runs/<kind>-YYYYmmdd-HHMMSS-<6 hex digits>."""
    return root / f"{kind}-{time.strftime('%Y%m%d-%H%M%S')}-{secrets.token_hex(3)}"


def _entries(path: Path) -> list[Path]:
    return sorted(path.iterdir()) if path.is_dir() else []


def read_manifest(path: Path) -> dict | None:
    file = Path(path) / MANIFEST_NAME
    if not file.exists():
        return None
    text = read_capped(file, 1 << 20, "--out")
    try:
        data = json.loads(text)
    except ValueError:
        raise BadInput(f"--out {path}: {MANIFEST_NAME} is not JSON") from None
    if not isinstance(data, dict):
        raise BadInput(f"--out {path}: {MANIFEST_NAME} is not a JSON object")
    return data


def manifest_differences(stored: Mapping, wanted: Mapping) -> list[str]:
    """'key: stored X, now Y' for every key whose value differs (a key only one side has, too)."""
    return [f"{key}: stored {stored.get(key)!r}, now {wanted.get(key)!r}"
            for key in sorted(set(stored) | set(wanted)) if stored.get(key) != wanted.get(key)]


def prepare_folder(path: Path, option: str = "--out", *, overwrite: bool = False, resume: bool = False,
                   manifest: Mapping | None = None) -> Path:
    """Make `path` ready for this run's results, or refuse (BadInput) before any work.

    An empty or new folder is used. A folder holding files needs `resume` (its manifest must equal
    `manifest`: the same experiment goes on) or `overwrite` (everything in it is deleted first).
    `manifest`, when given, is written at the start (atomically)."""
    path = check_folder(path, option)
    if resume and overwrite:
        raise BadInput(f"--resume and --overwrite contradict each other ({option} {path})")
    entries = [e for e in _entries(path) if not e.name.startswith(PARTIAL_PREFIX)]
    if entries and resume:
        stored = read_manifest(path)
        if manifest is not None:
            if stored is None:
                raise BadInput(f"--resume: {option} {path} has no {MANIFEST_NAME}, so it cannot be told to hold "
                               f"the same experiment; give another folder or --overwrite")
            differences = manifest_differences(stored, manifest)
            if differences:
                raise BadInput(f"--resume: {option} {path} holds another experiment ({'; '.join(differences)})")
    elif entries and not overwrite:
        names = ", ".join(e.name for e in entries[:4]) + (", ..." if len(entries) > 4 else "")
        raise BadInput(f"{option} {path} already holds results ({names}); give --overwrite to replace them, "
                       f"--resume to go on (where the command has it), or another folder")
    if overwrite and entries:
        _check_clearable(path, option)
        for entry in _entries(path):
            shutil.rmtree(entry) if entry.is_dir() and not entry.is_symlink() else entry.unlink()
    path.mkdir(parents=True, exist_ok=True)
    if manifest is not None and not (resume and read_manifest(path) is not None):
        write_text(path / MANIFEST_NAME, json.dumps(dict(manifest), indent=2, sort_keys=True) + "\n")
    return path


def _check_clearable(path: Path, option: str) -> None:
    """--overwrite deletes a results folder's files, never a folder that holds the user's work."""
    resolved = path.resolve()
    cwd, home = Path.cwd().resolve(), Path.home().resolve()
    if resolved == Path("/") or resolved == home or resolved == cwd or resolved in cwd.parents:
        raise BadInput(f"--overwrite: {option} {path} is the working, home or root folder (or holds it); "
                       f"it is not cleared; give a folder of results")
    for marker in (".git", "pyproject.toml", "src"):
        if (resolved / marker).exists():
            raise BadInput(f"--overwrite: {option} {path} holds {marker}, so it is not a results folder; "
                           f"it is not cleared")


def partial_name(path: Path) -> Path:
    """The temporary name `path` is written under: hidden, in the same folder, same suffix."""
    path = Path(path)
    return path.with_name(f"{PARTIAL_PREFIX}{os.getpid()}-{secrets.token_hex(2)}-{path.name}")


@contextlib.contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """Yields a temporary path to write; on success it is renamed to `path`, on failure removed."""
    path = Path(path)
    tmp = partial_name(path)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def write_text(path: Path, text: str) -> Path:
    with atomic_path(path) as tmp:
        tmp.write_text(text)
    return Path(path)


def write_bytes(path: Path, data: bytes) -> Path:
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return Path(path)


def write_json(path: Path, data: object) -> Path:
    return write_text(path, json.dumps(data, indent=2) + "\n")


def read_capped(path: Path, max_bytes: int, option: str) -> bytes:
    """At most `max_bytes` of `path` (one byte more is read to tell that it is longer: BadInput)."""
    try:
        with open(path, "rb") as fh:
            data = fh.read(max_bytes + 1)
    except FileNotFoundError:
        raise BadInput(f"{option} {path}: cannot read it: no such file") from None
    except IsADirectoryError:
        raise BadInput(f"{option} {path}: cannot read it: a folder, not a file") from None
    except OSError as exc:
        raise BadInput(f"{option} {path}: cannot read it ({exc.strerror or exc})") from None
    if len(data) > max_bytes:
        raise BadInput(f"{option} {path}: longer than {max_bytes} bytes, the most it can be")
    return data


__all__ = ["check_folder", "check_file", "default_folder", "prepare_folder", "read_manifest", "manifest_differences",
           "atomic_path", "partial_name", "write_text", "write_bytes", "write_json", "read_capped", "MANIFEST_NAME"]
