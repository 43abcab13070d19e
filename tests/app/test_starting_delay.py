"""The motor picker's first delay: a booster's 0 only for a lower stage, never by default for
the top stage, whose delay ejects the parachute."""

from tr10tui.app.work_area.motor_list import MotorRow, starting_delay


def _c6(delays=(0, 3, 5, 7), gone=()):
    return MotorRow(kind="report", designation="C6", maker="Estes", class_="C", thrust_n=12.0,
                    burn_s=1.7, impulse_ns=10.0, diameter_mm=18.0, delays=delays,
                    gone_delays=gone)


def test_the_top_stage_starts_from_the_first_ejecting_delay_a_booster_from_zero():
    assert starting_delay(_c6(), None, booster=False) == 3  # C6 for the top stage: C6-3
    assert starting_delay(_c6(), None, booster=True) == 0  # for a lower stage: C6-0
    assert starting_delay(_c6(gone=(3,)), None, booster=False) == 5  # 3 s no longer made
    assert starting_delay(_c6(delays=(0,)), None, booster=False) == 0  # made only as a booster


def test_a_typed_or_current_delay_wins():
    assert starting_delay(_c6(), "C6-5", booster=False) == 5
    assert starting_delay(_c6(), "C6-5", booster=False, typed=7) == 7
    assert starting_delay(_c6(), "C6-0", booster=False) == 0  # as the stage has it
