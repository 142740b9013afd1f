"""Packets as JSON-ready dicts (the output of `robotstadium gc decode` and `gc listen`).

Enumerations appear as their raw integers; their names go in extra `*_name` keys, so a value
outside the known set reads `UNKNOWN(n)` and is never lost.
"""

from __future__ import annotations

from robotstadium.gamecontroller.codec import PacketError, decode_game_control_data, decode_return_data
from robotstadium.gamecontroller.constants import (
    GAMECONTROLLER_HEADER,
    HL_VERSION,
    RETURN_HEADER,
    RETURN_VERSION,
    SPL_VERSION,
    GameType,
    TeamColour,
    name_of,
)
from robotstadium.gamecontroller.packets import GameControlData, ReturnData, RobotInfo, TeamInfo
from robotstadium.gamecontroller.spl import SplGameControlData, SplTeamInfo, decode_spl_game_control_data

AnyPacket = GameControlData | SplGameControlData | ReturnData


def decode_any_packet(data: bytes) -> AnyPacket:
    """Whichever of the three packet kinds `data` is; PacketError (with the reason) if none."""
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise PacketError("not_bytes", f"expected bytes, got {type(data).__name__}")
    data = bytes(data)
    if data[:4] == RETURN_HEADER:
        return decode_return_data(data)
    try:
        return decode_game_control_data(data)
    except PacketError as exc:
        # Same header, 8-bit version 18: an SPL packet (its u16 "version" reads 18 + 256 * n)
        if exc.reason == "bad_version" and len(data) > 4 and data[4] == SPL_VERSION:
            return decode_spl_game_control_data(data)
        raise


def _robot_json(robot: RobotInfo) -> dict[str, object]:
    return {
        "penalty": robot.penalty,
        "penalty_name": robot.penalty_name,
        "secs_till_unpenalised": robot.secs_till_unpenalised,
        "number_of_warnings": robot.number_of_warnings,
        "yellow_card_count": robot.yellow_card_count,
        "red_card_count": robot.red_card_count,
        "goalkeeper": robot.goalkeeper,
    }


def _team_json(team: TeamInfo) -> dict[str, object]:
    return {
        "team_number": team.team_number,
        "team_colour": team.team_colour,
        "team_colour_name": team.team_colour_name,
        "score": team.score,
        "penalty_shot": team.penalty_shot,
        "single_shots": team.single_shots,
        "players": [_robot_json(robot) for robot in team.players],
    }


def game_control_data_json(packet: GameControlData) -> dict[str, object]:
    return {
        "header": GAMECONTROLLER_HEADER.decode("ascii"),
        "version": HL_VERSION,
        "packet_number": packet.packet_number,
        "players_per_team": packet.players_per_team,
        "game_type": packet.game_type,
        "game_type_name": name_of(GameType, packet.game_type),
        "state": packet.state,
        "state_name": packet.state_name,
        "first_half": packet.first_half,
        "kick_off_team": packet.kick_off_team,
        "kick_off_team_name": packet.kick_off_team_name,
        "secondary_state": packet.secondary_state,
        "secondary_state_name": packet.secondary_state_name,
        "secondary_state_info": list(packet.secondary_state_info),
        "drop_in_team": packet.drop_in_team,
        "drop_in_time": packet.drop_in_time,
        "secs_remaining": packet.secs_remaining,
        "secondary_time": packet.secondary_time,
        "teams": [_team_json(team) for team in packet.teams],
    }


def _spl_team_json(team: SplTeamInfo) -> dict[str, object]:
    return {
        "team_number": team.team_number,
        "field_player_colour": team.field_player_colour,
        "field_player_colour_name": name_of(TeamColour, team.field_player_colour),
        "goalkeeper_colour": team.goalkeeper_colour,
        "goalkeeper_colour_name": name_of(TeamColour, team.goalkeeper_colour),
        "goalkeeper": team.goalkeeper,
        "score": team.score,
        "penalty_shot": team.penalty_shot,
        "single_shots": team.single_shots,
        "message_budget": team.message_budget,
        "players": [
            {"penalty": p.penalty, "penalty_name": p.penalty_name, "secs_till_unpenalised": p.secs_till_unpenalised}
            for p in team.players
        ],
    }


def spl_game_control_data_json(packet: SplGameControlData) -> dict[str, object]:
    out: dict[str, object] = {"header": GAMECONTROLLER_HEADER.decode("ascii"), "version": SPL_VERSION}
    for name in ("packet_number", "players_per_team"):
        out[name] = getattr(packet, name)
    for name in ("competition_phase", "competition_type", "game_phase", "state", "set_play"):
        out[name] = getattr(packet, name)
        out[f"{name}_name"] = packet.name_of(name)
    for name in ("first_half", "kicking_team", "secs_remaining", "secondary_time"):
        out[name] = getattr(packet, name)
    out["teams"] = [_spl_team_json(team) for team in packet.teams]
    return out


def return_data_json(packet: ReturnData) -> dict[str, object]:
    return {
        "header": RETURN_HEADER.decode("ascii"),
        "version": RETURN_VERSION,
        "team": packet.team,
        "player": packet.player,
        "message": packet.message,
        "message_name": packet.message_name,
    }


def packet_json(packet: AnyPacket) -> dict[str, object]:
    if isinstance(packet, GameControlData):
        return game_control_data_json(packet)
    if isinstance(packet, SplGameControlData):
        return spl_game_control_data_json(packet)
    return return_data_json(packet)
