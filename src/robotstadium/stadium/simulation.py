"""The stadium as the robots experience it: `reset`, then `step(commands) -> frames`, 10 ms a tick.

What crosses from here to a player is only a `SensorFrame`; what comes back is only an
`ActuatorCommand`. Ground truth leaves through `truth()`, meant for the referee, the evaluation
and the tests. Perturbations of the model (masses, friction, gains) are drawn from the reset seed
when the configuration asks for them; the players' controllers never see them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from dataclasses import field as dc_field

import robotstadium.stadium.mujoco_gl  # noqa: F401  (the OpenGL backend, before mujoco)
import mujoco
import numpy as np

from robotstadium import kinematics, nao
from robotstadium.representations import ActuatorCommand, CameraImage, SensorFrame
from robotstadium.stadium import tick_kernels as kernels
from robotstadium.stadium import world
from robotstadium.stadium.contacts import ContactWatch
from robotstadium.stadium.camera_render import RobotCameraRenderer, sized_renderer
from robotstadium.stadium.rendering import choose_backend
from robotstadium.stadium.truth import RobotTruth, WorldTruth, quat_to_rpy, read_truth

#: joint targets this far beyond the limits are rounding, not a bad command
_LOWER_OK = nao.JOINT_LOWER_RAD - 1e-6
_UPPER_OK = nao.JOINT_UPPER_RAD + 1e-6


class PhysicsError(RuntimeError):
    """The physics became unstable (NaN or MuJoCo's bad-acceleration warning)."""


@dataclass(frozen=True)
class Perturbation:
    mass_fraction: float = 0.10  # each link's mass scaled by 1 +- this
    foot_friction_range: tuple[float, float] = (0.7, 1.2)
    gain_fraction: float = 0.20  # each servo's kp scaled by 1 +- this


@dataclass(frozen=True)
class StadiumConfig:
    world: world.WorldConfig = dc_field(default_factory=world.WorldConfig)
    control_timestep_s: float = nao.CONTROL_PERIOD_S
    camera_fps: float = nao.CAMERA_FPS
    camera_width_px: int = nao.CAMERA_WIDTH_PX
    camera_height_px: int = nao.CAMERA_HEIGHT_PX
    perturbation: Perturbation | None = None  # None: the nominal model
    gyro_noise_radps: float = 0.002
    accelerometer_noise_mps2: float = 0.02

    @staticmethod
    def for_robots(robot_count: int, **kw) -> "StadiumConfig":
        return StadiumConfig(world=world.WorldConfig(robot_count=robot_count), **kw)


@dataclass(frozen=True)
class Placement:
    x_m: float
    y_m: float
    theta_rad: float = 0.0
    lying: str | None = None  # None, "front" (face down) or "back" (face up)


def overview_camera() -> mujoco.MjvCamera:
    """A spectator's view of the whole field from above its -y touch line (videos, viewer)."""
    camera = mujoco.MjvCamera()
    camera.lookat[:] = (0, 0, 0)
    camera.distance, camera.azimuth, camera.elevation = 7.8, 90.0, -55.0
    return camera


class Simulation:
    def __init__(self, config: StadiumConfig | None = None, robot_count: int | None = None):
        if config is None:
            config = StadiumConfig()
        if robot_count is not None:
            config = replace(config, world=replace(config.world, robot_count=robot_count))
        self.config = config
        self.robot_count = config.world.robot_count
        self.model = world.build_model(config.world)
        self.data = mujoco.MjData(self.model)
        # views into MjData's own memory, read every tick (each attribute access builds a new view)
        self._qpos = self.data.qpos
        self._badqacc = self.data.warning[mujoco.mjtWarning.mjWARN_BADQACC]
        self.substeps = int(round(config.control_timestep_s / self.model.opt.timestep))
        self._dt = self.model.opt.timestep
        self._max_delta = nao.JOINT_MAX_SPEED_RADPS * self._dt
        self._index_model()
        self.contacts = ContactWatch(self.model)
        self._nominal = (self.model.body_mass.copy(), self.model.body_inertia.copy(),
                         self.model.geom_friction.copy(), self.model.actuator_gainprm.copy())
        self._forces_on = True  # the torsos' applied forces may be non-zero (the next substep clears them)
        self._renderer: RobotCameraRenderer | None = None
        self._overview: dict[tuple[int, int], mujoco.Renderer] = {}
        self.rng = np.random.default_rng(0)
        self.reset(0)

    # --- indices into MuJoCo's arrays ----------------------------------------------------------
    def _index_model(self) -> None:
        m = self.model

        def sid(name: str) -> int:
            i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, name)
            if i < 0:
                raise KeyError(name)
            return int(m.sensor_adr[i])

        self._act = np.array([[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"r{r}_{n}") for n in nao.JOINT_NAMES]
                              for r in range(self.robot_count)])
        jid = [[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"r{r}_{n}") for n in nao.JOINT_NAMES + ("RHipYawPitch",)]
               for r in range(self.robot_count)]
        self._qadr = np.array([[m.jnt_qposadr[j] for j in row] for row in jid])
        self._root_q = np.array([m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"r{r}_root")]
                                 for r in range(self.robot_count)])
        self._root_v = np.array([m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"r{r}_root")]
                                 for r in range(self.robot_count)])
        self._torso_body = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"r{r}_torso") for r in range(self.robot_count)])
        self._ball_q = int(m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "ball_free")])
        self._ball_v = int(m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "ball_free")])
        self._s_acc = [sid(f"r{r}_accelerometer") for r in range(self.robot_count)]
        self._s_gyro = [sid(f"r{r}_gyro") for r in range(self.robot_count)]
        self._s_quat = [sid(f"r{r}_inertial") for r in range(self.robot_count)]
        self._s_joint = np.array([[sid(f"r{r}_{n}_sensor") for n in nao.JOINT_NAMES] for r in range(self.robot_count)])
        self._s_fsr = np.array([[sid(f"r{r}_{n}") for n in nao.FSR_NAMES] for r in range(self.robot_count)])
        self._s_acc_idx = np.array([[a + i for i in range(3)] for a in self._s_acc])
        self._s_gyro_idx = np.array([[a + i for i in range(3)] for a in self._s_gyro])
        self._s_quat_idx = np.array([[a + i for i in range(4)] for a in self._s_quat])
        self._kp = np.array([m.actuator_gainprm[a, 0] for a in self._act.ravel()]).reshape(self._act.shape)
        self._kv = -np.array([m.actuator_biasprm[a, 2] for a in self._act.ravel()]).reshape(self._act.shape)
        self._foot_geoms = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"r{r}_{s}Foot_sole")
                            for r in range(self.robot_count) for s in "LR"]
        self._sole_geoms = frozenset(self._foot_geoms)
        self._carpet_geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "green_carpet")
        self._robot_bodies = [
            [b for b in range(m.nbody) if (mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b) or "").startswith(f"r{r}_")]
            for r in range(self.robot_count)
        ]
        self.geom_labels = np.array(world.geom_labels(m), dtype=np.uint8)

    # --- reset ---------------------------------------------------------------------------------
    def reset(self, seed: int, placements: list[Placement] | None = None, ball_xy_m: tuple[float, float] = (0.0, 0.0),
              joint_angles_rad: np.ndarray | None = None) -> list[SensorFrame]:
        from robotstadium.nao import STAND_POSE_RAD  # the default stance, a plain array

        field_cfg = self.config.world.field
        placements = placements or [Placement(-1.0 - 0.5 * i, 0.0, 0.0) for i in range(self.robot_count)]
        if len(placements) != self.robot_count:
            raise ValueError(f"{len(placements)} placements for {self.robot_count} robots")
        for p in placements:
            for v in (p.x_m, p.y_m, p.theta_rad):
                if not math.isfinite(v):
                    raise ValueError(f"placement value {v} is not finite")
            if not field_cfg.inside_carpet(p.x_m, p.y_m):
                raise ValueError(f"placement ({p.x_m:.2f}, {p.y_m:.2f}) m is outside the carpet "
                                 f"({field_cfg.carpet_length_m} x {field_cfg.carpet_width_m} m)")
            if p.lying not in (None, "front", "back"):
                raise ValueError(f"lying must be 'front' or 'back', got {p.lying!r}")
        if not field_cfg.inside_carpet(*ball_xy_m):
            raise ValueError(f"ball position ({ball_xy_m[0]:.2f}, {ball_xy_m[1]:.2f}) m is outside the carpet")
        q0 = STAND_POSE_RAD if joint_angles_rad is None else np.asarray(joint_angles_rad, float)
        self._check_targets(0, q0)
        self.rng = np.random.default_rng(seed)
        self._apply_perturbation(seed)
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        sole_z = min(t[2, 3] for t in kinematics.sole_transforms(q0).values())
        for r, p in enumerate(placements):
            d.qpos[self._qadr[r, :-1]] = q0
            d.qpos[self._qadr[r, -1]] = q0[nao.JOINT_INDEX["LHipYawPitch"]]
            yaw = np.array([math.cos(p.theta_rad / 2), 0, 0, math.sin(p.theta_rad / 2)])
            z = -sole_z + 0.0005
            quat = yaw
            if p.lying is not None:
                pitch = math.pi / 2 if p.lying == "front" else -math.pi / 2
                tilt = np.array([math.cos(pitch / 2), 0, math.sin(pitch / 2), 0])
                quat = np.empty(4)
                mujoco.mju_mulQuat(quat, yaw, tilt)
                z = 0.09
            d.qpos[self._root_q[r]: self._root_q[r] + 3] = (p.x_m, p.y_m, z)
            d.qpos[self._root_q[r] + 3: self._root_q[r] + 7] = quat
            d.ctrl[self._act[r]] = q0
        d.qpos[self._ball_q: self._ball_q + 3] = (*ball_xy_m, field_cfg.ball.radius_m)
        d.qpos[self._ball_q + 3: self._ball_q + 7] = (1, 0, 0, 0)
        mujoco.mj_forward(m, d)
        self.time_s = 0.0
        self.contacts.reset()
        self._ctrl_target = np.tile(q0, (self.robot_count, 1))
        self._stiffness = np.ones((self.robot_count, nao.JOINT_COUNT))
        self._set_gains(self._stiffness)
        self._pushes: list[tuple[int, np.ndarray, float]] = []
        self._cam_due = np.zeros((self.robot_count, len(nao.CAMERA_NAMES)))
        self._inbox: list[list[bytes]] = [[] for _ in range(self.robot_count)]
        self.outbox: list[tuple[int, bytes]] = []
        self._warnings = self._badqacc.number
        idle = ActuatorCommand(np.zeros(nao.JOINT_COUNT), np.zeros(nao.JOINT_COUNT), ())
        return self._frames([idle] * self.robot_count)

    def _apply_perturbation(self, seed: int) -> None:
        m = self.model
        mass, inertia, friction, gain = self._nominal
        m.body_mass[:], m.body_inertia[:], m.geom_friction[:], m.actuator_gainprm[:] = mass, inertia, friction, gain
        pert = self.config.perturbation
        if pert is None:
            self._kp = gain[self._act, 0].copy()
            return
        rng = np.random.default_rng([seed, 7])  # its own stream: sensor noise stays as without it
        for bodies in self._robot_bodies:
            scale = 1.0 + rng.uniform(-pert.mass_fraction, pert.mass_fraction, len(bodies))
            m.body_mass[bodies] = mass[bodies] * scale
            m.body_inertia[bodies] = inertia[bodies] * scale[:, None]
        for g in self._foot_geoms:
            m.geom_friction[g, 0] = rng.uniform(*pert.foot_friction_range)
        self._kp = gain[self._act, 0] * (1.0 + rng.uniform(-pert.gain_fraction, pert.gain_fraction, self._act.shape))

    # --- one control tick ----------------------------------------------------------------------
    def _check_targets(self, robot: int, q: np.ndarray) -> None:
        if q.shape != (nao.JOINT_COUNT,):
            raise ValueError(f"robot {robot}: joint target array has shape {q.shape}, expected ({nao.JOINT_COUNT},)")
        bad = ~np.isfinite(q) | (q < nao.JOINT_LOWER_RAD - 1e-6) | (q > nao.JOINT_UPPER_RAD + 1e-6)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise ValueError(
                f"robot {robot}: target {float(q[i])!r} rad for {nao.JOINT_NAMES[i]} is outside "
                f"[{nao.JOINT_LOWER_RAD[i]:.4f}, {nao.JOINT_UPPER_RAD[i]:.4f}] or not a number"
            )

    def _set_gains(self, stiffness: np.ndarray) -> None:
        kp = self._kp * stiffness
        kv = self._kv * stiffness
        m = self.model
        m.actuator_gainprm[self._act, 0] = kp
        m.actuator_biasprm[self._act, 1] = -kp
        m.actuator_biasprm[self._act, 2] = -kv

    def step(self, commands: list[ActuatorCommand]) -> list[SensorFrame]:
        if len(commands) != self.robot_count:
            raise ValueError(f"{len(commands)} commands for {self.robot_count} robots")
        for r, c in enumerate(commands):
            if c.joint_targets_rad.shape != (nao.JOINT_COUNT,):
                self._check_targets(r, c.joint_targets_rad)  # names the bad shape
            if c.stiffness.shape != (nao.JOINT_COUNT,):
                raise ValueError(f"robot {r}: stiffness must be {nao.JOINT_COUNT} values in [0, 1]")
            for cam in c.cameras:
                if cam not in nao.CAMERA_NAMES:
                    raise ValueError(f"robot {r}: unknown camera {cam!r}")
            if c.send:
                self.outbox.extend((r, b) for b in c.send)
        desired = np.array([c.joint_targets_rad for c in commands])  # shapes checked above: np.stack's work
        stiffness = np.array([c.stiffness for c in commands])
        # all robots checked at once (compiled: NumPy's calls cost more than the work on 21 joints);
        # the robot and the value are named only when one is bad
        flags = kernels.check_commands(desired, stiffness, self._stiffness, self._ctrl_target, _LOWER_OK, _UPPER_OK,
                                       self._max_delta, bool(self._pushes))
        if flags & kernels.BAD_TARGET:
            for r in range(self.robot_count):
                self._check_targets(r, desired[r])
        if flags & kernels.BAD_STIFFNESS:
            r = int(np.flatnonzero(~((stiffness >= 0.0) & (stiffness <= 1.0)).all(axis=1))[0])
            raise ValueError(f"robot {r}: stiffness must be {nao.JOINT_COUNT} values in [0, 1]")
        if flags & kernels.STIFFNESS_CHANGED:
            self._stiffness = stiffness
            self._set_gains(stiffness)
        m, d = self.model, self.data
        dt = self._dt
        steady = bool(flags & kernels.STEADY)
        if steady:
            self._ctrl_target = desired.copy()  # reached within the first substep: one call for all
            d.ctrl[self._act] = self._ctrl_target
        else:
            # the servo boards move their set-point no faster than the motor's speed limit
            ramp = np.empty((self.substeps, *desired.shape))
            kernels.ramp_set_points(self._ctrl_target, desired, self._max_delta, ramp)
            self._ctrl_target = ramp[-1].copy()
        watch = self.contacts.begin_tick(d)
        for k in range(self.substeps):
            if not steady:
                d.ctrl[self._act] = ramp[k]
                if self._pushes or self._forces_on:  # else nothing pushes and the forces were cleared
                    self._apply_pushes(dt)
            mujoco.mj_step(m, d)
            if watch:
                self.contacts.observe(d, self.time_s + (k + 1) * dt)
        self.contacts.end_tick()
        self.time_s += self.substeps * dt
        self._check_stable()
        return self._frames(commands)

    def _check_stable(self) -> None:
        n = self._badqacc.number
        if n != self._warnings or not kernels.all_finite(self._qpos):
            self._warnings = n
            raise PhysicsError(f"physics became unstable at t = {self.time_s:.3f} s (NaN or bad acceleration)")

    # --- what the robot senses -----------------------------------------------------------------
    def _frames(self, commands: list[ActuatorCommand]) -> list[SensorFrame]:
        """Every robot's sensor frame, the arrays read for all robots at once."""
        sd = self.data.sensordata
        n = self.robot_count
        q_all = sd[self._s_joint]
        acc_all = (sd[self._s_acc_idx] + self.rng.normal(0, self.config.accelerometer_noise_mps2, (n, 3))).clip(
            -nao.ACCELEROMETER_RANGE_MPS2, nao.ACCELEROMETER_RANGE_MPS2)
        gyro_all = (sd[self._s_gyro_idx] + self.rng.normal(0, self.config.gyro_noise_radps, (n, 3))).clip(
            -nao.GYRO_RANGE_RADPS, nao.GYRO_RANGE_RADPS)
        fsr_all = sd[self._s_fsr].clip(0.0, nao.FSR_MAX_N)
        quats = sd[self._s_quat_idx].tolist()
        frames = []
        for r in range(n):
            q = q_all[r]
            roll, pitch, _ = quat_to_rpy(quats[r])
            images = {}
            for k, cam in enumerate(nao.CAMERA_NAMES):
                if cam in commands[r].cameras and self.time_s + 1e-9 >= self._cam_due[r, k]:
                    images[cam] = CameraImage(cam, self.render_camera(r, cam), self.time_s, q)
                    # frames on a fixed 1/fps grid (10 ms ticks meet a 33.3 ms period unevenly; on
                    # average the camera keeps its rate), never a burst after the camera was off
                    period = 1.0 / self.config.camera_fps
                    self._cam_due[r, k] = max(self._cam_due[r, k] + period,
                                              self.time_s + period - self.config.control_timestep_s) - 1e-9
            received, self._inbox[r] = tuple(self._inbox[r]), []
            frames.append(SensorFrame(self.time_s, q, acc_all[r], gyro_all[r], roll, pitch, fsr_all[r], images, received))
        return frames

    def render_camera(self, robot: int, camera: str = "CameraTop", segmentation: bool = False) -> np.ndarray:
        """The robot's camera image (RGB uint8), or the per-pixel class (index into world.LABELS)."""
        if self._renderer is None:
            choose_backend()
            self._renderer = RobotCameraRenderer(self.model, self.config.camera_height_px, self.config.camera_width_px)
        if not segmentation:
            return self._renderer.render(self.data, f"r{robot}_{camera}")
        seg = self._renderer.render(self.data, f"r{robot}_{camera}", segmentation=True)
        ids, types = seg[:, :, 0], seg[:, :, 1]
        labels = np.zeros(ids.shape, np.uint8)
        is_geom = (types == int(mujoco.mjtObj.mjOBJ_GEOM)) & (ids >= 0)
        labels[is_geom] = self.geom_labels[ids[is_geom]]
        return labels

    def render_overview(self, width_px: int = 640, height_px: int = 480, camera: mujoco.MjvCamera | None = None) -> np.ndarray:
        """A spectator's view of the whole field (for videos and pictures, never for a player)."""
        choose_backend()
        key = (width_px, height_px)
        if key not in self._overview:
            self._overview[key] = sized_renderer(self.model, height_px, width_px)
        if camera is None:
            camera = overview_camera()
        rend = self._overview[key]
        rend.update_scene(self.data, camera=camera)
        return rend.render().copy()

    # --- the referee's and the tests' door -------------------------------------------------------
    def truth(self) -> WorldTruth:
        return read_truth(self)

    def push(self, robot: int, force_n=(0.0, 0.0, 0.0), duration_s: float = 0.1) -> None:
        """A shove on the torso for a while (the referee's, the evaluation's or a test's hand)."""
        self._pushes.append((robot, np.asarray(force_n, float), self.time_s + duration_s))

    def _apply_pushes(self, dt: float) -> None:
        """The live pushes' forces on the torsos (each substep while a push is live or forces remain)."""
        xf = self.data.xfrc_applied
        xf[self._torso_body, :3] = 0.0
        self._forces_on = bool(self._pushes)
        if not self._pushes:
            return
        live = []
        for robot, force, until in self._pushes:
            if self.data.time < until:
                xf[self._torso_body[robot], :3] += force
                live.append((robot, force, until))
        self._pushes = live

    def place_ball(self, x_m: float, y_m: float, vx_mps: float = 0.0, vy_mps: float = 0.0) -> None:
        """The referee puts the ball somewhere (throw-in, the paper's moved ball)."""
        if not self.config.world.field.inside_carpet(x_m, y_m):
            raise ValueError(f"ball position ({x_m:.2f}, {y_m:.2f}) m is outside the carpet")
        d = self.data
        d.qpos[self._ball_q: self._ball_q + 3] = (x_m, y_m, self.config.world.field.ball.radius_m)
        d.qpos[self._ball_q + 3: self._ball_q + 7] = (1, 0, 0, 0)
        d.qvel[self._ball_v: self._ball_v + 6] = (vx_mps, vy_mps, 0, 0, 0, 0)
        mujoco.mj_forward(self.model, d)

    def place_robot(self, robot: int, placement: Placement, stand_up: bool = False) -> None:
        """The referee's hand lifts a robot and stands it elsewhere (a removal penalty, as the
        RobotStadium supervisor did). Never used by a player; joint angles are kept, or with
        `stand_up` put in the stand pose, as a hand puts a robot down on its feet (a fallen robot
        set down in its lying posture fell again)."""
        if not self.config.world.field.inside_carpet(placement.x_m, placement.y_m):
            raise ValueError(f"placement ({placement.x_m:.2f}, {placement.y_m:.2f}) m is outside the carpet")
        m, d = self.model, self.data
        if stand_up:
            from robotstadium.nao import STAND_POSE_RAD

            d.qpos[self._qadr[robot, :-1]] = STAND_POSE_RAD
            d.qpos[self._qadr[robot, -1]] = STAND_POSE_RAD[nao.JOINT_INDEX["LHipYawPitch"]]
            for name in nao.JOINT_NAMES + ("RHipYawPitch",):
                d.qvel[m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"r{robot}_{name}")]] = 0.0
        q = d.qpos[self._qadr[robot, :-1]].copy()
        sole_z = min(t[2, 3] for t in kinematics.sole_transforms(q).values())
        a = self._root_q[robot]
        d.qpos[a: a + 3] = (placement.x_m, placement.y_m, -sole_z + 0.002)
        d.qpos[a + 3: a + 7] = (math.cos(placement.theta_rad / 2), 0, 0, math.sin(placement.theta_rad / 2))
        d.qvel[self._root_v[robot]: self._root_v[robot] + 6] = 0.0
        mujoco.mj_forward(m, d)

    def scale_torque_limit(self, robot: int, joint: str, ratio: float) -> None:
        """A weakened motor: `robot`'s `joint` holds at most `ratio` of its stall torque (faults/)."""
        a = self._act[robot, nao.JOINT_INDEX[joint]]
        self.model.actuator_forcerange[a] = self.model.actuator_forcerange[a] * ratio

    def deliver(self, robot: int, datagram: bytes) -> None:
        """A datagram for a robot: it arrives in the robot's next SensorFrame.received."""
        self._inbox[robot].append(bytes(datagram))

    def take_sent(self) -> list[tuple[int, bytes]]:
        """Datagrams the robots sent since the last call, as (robot index, bytes)."""
        out, self.outbox = self.outbox, []
        return out


__all__ = ["Simulation", "StadiumConfig", "Placement", "Perturbation", "PhysicsError", "WorldTruth", "RobotTruth"]
