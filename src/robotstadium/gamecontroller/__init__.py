"""gamecontroller stage: the referee box's protocol, as the player and the simulated referee use it.

- `constants`, `packets`, `codec`, `spl`: the packets (Humanoid League v12, return v2, SPL v18)
  as frozen data, strict decoders raising `PacketError(reason)`, encoders, `PacketDecoder` counts.
- `sender.PacketBuilder`: referee values -> the 688 bytes (the simulated referee uses it).
- `tracker.GameStateTracker`: the player's game state from the bytes it receives (sans-IO):
  `tracker.feed_many(frame.received, frame.time_s)`, then `tracker.state(time_s)`; what the
  player does with it is the behavior's (behavior/game_state.py).
- `team_message`: the teammates' 24-byte messages and their receiver.
- `client.GameControllerClient`, `sender.GameControllerSender`: the same bytes over UDP.
"""
