"""Applies a FaultsConfig between the stadium and the players, seeded, one stream per robot.

Lost packets follow a Gilbert channel: a run of losses has a mean length of `burst` packets and
losses make up `fraction` of all packets (burst 0: each packet is lost on its own). A camera
blackout removes the images of the last `camera_blackout_s` of every `camera_blackout_every_s`.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from robotstadium import nao
from robotstadium.faults.config import FaultsConfig, check_faults
from robotstadium.gamecontroller.constants import GAMECONTROLLER_HEADER
from robotstadium.gamecontroller.relay import RELAY_HEADER
from robotstadium.gamecontroller.team_message import TEAM_MESSAGE_HEADER
from robotstadium.representations import CameraImage, SensorFrame


class LossChannel:
    """Decides for each packet whether it is lost: Bernoulli, or a two-state (Gilbert) chain."""

    def __init__(self, fraction: float, burst_packets: float, rng: np.random.Generator) -> None:
        self.fraction, self.rng, self.lost_run = fraction, rng, False
        if burst_packets:
            self.leave_p = 1.0 / burst_packets  # from a loss to a delivery: runs of mean length `burst`
            self.enter_p = fraction / (burst_packets * (1.0 - fraction))
        self.burst = bool(burst_packets)
        self.lost = 0
        self.passed = 0

    def lose(self) -> bool:
        if self.fraction <= 0.0:
            self.passed += 1
            return False
        u = self.rng.random()
        if self.burst:
            self.lost_run = (u >= self.leave_p) if self.lost_run else (u < self.enter_p)
            lost = self.lost_run
        else:
            lost = u < self.fraction
        self.lost += lost
        self.passed += not lost
        return lost


class FaultInjector:
    """`frames(frames)` after every stadium step (and reset); `weaken(sim)` once after the reset."""

    def __init__(self, config: FaultsConfig, seed: int, robots: int) -> None:
        self.config = check_faults(config)
        rngs = [np.random.default_rng([seed, 29, r]) for r in range(robots)]
        self.rngs = rngs
        self.gc = [LossChannel(config.gc_loss_fraction, config.gc_loss_burst_packets, np.random.default_rng([seed, 31, r]))
                   for r in range(robots)]
        self.team = [LossChannel(config.team_loss_fraction, config.team_loss_burst_packets,
                                 np.random.default_rng([seed, 37, r])) for r in range(robots)]
        self.blacked_out_images = 0

    def weaken(self, sim) -> None:
        if self.config.weak_joint:
            for r in range(sim.robot_count):
                sim.scale_torque_limit(r, self.config.weak_joint, self.config.weak_joint_torque_ratio)

    def blackout(self, time_s: float) -> bool:
        c = self.config
        return c.camera_blackout_s > 0 and (time_s % c.camera_blackout_every_s) >= c.camera_blackout_every_s - c.camera_blackout_s

    def frames(self, frames: list[SensorFrame]) -> list[SensorFrame]:
        if not self.config.active:
            return frames
        return [self._frame(r, f) for r, f in enumerate(frames)]

    def _frame(self, r: int, frame: SensorFrame) -> SensorFrame:
        c, rng = self.config, self.rngs[r]
        q = frame.joint_angles_rad
        if c.encoder_noise_std_rad > 0:
            q = np.clip(q + rng.normal(0.0, c.encoder_noise_std_rad, q.shape), nao.JOINT_LOWER_RAD, nao.JOINT_UPPER_RAD)
        images = frame.images
        if images and self.blackout(frame.time_s):
            self.blacked_out_images += len(images)
            images = {}
        elif images and (c.image_noise_std_levels > 0 or q is not frame.joint_angles_rad):
            images = {name: self._image(image, q, rng) for name, image in images.items()}
        received = tuple(d for d in frame.received if not self._lost(r, d))
        return dataclasses.replace(frame, joint_angles_rad=q, images=images, received=received)

    def _image(self, image: CameraImage, q: np.ndarray, rng: np.random.Generator) -> CameraImage:
        pixels = image.pixels_rgb
        std = self.config.image_noise_std_levels
        if std > 0:
            noisy = pixels.astype(np.float32) + rng.normal(0.0, std, pixels.shape).astype(np.float32)
            pixels = np.clip(noisy, 0, 255).astype(np.uint8)
        return dataclasses.replace(image, pixels_rgb=pixels, joint_angles_rad=q)

    def _lost(self, r: int, datagram: bytes) -> bool:
        head = datagram[:4]
        if head == GAMECONTROLLER_HEADER:
            return self.gc[r].lose()
        if head in (TEAM_MESSAGE_HEADER, RELAY_HEADER):  # the teammates' channel
            return self.team[r].lose()
        return False

    def summary(self) -> dict:
        """How many packets were lost and passed, and images blacked out (for the bench)."""
        return {"gc_packets_lost": sum(ch.lost for ch in self.gc), "gc_packets_passed": sum(ch.passed for ch in self.gc),
                "team_packets_lost": sum(ch.lost for ch in self.team),
                "team_packets_passed": sum(ch.passed for ch in self.team),
                "images_blacked_out": self.blacked_out_images}


__all__ = ["FaultInjector", "LossChannel"]
