"""Faults between the stadium and the players: what each one does to a frame, seeded, and that
the match's robots still follow the GameController with half its packets lost."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.config import load
from robotstadium.errors import BadInput
from robotstadium.experiments.match_metrics import GameStateTrace
from robotstadium.faults import FaultInjector, FaultsConfig
from robotstadium.faults.injector import LossChannel
from robotstadium.gamecontroller import relay
from robotstadium.gamecontroller.sender import PacketBuilder
from robotstadium.representations import CameraImage, SensorFrame

PACKET = PacketBuilder().build()


def _frame(t: float, received=()) -> SensorFrame:
    q = np.zeros(nao.JOINT_COUNT)
    image = CameraImage("CameraTop", np.full((120, 160, 3), 100, np.uint8), t, q)
    return SensorFrame(t, q, np.zeros(3), np.zeros(3), 0.0, 0.0, np.zeros(8), {"CameraTop": image}, tuple(received))


def test_a_camera_blackout_removes_the_images_of_its_window_only():
    faults = FaultInjector(FaultsConfig(camera_blackout_s=2.0, camera_blackout_every_s=30.0), seed=0, robots=1)
    seen = {t: bool(faults.frames([_frame(t)])[0].images) for t in (0.0, 27.9, 28.0, 29.9, 30.0, 57.5, 58.5)}
    assert seen == {0.0: True, 27.9: True, 28.0: False, 29.9: False, 30.0: True, 57.5: True, 58.5: False}


def test_noise_reaches_the_readings_and_never_the_frame_it_was_given():
    faults = FaultInjector(FaultsConfig(image_noise_std_levels=20.0, encoder_noise_std_rad=0.01), seed=4, robots=1)
    original = _frame(1.0)
    noisy = faults.frames([original])[0]
    assert original.joint_angles_rad.max() == 0.0 and (original.images["CameraTop"].pixels_rgb == 100).all()
    assert 0.005 < float(np.std(noisy.joint_angles_rad)) < 0.02
    pixels = noisy.images["CameraTop"].pixels_rgb.astype(float)
    assert 18 < float(np.std(pixels)) < 22 and noisy.images["CameraTop"].joint_angles_rad is noisy.joint_angles_rad


@pytest.mark.parametrize("burst", [0.0, 4.0])
def test_packet_loss_has_its_share_and_its_bursts(burst):
    channel = LossChannel(0.5, burst, np.random.default_rng(1))
    lost = [channel.lose() for _ in range(20_000)]
    runs = [len(r) for r in "".join("x" if x else "." for x in lost).split(".") if r]
    assert abs(np.mean(lost) - 0.5) < 0.02
    assert abs(np.mean(runs) - (burst or 2.0)) < 0.2  # independent losses at 1/2: runs of 2 on average


def test_only_the_chosen_channel_loses_packets():
    team_message = b"RStm" + bytes(20)
    faults = FaultInjector(FaultsConfig(gc_loss_fraction=0.5), seed=2, robots=1)
    heard = [faults.frames([_frame(0.0, (PACKET, team_message, relay.wrap(PACKET)))])[0].received for _ in range(400)]
    assert all(team_message in r and relay.wrap(PACKET) in r for r in heard)
    assert 150 < sum(PACKET in r for r in heard) < 250


def test_bad_fault_settings_name_their_key():
    with pytest.raises(BadInput, match="faults.weak_joint must be a joint name .* got 'Knee'"):
        load(sets=["faults.weak_joint=Knee"])
    with pytest.raises(BadInput, match="faults.gc_loss_burst_packets"):
        load(sets=["faults.gc_loss_fraction=0.8", "faults.gc_loss_burst_packets=2"])
    with pytest.raises(BadInput, match="faults.camera_blackout_s must be shorter"):
        load(sets=["faults.camera_blackout_s=40"])
    assert load(sets=["faults.weak_joint=LKneePitch", "faults.weak_joint_torque_ratio=0.5"]).faults.weak_joint == "LKneePitch"


def test_a_weak_motor_lowers_that_joint_s_torque_limit_only():
    from robotstadium.stadium.simulation import Simulation

    sim = Simulation()
    sim.reset(0)
    before = sim.model.actuator_forcerange.copy()
    FaultInjector(FaultsConfig(weak_joint="LKneePitch", weak_joint_torque_ratio=0.5), 0, 1).weaken(sim)
    changed = np.flatnonzero((sim.model.actuator_forcerange != before).any(axis=1))
    assert len(changed) == 1 and np.allclose(sim.model.actuator_forcerange[changed[0]], before[changed[0]] * 0.5)


def test_the_lag_is_measured_from_each_referee_change_to_each_robot():
    trace = GameStateTrace(2)
    trace.update(0.0, "INITIAL", ["INITIAL", "INITIAL"])
    trace.update(1.0, "READY", ["READY", "INITIAL"])
    trace.update(2.5, "READY", ["READY", "READY"])
    trace.update(5.0, "SET", ["READY", "READY"])
    trace.update(6.0, "PLAYING", ["SET", "PLAYING"])  # robot 0 follows SET late, robot 1 never
    trace.update(7.0, "PLAYING", ["PLAYING", "PLAYING"])
    trace.update(8.0, "READY", ["PLAYING", "READY"])
    trace.update(9.0, "FINISHED", ["READY", "READY"])  # the match ends here: not counted
    assert trace.lags_s() == [0.0, 1.5, 1.0, math.inf, 1.0, 0.0, 1.0, 0.0]
    assert trace.summary()["state_changes_missed"] == 1 and trace.summary()["state_lag_s_max"] is None


def test_striker_agreement_counts_playing_ticks_with_one_striker_among_a_teams_field_players():
    from robotstadium.experiments.match_metrics import StrikerAgreement

    keeper, striker, supporter = ("PLAYING", "goalkeeper", "play"), ("PLAYING", "striker", "play"), \
        ("PLAYING", "supporter", "play")
    agreement = StrikerAgreement(6, every_ticks=1)
    agreement.update([keeper, striker, supporter, keeper, striker, striker])  # team 1: two strikers
    agreement.update([keeper, supporter, supporter, keeper, striker, ("PLAYING", "supporter", "penalised")])
    # team 0 has no striker; team 1 has one field player in play: not a sample
    assert agreement.summary() == {"striker_agreement_share": 0.333, "two_strikers_share": 0.333,
                                   "striker_samples": 3}
    trace = GameStateTrace(6)
    trace.update(0.0, "READY", [striker] * 6)  # only PLAYING ticks are sampled
    for k in range(10):  # sampled every 10th PLAYING tick
        trace.update(0.1 + 0.01 * k, "PLAYING", [keeper, striker, supporter, keeper, supporter, striker])
    summary = trace.summary()
    assert summary["striker_samples"] == 2 and summary["striker_agreement_share"] == 1.0


def test_a_state_no_packet_carried_is_counted_apart_not_as_missed():
    trace = GameStateTrace(2)
    trace.update(0.0, "INITIAL", ["INITIAL", "INITIAL"], broadcast_state="INITIAL")
    trace.update(1.0, "READY", ["READY", "READY"], broadcast_state="READY")
    trace.update(2.0, "PLAYING", ["READY", "READY"], broadcast_state="READY")  # gone before its packet
    trace.update(2.2, "READY", ["READY", "READY"], broadcast_state="READY")  # e.g. the half ended
    trace.update(3.0, "SET", ["SET", "SET"], broadcast_state="SET")
    summary = trace.summary()
    assert trace.not_broadcast() == [2] and summary["state_changes_not_broadcast"] == 1
    assert summary["state_changes_missed"] == 0 and trace.lags_s() == [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
