"""Faults injected between the stadium and the players: what a robot senses, hears and can do.

`FaultsConfig` is the configuration tree's `faults` section; `FaultInjector` applies it to the
sensor frames (camera blackouts, image noise, joint-encoder noise, lost GameController and team
packets) and to the actuators' torque limits (a weakened motor). Ground truth is never touched.
"""

from robotstadium.faults.config import FaultsConfig, NO_FAULTS, check_faults
from robotstadium.faults.injector import FaultInjector

__all__ = ["FaultsConfig", "NO_FAULTS", "FaultInjector", "check_faults"]
