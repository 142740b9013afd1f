"""Replays: what happened in a run or a match, as a Rerun recording to scrub through.

    scene.py        the stadium's compiled MJCF as Rerun shapes, each body's pose per frame
    columns.py      rows buffered and sent as columns (one call per entity, not per row)
    minds.py        what each robot's software knew and did, as small picklable snapshots
    recorder.py     the hook the episode and match loops call each tick
    layout.py       the viewer's default layout
    files.py        checks that a file is a whole Rerun recording
    live_viewer.py  MuJoCo's interactive viewer beside a running simulation
"""
