"""Is this file a whole Rerun recording? Checked before a viewer is started on it, so that a
missing, cut-off or foreign file gets a one-line answer instead of an empty viewer."""

from __future__ import annotations

import warnings
from pathlib import Path


class NotARecording(ValueError):
    """The file cannot be replayed; the message names it and says why."""


def check_recording(path: Path) -> dict:
    """Reads the file's table of contents (and, for a file without one, every chunk).
    Returns {"application_id", "recording_id", "chunks"}; raises NotARecording."""
    from rerun.chunk import RrdReader

    path = Path(path)
    if not path.exists():
        raise NotARecording(f"{path}: no such file")
    if not path.is_file():
        raise NotARecording(f"{path}: not a file")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            reader = RrdReader(path)
            recordings = reader.recordings()
        except (RuntimeError, ValueError, OSError) as exc:
            raise NotARecording(f"{path}: not a Rerun recording, or cut off ({_short(exc)})") from None
    no_footer = any("no footer" in str(w.message) for w in caught)
    if not recordings:
        raise NotARecording(f"{path}: a Rerun file without a recording in it")
    entry = recordings[0]
    if no_footer:
        # A recording is closed with a footer; without it, the writer was stopped before the end.
        raise NotARecording(f"{path}: cut off (the recording has no end: was its run killed?); "
                            f"`rerun {path}` still shows what is there")
    try:
        chunks = len(reader.store(store=entry))
    except (RuntimeError, ValueError) as exc:
        raise NotARecording(f"{path}: damaged ({_short(exc)})") from None
    return {"application_id": entry.application_id, "recording_id": entry.recording_id, "chunks": chunks}


def _short(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return text[-1] if text else type(exc).__name__
