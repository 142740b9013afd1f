"""Perception: the robot's camera image -> Percepts (goal posts, goals, beacons, ball).

Entry points: `perceptor.perceive(image, frame, table)` (one image), `perceptor.Perceptor` (the
stage object the player holds, with the committed colour table) and
`providers.make_percept_provider(config)` (vision by default, an oracle only when configured).
Works on pixels, joint angles and the inertial unit only; never imports the stadium.
"""
