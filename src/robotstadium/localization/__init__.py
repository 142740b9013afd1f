"""Localization: where the camera looks, where the robot is, where the ball is and goes.

camera_geometry  joint angles + IMU -> CameraPose; pixel <-> ray <-> ground; bearings
landmarks        the map (posts by colour and side, beacons) and how percepts name it
triangulation    pose from landmark bearings (inscribed arc, resection), remembered sightings
particle_models  the particle filter's motion and sensor models, resampling, cluster estimate
self_locator     SelfLocator: odometry + Percepts -> RobotPose (augmented MCL)
ball_filter      BallFilter: ball percepts + RobotPose -> BallEstimate (Kalman, friction, jumps)
frames           robot frame <-> field frame
oracle           OraclePerceptProvider: truth + noise -> Percepts (tests and benchmarks only)
synthetic_walk   a made-up walk with oracle percepts, for the tests and bench
bench            `python -m robotstadium.localization.bench`: the figures as JSON
"""
