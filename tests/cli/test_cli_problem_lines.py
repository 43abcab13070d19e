"""A checker's range refusal on the command line: one line naming the file, the line, the field.

The line number is counted in the test's own text; the thrust limit is worked
out here from its definition (100,000 N, the motor files' limit, in ounces-force:
1 ozf = 0.028349523125 kg × 9.80665 m/s², both exact by definition).
"""

import pytest

from tests.helpers.cli import run_error

TEXT = """\
format = "tr10tui-worksheet"
version = 1
title = "Two stages"
motor_data = "report"

[rocket]
body_tube = "BT-20"
empty_weight_oz = 0.7
cd = 0.75

[[stage]]
motor = "C6-0"
airframe_oz = 0.45

[[stage]]
motor = "C6-7"
thrust_oz = 1e20
"""
#: Stage 2's thrust line, counted in TEXT.
THRUST_LINE = TEXT.splitlines().index("thrust_oz = 1e20") + 1
#: 100,000 N in ounces-force, by the definitions of the ounce and of standard gravity.
LIMIT_OZ = 100_000 / (0.028349523125 * 9.80665)


@pytest.fixture
def sheet(tmp_path):
    path = tmp_path / "two-stage.toml"
    path.write_text(TEXT)
    return path


@pytest.mark.parametrize("command", ["solve", "profile", "drag-free", "temperature"])
def test_the_thrust_of_stage_2_is_refused_naming_its_line(capsys, sheet, command):
    assert THRUST_LINE == 17  # the count above, checked by eye once
    err = run_error(capsys, command, sheet)  # exit 2, one line, no traceback
    assert err.startswith(f"tr10tui: {sheet}, line {THRUST_LINE}: stage[2].thrust_oz: "), err
    assert "average thrust" in err and f"{LIMIT_OZ:,.0f} oz" in err and "1e+20" in err


def test_every_problem_names_its_own_line(capsys, tmp_path):
    text = TEXT.replace('motor = "C6-0"', 'motor = "C6-0"\ncount = 13')
    count_line = text.splitlines().index("count = 13") + 1
    thrust_line = text.splitlines().index("thrust_oz = 1e20") + 1
    path = tmp_path / "w.toml"
    path.write_text(text)
    err = run_error(capsys, "solve", path)
    assert err.startswith(f"tr10tui: {path}, line {count_line}: stage[1].count: "), err
    assert f"; line {thrust_line}: stage[2].thrust_oz: " in err
    assert "at most 12" in err  # the largest cluster the form takes (limits.py: 12 motors)
