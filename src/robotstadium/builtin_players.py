"""The project's own players, registered under `robotstadium.players` (pyproject.toml).

- `paper`: the paper's field player alone (Table I): the experiment of `robotstadium run`.
- `paper-strict`: the same with every switch of behavior.field_player set to the paper's side
  (field_player_config.PAPER_SETTINGS, laid over the configuration), as far as the model allows.
- `goalkeeper`: the goalkeeper's automaton alone.
- `team`: the match player, the game-state layer and team roles above both automata.
- `paper-team`: the match player without roles: the paper's field player under the game-state
  layer (it obeys the GameController, kicks off, keeps out of set pieces), one like the other.
"""

from __future__ import annotations

from robotstadium.player_interface import PlayerContext


def paper(context: PlayerContext):
    from robotstadium.player import Player, PlayerConfig

    return Player(PlayerConfig(attack=context.attack, role="field_player", settings=context.settings),
                  field=context.field)


def paper_strict(context: PlayerContext):
    from dataclasses import replace

    from robotstadium.behavior.field_player_config import paper_rules
    from robotstadium.player import Player, PlayerConfig

    settings = context.settings
    behavior = replace(settings.behavior, field_player=paper_rules(settings.behavior.field_player))
    return Player(PlayerConfig(attack=context.attack, role="field_player", settings=replace(settings, behavior=behavior)),
                  field=context.field)


def goalkeeper(context: PlayerContext):
    from robotstadium.player import Player, PlayerConfig

    return Player(PlayerConfig(attack=context.attack, role="goalkeeper", settings=context.settings),
                  field=context.field)


def team(context: PlayerContext, roles_enabled: bool = True):
    from robotstadium.team_player import TeamPlayer, TeamPlayerConfig

    tuning = context.settings.behavior.team
    config = TeamPlayerConfig(team_number=context.team_number, player_number=context.player_number,
                              team_index=context.team_index, players_per_team=context.players_per_team,
                              start_pose=context.start_pose, walk=tuning.walk, roles=tuning.roles,
                              roles_enabled=roles_enabled,
                              relay_gamecontroller_packets=tuning.relay_gamecontroller_packets,
                              stop_below_mps=tuning.stop_below_mps, stop_below_radps=tuning.stop_below_radps)
    return TeamPlayer(config, context.settings, field=context.field)


def paper_team(context: PlayerContext):
    return team(context, roles_enabled=False)


__all__ = ["paper", "paper_strict", "goalkeeper", "team", "paper_team"]
