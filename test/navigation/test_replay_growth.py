"""replay_soak's memory verdict (scripts/replay_monitor's trend_growth): a steady leak reads as
growth through minute medians that move by +-10 MB with the data in flight; a level run with a
low second minute does not."""
import pytest
from script_module import load_script

monitor = load_script("replay_monitor")


def test_a_steady_leak_reads_as_its_growth_through_the_noise():
    noise = [9.0, -7.0, 4.0, -10.0, 6.0, -3.0, 10.0, -8.0, 1.0, -2.0] * 3
    leak = [170.0 + 0.3 * m + noise[m] for m in range(29)]  # 0.3 MB a minute
    assert monitor.trend_growth(leak) == pytest.approx(0.3 * 28, abs=3.0)
    assert monitor.trend_growth(leak) > 5.0


def test_a_level_run_is_level_whatever_its_first_minute():
    level = [160.0] + [175.0 + (4.0 if m % 3 else -4.0) for m in range(28)]
    assert level[-1] - level[0] > 5.0  # the second minute against the last: a false alarm
    assert abs(monitor.trend_growth(level)) < 5.0


def test_a_line_is_its_rise_and_one_minute_none():
    assert monitor.trend_growth([1.0, 2.0, 3.0]) == pytest.approx(2.0)
    assert monitor.trend_growth([5.0]) == 0.0
