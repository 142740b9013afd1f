"""An oracle percept provider bound to a running stadium: truth plus noise, for behavior tests.

It answers like the vision does (`provider(frame, camera) -> Percepts | None`, a percept only
when the frame brings a new camera image) but reads the robot's and the ball's true positions
from `sim.truth()` and lets localization.oracle turn them into noisy percepts. Chosen through
`perception.providers.make_percept_provider(PerceptionConfig(provider="oracle"), oracle=...)`.
"""

from __future__ import annotations

from robotstadium.localization.oracle import OracleConfig, OraclePerceptProvider
from robotstadium.representations import Percepts, SensorFrame


class SimulationOracle:
    def __init__(self, sim, robot: int = 0, config: OracleConfig | None = None, seed: int = 0):
        self._sim, self._robot, self._seed = sim, robot, seed
        self._config = config
        self._oracles: dict[str, OraclePerceptProvider] = {}

    def __call__(self, frame: SensorFrame, camera: str = "CameraTop") -> Percepts | None:
        image = frame.images.get(camera)
        if image is None:
            return None
        if camera not in self._oracles:
            config = self._config if self._config is not None else OracleConfig(camera=camera)
            self._oracles[camera] = OraclePerceptProvider(config, seed=self._seed)
        truth = self._sim.truth()
        me = truth.robots[self._robot]
        return self._oracles[camera].percepts(
            image.time_s, (me.x_m, me.y_m, me.theta_rad), image.joint_angles_rad, (truth.ball.x_m, truth.ball.y_m),
            frame.inertial_roll_rad, frame.inertial_pitch_rad,
        )
