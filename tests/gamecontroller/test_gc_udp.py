"""UDP on loopback: the sender's packets reach the client, which answers on the return port."""

from __future__ import annotations

import socket
import time

from robotstadium.gamecontroller.client import ClientConfig, GameControllerClient
from robotstadium.gamecontroller.codec import encode_game_control_data
from robotstadium.gamecontroller.constants import GameState, ReturnMessage
from robotstadium.gamecontroller.packets import GameControlData
from robotstadium.gamecontroller.sender import GameControllerSender, MatchSetup, PacketBuilder

LOOPBACK = "127.0.0.1"


def _poll_until(poll, want: int, wait_s: float = 2.0) -> list:
    """Loopback delivery is immediate but not synchronous: poll a little while for the datagrams."""
    got: list = []
    deadline = time.monotonic() + wait_s
    while len(got) < want and time.monotonic() < deadline:
        got += poll()
        time.sleep(0.005)
    return got


def test_client_receives_own_team_ignores_others_and_answers():
    with GameControllerSender(LOOPBACK, port=0, return_port=0) as probe_sender:
        return_port = probe_sender.return_port
        client = GameControllerClient(ClientConfig(team_number=5, port=0, return_port=return_port))
        with client:
            sender = GameControllerSender(LOOPBACK, port=client.port, return_port=0)
            with sender:
                ours = PacketBuilder(MatchSetup(team_numbers=(5, 9)))
                theirs = PacketBuilder(MatchSetup(team_numbers=(1, 2)))
                assert not client.send_return(5, 2)  # no GameController heard yet
                sender.send(ours.build(GameState.READY))
                sender.send(theirs.build(GameState.PLAYING))
                sender.send(b"RGme garbage")
                sender.send(ours.build(GameState.SET))
                packets = _poll_until(client.poll, 2)
                assert [p.state for p in packets] == [GameState.READY, GameState.SET]
                # the foreign and the bad datagram may still be in flight: poll them out
                _poll_until(lambda: client.poll() or ([1] if client.received >= 4 else []), 1)
                assert client.received == 4 and client.foreign == 1
                assert dict(client.decoder.rejections) == {"bad_version": 1}
                assert client.send_return(5, 2, ReturnMessage.ALIVE)
            # the answer goes to the sender's address, on the configured return port
            answers = _poll_until(probe_sender.poll_returns, 1)
            assert len(answers) == 1
            answer, address = answers[0]
            assert (answer.team, answer.player, answer.message) == (5, 2, ReturnMessage.ALIVE)
            assert address[0] == LOOPBACK


def test_sender_counts_bad_return_packets():
    with GameControllerSender(LOOPBACK, port=0, return_port=0) as sender:
        out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            out.sendto(b"RGrt\x01\x05\x02\x02", (LOOPBACK, sender.return_port))  # version 1
            out.sendto(b"RGrt\x02\x05\x02\x02", (LOOPBACK, sender.return_port))
            got = _poll_until(sender.poll_returns, 1)
            got += _poll_until(lambda: sender.poll_returns() or ([1] if sender.return_decoder.rejected else []), 1)
            got = [g for g in got if g != 1]
        finally:
            out.close()
        assert len(got) == 1 and dict(sender.return_decoder.rejections) == {"bad_version": 1}


def test_client_without_team_filter_accepts_any_team():
    with GameControllerClient(ClientConfig(team_number=None, port=0)) as client:
        out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            out.sendto(encode_game_control_data(GameControlData(state=GameState.FINISHED)), (LOOPBACK, client.port))
            packets = _poll_until(client.poll, 1)
        finally:
            out.close()
        assert [p.state_name for p in packets] == ["FINISHED"] and client.foreign == 0
