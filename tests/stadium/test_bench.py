"""The bench's own arithmetic (its figures are measured, not asserted; only their meaning is tested)."""

from robotstadium.stadium.bench import render_ms, steal_share


def test_steal_share_is_the_stolen_fraction_of_all_cpu_time():
    before = [100, 0, 10, 500, 0, 0, 0, 20]
    after = [160, 0, 20, 600, 0, 0, 0, 50]  # 60 + 10 + 100 + 30 = 200 ticks, 30 stolen
    assert steal_share(before, after) == 0.15
    assert steal_share(None, after) is None
    assert steal_share(before, before) is None


def test_render_ms_measures_a_positive_time():
    assert render_ms(count=3) > 0.0
