"""The viewer's default layout: the stadium large, each robot's camera beside it, the minds'
state timelines and the referee's log below. A user can rearrange it; this is the first view."""

from __future__ import annotations

import rerun.blueprint as rrb


def replay_blueprint(robots: int, cameras: tuple[str, ...] = ("CameraTop", "CameraBottom"),
                     labels: tuple[str, ...] | None = None) -> rrb.Blueprint:
    """`labels`: how the robots are called in views' titles (entities stay r0, r1, ...)."""
    labels = labels or tuple(f"r{r}" for r in range(robots))
    stadium = rrb.Spatial3DView(
        origin="world", name="stadium",
        eye_controls=rrb.EyeControls3D(position=(0.0, -5.2, 4.6), look_target=(0.0, 0.0, 0.0), eye_up=(0, 0, 1)),
        line_grid=rrb.LineGrid3D(visible=False),
        background=[200, 205, 215])
    camera_views = []
    for r in range(robots):
        views = [rrb.Spatial2DView(origin=f"cameras/r{r}/{camera}", name=f"{labels[r]} {camera}") for camera in cameras]
        # one robot: its cameras one above the other; a team: one tab per camera and robot
        camera_views.extend(views if robots == 1 else [rrb.Tabs(*views)])
    minds = rrb.StateTimelineView(origin="/", contents=["+ robots/**", "+ game/**"], name="minds")
    errors = rrb.TimeSeriesView(origin="robots", contents="+ robots/**", name="belief vs truth (m)")
    log = rrb.TextLogView(origin="/", contents=["+ game/**", "+ robots/**"], name="referee and transitions")
    cams = rrb.Grid(*camera_views, grid_columns=1 if robots == 1 else 2)
    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Horizontal(stadium, cams, column_shares=[3, 2]),
            rrb.Horizontal(minds, rrb.Tabs(errors, log), column_shares=[3, 2]),
            row_shares=[3, 1]),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed"),
        collapse_panels=False,
    )
