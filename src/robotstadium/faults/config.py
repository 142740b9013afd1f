"""The `faults` section: every fault off by default (a zero, an empty name, a factor of 1)."""

from __future__ import annotations

from dataclasses import dataclass

from robotstadium import nao
from robotstadium.errors import BadInput


@dataclass(frozen=True)
class FaultsConfig:
    #: the cameras deliver no image for this long at the end of every `camera_blackout_every_s`
    camera_blackout_s: float = 0.0
    camera_blackout_every_s: float = 30.0
    #: Gaussian noise added to every pixel, standard deviation in 8-bit levels (0..255)
    image_noise_std_levels: float = 0.0
    #: the share of GameController packets (RGme) a robot never receives
    gc_loss_fraction: float = 0.0
    #: the mean length of a run of lost packets; 0: each packet is lost on its own (no bursts)
    gc_loss_burst_packets: float = 0.0
    #: the same for the teammates' messages (RStm)
    team_loss_fraction: float = 0.0
    team_loss_burst_packets: float = 0.0
    #: Gaussian noise on every joint-angle reading (the encoders), in radians
    encoder_noise_std_rad: float = 0.0
    #: this joint's motor holds at most `weak_joint_torque_ratio` of its torque, on every robot
    weak_joint: str = ""
    weak_joint_torque_ratio: float = 1.0

    @property
    def active(self) -> bool:
        return self != NO_FAULTS


NO_FAULTS = FaultsConfig()


def _check_burst(share: float, burst: float, key: str) -> None:
    # a Gilbert channel with losses `share` and mean loss runs `burst` needs burst >= share / (1 - share)
    if burst and (burst < 1.0 or share >= 1.0 or burst < share / (1.0 - share)):
        raise BadInput(f"faults.{key}_burst_packets must be 0 (independent losses) or at least "
                       f"max(1, share / (1 - share)) = {max(1.0, share / max(1e-9, 1.0 - share)):.3g} for "
                       f"faults.{key}_fraction {share}, got {burst}")


def check_faults(cfg: FaultsConfig) -> FaultsConfig:
    """BadInput naming the key and the value for a combination the schema's ranges let through."""
    if cfg.weak_joint and cfg.weak_joint not in nao.JOINT_INDEX:
        raise BadInput(f"faults.weak_joint must be a joint name ({', '.join(nao.JOINT_NAMES)}), got {cfg.weak_joint!r}")
    if cfg.camera_blackout_s and not 0 < cfg.camera_blackout_s < cfg.camera_blackout_every_s:
        raise BadInput(f"faults.camera_blackout_s must be shorter than faults.camera_blackout_every_s "
                       f"({cfg.camera_blackout_every_s}), got {cfg.camera_blackout_s}")
    if cfg.image_noise_std_levels > 128:
        raise BadInput(f"faults.image_noise_std_levels must be in [0, 128], got {cfg.image_noise_std_levels}")
    _check_burst(cfg.gc_loss_fraction, cfg.gc_loss_burst_packets, "gc_loss")
    _check_burst(cfg.team_loss_fraction, cfg.team_loss_burst_packets, "team_loss")
    return cfg


__all__ = ["FaultsConfig", "NO_FAULTS", "check_faults"]
