"""GameStateTracker: a scripted game with lost packets; bad, foreign and stale packets change nothing."""

from __future__ import annotations

import random

from hypothesis import given, settings
from hypothesis import strategies as st

from robotstadium.gamecontroller.codec import decode_return_data, encode_return_data
from robotstadium.gamecontroller.constants import GameState, Penalty, SecondaryState
from robotstadium.gamecontroller.packets import ReturnData
from robotstadium.gamecontroller.sender import MatchSetup, PacketBuilder
from robotstadium.gamecontroller.team_message import TeamMessage, encode_team_message
from robotstadium.gamecontroller.tracker import GameStateTracker, TrackerConfig

SETUP = MatchSetup(team_numbers=(5, 9))
PERIOD_S = 0.5  # the GameController sends twice a second


def _script() -> list[tuple[float, int, dict]]:
    """(start time, state, extra values) of a short game, as the referee would run it."""
    return [
        (0.0, GameState.INITIAL, {}),
        (4.0, GameState.READY, {"kick_off_team": 9}),
        (12.0, GameState.SET, {"kick_off_team": 9}),
        (15.0, GameState.PLAYING, {"kick_off_team": 9}),
        (30.0, GameState.PLAYING, {"kick_off_team": 9, "penalties": {(0, 2): (Penalty.PHYSICAL_CONTACT, 30)}}),
        (45.0, GameState.PLAYING, {"kick_off_team": 9, "scores": (1, 0)}),
        (50.0, GameState.READY, {"kick_off_team": 9, "scores": (1, 0)}),
        (60.0, GameState.FINISHED, {"scores": (1, 0), "first_half": False}),
    ]


SCRIPT = _script()


def _truth_at(time_s: float) -> tuple[float, int, dict]:
    return [entry for entry in SCRIPT if entry[0] <= time_s][-1]


def _run(lost) -> list[tuple[float, float]]:
    """Lag between each change of the game (state, penalty, score) and the tracker following it.

    `lost(i)` says whether the i-th packet is lost.
    """
    builder = PacketBuilder(SETUP)
    tracker = GameStateTracker(TrackerConfig(team_number=5, player_number=2))
    lags = []
    pending: list[float] = []
    for tick in range(0, 1400):  # 20 Hz ticks (the lags' resolution), 70 s
        time_s = tick / 20.0
        start, state, extra = _truth_at(time_s)
        if tick % 10 == 0:
            data = builder.build(state, secs_remaining=600 - int(time_s), **extra)
            if not lost(tick // 10):
                tracker.feed(data, time_s)
        if start == time_s:
            pending.append(start)
        got = tracker.state(time_s)
        want_penalty = extra.get("penalties", {}).get((0, 2), (0, 0))[0]
        if pending and got.state == state and got.penalty == want_penalty and got.own_score == extra.get("scores", (0, 0))[0]:
            lags += [(p, time_s - p) for p in pending]
            pending = []
    assert not pending, "the tracker never followed the last change"
    return lags


def _half_lost(seed: int):
    """Exactly half the packets lost: one of each consecutive pair, which one chosen at random."""
    rng = random.Random(seed)
    choice = [rng.randrange(2) for _ in range(1000)]
    return lambda i: i % 2 == choice[i // 2]


def test_follows_the_game_without_loss_within_one_period():
    assert max(lag for _, lag in _run(lambda i: False)) <= PERIOD_S


def test_follows_the_game_within_2_s_with_half_the_packets_lost():
    for seed in range(10):
        lags = _run(_half_lost(seed))
        assert len(lags) == len(SCRIPT)
        # at most 2 packets in a row are lost (end of one pair, start of the next): 1 s at worst
        assert max(lag for _, lag in lags) <= 2.0, (seed, lags)


def test_independent_half_loss_mostly_within_2_s():
    """Each packet lost with probability 1/2, independently: a change is missed for more than
    2 s only when the 4 packets after it are all lost (1 in 16)."""
    lags = []
    for seed in range(30):
        rng = random.Random(seed)
        losses = [rng.random() < 0.5 for _ in range(200)]
        lags += [lag for _, lag in _run(lambda i: losses[i])]
    within = sum(lag <= 2.0 for lag in lags) / len(lags)
    assert within >= 0.85, within


def test_state_fields_from_the_packet():
    builder = PacketBuilder(SETUP)
    tracker = GameStateTracker(TrackerConfig(team_number=9, player_number=1))
    data = builder.build(
        GameState.PLAYING,
        kick_off_team=9,
        scores=(2, 3),
        secondary_state=SecondaryState.CORNER_KICK,
        secondary_state_info=(5, 0, 0, 0),
        penalties={(1, 1): (Penalty.PICKUP_OR_INCAPABLE, 12)},
        first_half=False,
    )
    assert tracker.feed(data, 3.0)
    s = tracker.state(3.2)
    assert (s.state_name, s.own_score, s.opponent_score, s.own_kick_off) == ("PLAYING", 3, 2, True)
    assert s.penalised and s.secs_till_unpenalised == 12 and not s.first_half
    assert s.secondary_state_name == "CORNER_KICK" and s.secondary_state_team == 5
    assert s.connected and s.last_packet_time_s == 3.0
    assert not tracker.state(5.5).connected  # 2.5 s without a packet
    dropped = builder.build(GameState.PLAYING, kick_off_team=255)
    assert tracker.feed(dropped, 6.0) and tracker.state(6.0).dropped_ball


def test_before_any_packet_it_is_initial_and_not_heard():
    s = GameStateTracker(TrackerConfig(team_number=5, player_number=1)).state(10.0)
    assert not s.heard and not s.connected and s.state == GameState.INITIAL


def _numbered(packet_number: int, state: int, **values) -> bytes:
    return PacketBuilder(SETUP, packet_number=packet_number).build(state, **values)


PLAYING_3 = _numbered(3, GameState.PLAYING, kick_off_team=5, scores=(1, 0))  # packet number 3


def _playing_tracker() -> GameStateTracker:
    tracker = GameStateTracker(TrackerConfig(team_number=5, player_number=2))
    assert tracker.feed(PLAYING_3, 10.0)
    return tracker


def test_foreign_stale_unknown_and_other_protocols_change_nothing():
    tracker = _playing_tracker()
    before = tracker.state(10.1)
    foreign = PacketBuilder(MatchSetup(team_numbers=(1, 2))).build(GameState.INITIAL)
    stale = PacketBuilder(SETUP).build(GameState.FINISHED)  # packet number 0: behind the last one
    unknown_state = bytearray(_numbered(4, GameState.READY))
    unknown_state[9] = 17  # the state byte
    team_message = encode_team_message(TeamMessage(team=5, player=1))
    answer = encode_return_data(ReturnData(5, 1))
    for data in (foreign, stale, bytes(unknown_state), team_message, answer, b"", b"RGme", b"x" * 688):
        assert not tracker.feed(data, 10.05)
    assert tracker.state(10.1) == before
    assert tracker.rejections == {"foreign": 1, "stale": 1, "unknown_value": 1, "too_short": 2, "bad_header": 1}
    assert tracker.ignored_not_gc == 2 and tracker.accepted == 1


def test_restarted_game_controller_is_followed_after_the_stale_horizon():
    tracker = _playing_tracker()
    restarted = PacketBuilder(SETUP).build(GameState.READY)  # packet number 0 again
    assert tracker.feed(restarted, 16.0)  # 6 s after the last packet: a restart, not a replay
    assert tracker.state(16.0).state == GameState.READY


FINISHED_4 = _numbered(4, GameState.FINISHED, kick_off_team=5, scores=(4, 4))


def test_the_unmutilated_packet_is_applied():
    tracker = _playing_tracker()
    assert tracker.feed(FINISHED_4, 10.05) and tracker.state(10.1).state == GameState.FINISHED


@settings(max_examples=1500, deadline=None)
@given(st.data())
def test_mutilated_packets_never_change_the_state(data):
    tracker = _playing_tracker()
    before = tracker.state(10.1)
    raw = bytearray(FINISHED_4)
    kind = data.draw(st.sampled_from(["truncate", "extend", "header", "version", "state", "own_penalty", "team"]))
    if kind == "truncate":
        raw = raw[: data.draw(st.integers(0, 687))]
    elif kind == "extend":
        raw += data.draw(st.binary(min_size=1, max_size=32))
    elif kind == "header":
        raw[data.draw(st.integers(0, 3))] ^= data.draw(st.integers(1, 255))
    elif kind == "version":
        raw[data.draw(st.integers(4, 5))] ^= data.draw(st.integers(1, 255))
    elif kind == "state":
        raw[9] = data.draw(st.integers(5, 255))
    elif kind == "own_penalty":
        # team 0 (ours) starts at byte 24; its players after 260 head bytes and the coach's 6
        raw[24 + 266 + 6] = data.draw(st.integers(0, 255).filter(lambda v: v not in Penalty._value2member_map_))
    else:
        raw[24] = raw[24 + 332] = data.draw(st.integers(0, 255).filter(lambda v: v != 5))
    assert not tracker.feed(bytes(raw), 10.05)
    assert tracker.state(10.1) == before


def test_return_packets_once_per_period_after_the_first_packet():
    tracker = GameStateTracker(TrackerConfig(team_number=5, player_number=2, return_period_s=1.0))
    assert tracker.return_packet_due(0.0) is None  # nobody to answer yet
    tracker.feed(PLAYING_3, 10.0)
    sent = [t / 10 for t in range(100, 131) if tracker.return_packet_due(t / 10) is not None]
    assert sent == [10.0, 11.0, 12.0, 13.0]
    tracker2 = GameStateTracker(TrackerConfig(team_number=5, player_number=2))
    tracker2.feed(PLAYING_3, 10.0)
    assert decode_return_data(tracker2.return_packet_due(10.0)) == ReturnData(5, 2, 2)


def test_kick_off_team_not_in_the_packet_is_not_ours():
    tracker = GameStateTracker(TrackerConfig(team_number=5, player_number=2))
    assert tracker.feed(_numbered(0, GameState.READY, kick_off_team=0), 1.0)
    s = tracker.state(1.0)
    assert s.state == GameState.READY and s.own_kick_off is False and not s.dropped_ball


def test_fed_from_a_sensor_frame_with_mixed_datagrams():
    import numpy as np

    from robotstadium import nao
    from robotstadium.gamecontroller.team_message import TeamMessageReceiver
    from robotstadium.representations import SensorFrame

    frame = SensorFrame(
        time_s=3.0,
        joint_angles_rad=np.zeros(nao.JOINT_COUNT),
        accelerometer_mps2=np.array([0.0, 0.0, 9.81]),
        gyro_radps=np.zeros(3),
        inertial_roll_rad=0.0,
        inertial_pitch_rad=0.0,
        foot_pressure_n=np.zeros(8),
        received=(
            encode_team_message(TeamMessage(team=5, player=1)),
            PLAYING_3,
            encode_return_data(ReturnData(5, 3)),
            PLAYING_3[:100],
        ),
    )
    tracker = GameStateTracker(TrackerConfig(team_number=5, player_number=2))
    mates = TeamMessageReceiver(team=5, own_player=2, teammates=(1, 2, 3))
    assert tracker.feed_many(frame.received, frame.time_s) == 1
    assert [m.player for m in mates.feed_many(frame.received, frame.time_s)] == [1]
    assert tracker.state(frame.time_s).state_name == "PLAYING"
    assert tracker.ignored_not_gc == 2 and tracker.rejections == {"bad_length": 1}
    assert mates.ignored_not_team == 3 and sum(mates.rejections.values()) == 0
