"""End-to-end scenarios in physics: the whole chain from camera image to joints scores a goal."""

from robotstadium.experiments.episode import EpisodeConfig, run_episode
from robotstadium.localization.oracle import OracleConfig, OraclePerceptProvider
from robotstadium.player import Player, PlayerConfig


def test_real_vision_scores_with_the_ball_1m_ahead_facing_the_goal(tmp_path):
    cfg = EpisodeConfig(seed=1, robot_pose=(1.0, 0.0, 0.0), ball_xy_m=(2.0, 0.0), time_limit_s=60.0,
                        video=False, out_dir=tmp_path)
    summary = run_episode(cfg)
    assert summary["outcome"] == "goal", summary
    assert (tmp_path / "trace.jsonl").read_text().count("transition") >= 5
    assert (tmp_path / "field.png").exists() and (tmp_path / "summary.json").exists()


class _OracleVision:
    """Test double: percepts from the stadium's ground truth (only a test may do this)."""

    def __init__(self):
        self.sim = None
        self.provider = OraclePerceptProvider(OracleConfig(), seed=3)

    def __call__(self, frame, camera):
        if camera not in frame.images:
            return None
        truth = self.sim.truth()
        r = truth.robots[0]
        self.provider.config = OracleConfig(camera=camera)
        return self.provider.percepts(frame.time_s, (r.x_m, r.y_m, r.theta_rad), frame.joint_angles_rad,
                                      (truth.ball.x_m, truth.ball.y_m), frame.inertial_roll_rad, frame.inertial_pitch_rad)


def test_oracle_percepts_drive_the_behavior_to_a_goal(monkeypatch, tmp_path):
    import robotstadium.experiments.episode as episode

    oracle = _OracleVision()
    original = episode.Simulation

    def capture(*args, **kwargs):
        oracle.sim = original(*args, **kwargs)
        return oracle.sim

    monkeypatch.setattr(episode, "Simulation", capture)
    cfg = EpisodeConfig(seed=2, robot_pose=(0.8, 0.5, -0.5), ball_xy_m=(1.8, 0.2), time_limit_s=70.0, video=False)
    summary = run_episode(cfg, player_factory=lambda: Player(PlayerConfig(), perceptor=oracle))
    assert summary["outcome"] == "goal", summary
    assert summary["transition_counts"]["T10"] >= 1  # it got into kicking position itself
