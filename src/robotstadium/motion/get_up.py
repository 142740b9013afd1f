"""Standing up after a fall (SPEC section 6, paper section V.A.3), from keyframed data files.

Lying face down, the robot plays `get_up_front.json`: it gets up over its feet, the way a Nao
does. Lying on the back it first rolls onto its front (`roll_over_back.json`; after a roll that failed,
the slower, surer `roll_over_back_sure.json`), because in this
model the get-up from the back does not stand: with the hip pitch stopping at -88 deg and the
ankle at -68 deg, a robot sitting on its pelvis cannot bring its centre of mass over its feet,
while from the front the folded, splayed legs lift the pelvis onto the feet (see the motion
files). While it rises on its feet, the ankles keep the centre of mass over the soles, estimated
from the joint angles and the inertial unit. The paper's way -- roll a face-down robot onto its
back, then `get_up_back.json` -- stays available in `GetUpConfig`. After each motion the fall detector decides what comes next: upright means
done; still lying means another attempt from whichever side now faces up, at most
`max_attempts` motions in all, after which the get-up reports failure (the behavior may ask
again). A rise is given up before its end when it has clearly failed: tipped onto the back, or
gone over its head (torso upside down where it should crouch on the feet).

    get_up = GetUp()
    get_up.start(frame, "fallen_front")       # from the fall detector's state
    command = get_up.step(frame, fall_state)  # every tick until get_up.finished
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from robotstadium import kinematics, nao
from robotstadium.motion.fall_detector import up_vector
from robotstadium.motion.keyframes import KeyframeMotion, KeyframePlayer, load_motion
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand, FallState, SensorFrame


#: Motions that only turn the robot over: after one, the next motion starts once the robot has
#: lain for `roll_settle_s` (there is no "upright" to wait for).
ROLLS = ("roll_over_front", "roll_over_back", "push_off_flank")


@dataclass(frozen=True)
class GetUpConfig:
    roll_over_when_front: bool = False  # the paper's way: roll onto the back, then the back get-up
    roll_over_when_back: bool = True  # this model's way: roll onto the front, then the front get-up
    max_attempts: int = 8
    #: once this many rises have begun in one get-up, the next ones play `get_up_front_careful`
    #: (the same poses, slower): the quick rise failed three times in a row from the test's front
    #: fall, where the careful one stands at its first try
    careful_after_rises: int = 1
    #: the roll played once a roll has failed in the same get-up ("" for roll_over_back again):
    #: the same roll tuned for surety, 0.5 s slower. From 96 shoves of the getups bench (seeds
    #: 0-3) it left the median as it was and cut the 90th percentile from 10.2-26.5 s to
    #: 9.4-16.4 s; as the first roll too it raised the median from 6.7 to 7.2 s.
    later_roll: str = "roll_over_back_sure"
    time_scale: float = 1.0  # every keyframe of a rise (not of a roll) takes this times its time
    settle_s: float = 0.1  # lie still this long before starting (the bounce after the impact)
    upright_wait_s: float = 0.6  # after the motion, time for the detector to confirm "upright"
    roll_settle_s: float = 0.4  # after a roll, time to come to rest before the get-up starts
    #: a rise from the front that leaves the robot lying on its back this long is given up for a
    #: roll at once (it used to play its last seconds of keyframes on the back, then wait)
    tipped_back_s: float = 0.3
    flank_up_y: float = 0.7  # lying on a flank: "up" this close to the torso's y axis
    #: left on a flank by a motion (a roll that stalled half way), push off the ground with the
    #: lower arm onto the front (`push_off_flank`) rather than roll again: from the back, the roll
    #: passes the flank and stopped there in about one try in three, and rolling again from the
    #: flank first rolls the robot back onto its back
    push_off_flank: bool = True
    #: a rise whose crouch ended with the torso head down (up_z below this at `crouch_check_keyframe`)
    #: has tipped over its head instead of sitting back onto its feet (a crouch on the feet leaves
    #: up_z near -0.4): the rest of the rise only lays it flat again, so the careful rise starts at once
    crouch_check_keyframe: str = "r70"
    crouch_head_down_up_z: float = -0.75
    # Balance while rising on the feet: the keyframes put the centre of mass over the feet for the
    # nominal robot, but a robot that landed a little differently rises a little off; the ankles
    # move the centre of mass back over the feet (a keyframed rise alone tipped back in 1 of 10).
    balance_from_keyframe: str = "r20"  # in get_up_front: from this keyframe to the end (earlier,
    # the hands still carry part of the weight and the centre of mass is meant to be ahead)
    balance_gain_rad_per_m: float = 6.0  # ankle pitch per metre of centre of mass ahead of the feet
    balance_damping_s: float = 0.05  # ankle pitch per rad/s of torso pitch rate
    balance_limit_rad: float = 0.25
    balance_load_n: float = 15.0  # the feet carry at least this (else the robot is not on them)


@lru_cache(maxsize=None)
def _motion(name: str) -> KeyframeMotion:
    return load_motion(name)


@lru_cache(maxsize=None)
def _mirrored(name: str) -> KeyframeMotion:
    return _motion(name).mirrored(name + "_mirrored")


def motion_for(fall_state: FallState, config: GetUpConfig = GetUpConfig()) -> str:
    """The data file to play for a robot lying as `fall_state` says."""
    if fall_state == "fallen_back":
        return "roll_over_back" if config.roll_over_when_back else "get_up_back"
    if fall_state == "fallen_front":
        return "roll_over_front" if config.roll_over_when_front else "get_up_front"
    raise ValueError(f"no get-up motion for a robot that is {fall_state!r}")


class GetUp:
    """A get-up in progress: which motion plays, how many attempts, finished or not."""

    def __init__(self, config: GetUpConfig = GetUpConfig()) -> None:
        self.config = config
        self.attempts = 0
        self.motion_name = ""
        self.finished = False
        self.succeeded = False
        self._player: KeyframePlayer | None = None
        self._wait_until_s = 0.0
        self._motion_over_s: float | None = None
        self._back_since_s: float | None = None  # a rise from the front found lying on the back
        self._rolls_begun = 0  # rolls from the back in this get-up: all but the last have failed
        self._rises_begun = 0  # rises from the front in this get-up: all but the last have failed

    def start(self, frame: SensorFrame, fall_state: FallState) -> None:
        self.attempts = self._rolls_begun = self._rises_begun = 0
        self.finished = self.succeeded = False
        self._player = None
        self._motion_over_s = None
        self._wait_until_s = frame.time_s + self.config.settle_s
        self._side = fall_state

    @property
    def phase(self) -> str:
        if self.finished:
            return "done" if self.succeeded else "failed"
        return self.motion_name or "settling"

    @property
    def playing(self) -> str:
        """The motion being played as it is played (`roll_over_back_sure_mirrored`,
        `get_up_front_careful`), or the phase when none is."""
        return self._player.motion.name if self._player is not None and not self.finished else self.phase

    def _begin(self, frame: SensorFrame, fall_state: FallState) -> None:
        up = up_vector(frame.inertial_roll_rad, frame.inertial_pitch_rad)
        on_flank = abs(up[1]) > self.config.flank_up_y
        if on_flank and self.config.push_off_flank and self.attempts > 0 and self.motion_name != "push_off_flank":
            # Only after a motion: it has laid the arms and legs out as the push expects (from the
            # fall's protective posture, the push tipped the robot onto its back in 8 of 8 tries).
            self.motion_name = "push_off_flank"
            motion = _motion(self.motion_name) if up[1] > 0 else _mirrored(self.motion_name)  # the lower arm
            self._play(frame, motion)
            return
        self.motion_name = motion_for(fall_state, self.config)
        if self.motion_name == "get_up_front" and self.config.roll_over_when_back and on_flank:
            # Left on a flank by a roll (the detector calls it face down): the front get-up from
            # there throws the robot onto its back, so finish the roll first.
            self.motion_name = "roll_over_back"
        motion = _motion(self.motion_name)
        if self.motion_name == "roll_over_back":
            # A roll that left the robot on its back again is tried the other way round next:
            # over one shoulder it may be blocked by how the robot lies, over the other not; and
            # from then on with the surer, slower roll.
            name = self.config.later_roll if self._rolls_begun >= 1 and self.config.later_roll else self.motion_name
            motion = _mirrored(name) if self._rolls_begun % 2 == 1 else _motion(name)
            self._rolls_begun += 1
        if self.motion_name == "get_up_front":
            if self._rises_begun >= self.config.careful_after_rises:
                motion = _motion("get_up_front_careful")
            self._rises_begun += 1
        if self.config.time_scale != 1.0 and self.motion_name not in ROLLS:
            motion = motion.scaled(self.config.time_scale)
        self._play(frame, motion)

    def _play(self, frame: SensorFrame, motion: KeyframeMotion) -> None:
        self._player = KeyframePlayer(motion, frame)
        self._motion_over_s = self._back_since_s = None
        self.attempts += 1

    def step(self, frame: SensorFrame, fall_state: FallState) -> ActuatorCommand:
        """The joint command for this tick, given the fall detector's state of this tick."""
        if self.finished:
            return ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(nao.JOINT_COUNT))
        if self._player is None:
            if fall_state in ("fallen_front", "fallen_back"):
                self._side = fall_state
            if frame.time_s < self._wait_until_s:
                return _limp_hold(frame)
            self._begin(frame, self._side if self._side != "falling" else "fallen_back")
        assert self._player is not None
        if not self._player.done(frame.time_s):
            if self._over_the_head(frame) and self.attempts < self.config.max_attempts:
                self._begin(frame, "fallen_front")
                return self._player.step(frame)
            if self._tipped_back(frame, fall_state) and self.attempts < self.config.max_attempts:
                # The rise from the front has tipped over backwards: the rest of its keyframes
                # would be played lying on the back, for nothing. Roll over at once.
                self._begin(frame, "fallen_back")
            return self._balanced(frame, self._player.step(frame))
        # The motion is over: confirm the result with the detector before deciding.
        if self._motion_over_s is None:
            self._motion_over_s = frame.time_s
        if fall_state == "upright" and self.motion_name not in ROLLS:
            self.finished = self.succeeded = True
        elif fall_state in ("fallen_front", "fallen_back") and (
            frame.time_s - self._motion_over_s >= (self.config.roll_settle_s if self.motion_name in ROLLS
                                                   else self.config.upright_wait_s)
        ):
            if self.attempts >= self.config.max_attempts:
                self.finished = True
            else:
                self._begin(frame, fall_state)
                return self._player.step(frame)
        elif frame.time_s - self._motion_over_s >= 3.0 * self.config.upright_wait_s:
            # Neither clearly up nor clearly lying (e.g. sitting or on a flank): try again as the
            # tilt says, face down if the torso leans forward.
            if self.attempts >= self.config.max_attempts:
                self.finished = True
            else:
                self._begin(frame, "fallen_front" if frame.inertial_pitch_rad > 0 else "fallen_back")
                return self._player.step(frame)
        return self._balanced(frame, self._player.step(frame))

    def _over_the_head(self, frame: SensorFrame) -> bool:
        """A rise that reached `crouch_check_keyframe` with the torso head down."""
        player = self._player
        if self.motion_name != "get_up_front" or player is None:
            return False
        names = [k.name for k in player.motion.keyframes]
        key = self.config.crouch_check_keyframe
        if key not in names or player.keyframe_index(frame.time_s) != names.index(key):
            return False
        return float(up_vector(frame.inertial_roll_rad, frame.inertial_pitch_rad)[2]) < self.config.crouch_head_down_up_z

    def _tipped_back(self, frame: SensorFrame, fall_state: FallState) -> bool:
        """A get-up from the front that has the robot lying on its back for `tipped_back_s`."""
        if self.motion_name != "get_up_front" or fall_state != "fallen_back":
            self._back_since_s = None
            return False
        if self._back_since_s is None:
            self._back_since_s = frame.time_s
        return frame.time_s - self._back_since_s >= self.config.tipped_back_s

    def _balanced(self, frame: SensorFrame, command: ActuatorCommand) -> ActuatorCommand:
        """The command with the ankle pitch corrected while the robot rises on its feet."""
        c = self.config
        player = self._player
        if self.motion_name != "get_up_front" or player is None:
            return command
        names = [k.name for k in player.motion.keyframes]
        start = names.index(c.balance_from_keyframe) if c.balance_from_keyframe in names else len(names)
        if player.keyframe_index(frame.time_s) < start or float(np.sum(frame.foot_pressure_n)) < c.balance_load_n:
            return command
        ahead_m = com_ahead_of_feet_m(frame)
        delta = c.balance_gain_rad_per_m * ahead_m + c.balance_damping_s * float(frame.gyro_radps[1])
        delta = float(np.clip(delta, -c.balance_limit_rad, c.balance_limit_rad))
        q = command.joint_targets_rad.copy()
        for name in ("LAnklePitch", "RAnklePitch"):
            q[nao.JOINT_INDEX[name]] += delta  # toes down when the centre of mass is ahead
        return ActuatorCommand(nao.clamp_to_limits(q), command.stiffness)


def com_ahead_of_feet_m(frame: SensorFrame) -> float:
    """How far the centre of mass is ahead of the middle of the soles, horizontally (m).

    From the measured joint angles (where the centre of mass and the soles are in the torso frame)
    and the inertial roll and pitch (which way is down): the robot's own estimate, no ground truth.
    """
    q = np.asarray(frame.joint_angles_rad, dtype=float)
    soles = kinematics.sole_transforms(q)
    middle = (soles["left"][:3, 3] + soles["right"][:3, 3]) / 2.0
    forward = soles["left"][:3, 0] + soles["right"][:3, 0]
    middle = middle + forward / np.linalg.norm(forward) * nao.SOLE_CENTER_X_M
    tilt = kinematics.rotation_about((0, 1, 0), frame.inertial_pitch_rad) @ kinematics.rotation_about(
        (1, 0, 0), frame.inertial_roll_rad)
    offset = tilt @ (kinematics.centre_of_mass(q) - middle)
    forward = tilt @ forward
    horizontal = np.array([forward[0], forward[1], 0.0])
    return float(offset @ horizontal / max(np.linalg.norm(horizontal), 1e-6))


def _limp_hold(frame: SensorFrame) -> ActuatorCommand:
    """Hold the current posture softly while lying still before the get-up."""
    return ActuatorCommand(nao.clamp_to_limits(np.asarray(frame.joint_angles_rad)), np.full(nao.JOINT_COUNT, 0.3))
