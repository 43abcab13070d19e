"""The work area's words and units: thrust as a force (ozf, N), accelerations in g's, no
"(unitless)" in a message, huge and tiny numbers in scientific notation, the rod's field
and the warnings in the summary."""

import re

from tests.helpers.app import (
    WORKSHEETS,
    field_columns,
    problem,
    running,
    settle,
    step_text,
    summary,
    type_into,
)
from tr10tui.app import make_app
from tr10tui.worksheet import display_units as units
from tr10tui.worksheet import format as fmt

#: Newtons per ounce-force from the definitions (written out here, not read from the code):
#: 1 lb = 0.45359237 kg exactly, standard gravity 9.80665 m/s², 16 oz to the pound.
N_PER_OZF = 0.45359237 * 9.80665 / 16
#: Step 3's acceleration line as the solver writes it for the report's sample problem.
A_LINE = "a = N·T/(W − N·½W_p) − 1 = 28 oz. / 0.945 oz − 1 = 28.63 g"
#: A number of twelve digits or more: what a huge value printed in fixed notation looks like.
LONG_NUMBER = re.compile(r"\d{12,}")


def test_a_thrust_is_a_force_in_ozf_or_newtons():
    assert units.unit_label("ozf", "report") == "ozf" and units.unit_label("ozf", "metric") == "N"
    assert abs(units.to_display(28.0, "ozf", "metric") - 28.0 * N_PER_OZF) < 1e-12
    assert abs(units.to_report(28.0 * N_PER_OZF, "ozf", "metric") - 28.0) < 1e-12
    assert units.quantity(28.0, "ozf", 0, "metric") == f"{28 * N_PER_OZF:.1f} N"


def test_the_acceleration_line_says_ozf_and_gs_and_divides_newtons_by_newtons():
    assert units.convert_text(A_LINE, "report") == \
        "a = N·T/(W − N·½W_p) − 1 = 28 ozf / 0.945 oz − 1 = 28.63 g's"
    # In metric both forces are newtons (grams over newtons would not divide), one decimal
    # more than the ounces (a newton is 3.6 ozf).
    assert units.convert_text(A_LINE, "metric") == (
        f"a = N·T/(W − N·½W_p) − 1 = {28 * N_PER_OZF:.1f} N / {0.945 * N_PER_OZF:.4f} N − 1 "
        "= 28.63 g's")
    # A message about the thrust, in either system.
    message = "the rocket cannot lift off: 28 oz of average thrust does not exceed its 30 oz"
    assert "28 ozf of average thrust" in units.convert_message(message, "report")
    assert f"{28 * N_PER_OZF:.1f} N of average thrust" in units.convert_message(message, "metric")
    # Grams stay grams: a "g" after a number elsewhere is not an acceleration.
    assert units.convert_text("lift-off weight 1600 g (56.4 oz)", "report") == \
        "lift-off weight 1600 g (56.4 oz)"


def test_a_plain_number_has_no_unit_to_name_in_a_message():
    for system in ("report", "metric"):
        m = units.convert_message
        assert m("drag coefficient C_D is missing: enter a number of (unitless)", system) == \
            "drag coefficient C_D is missing: enter a number"
        assert m("drag coefficient C_D must be more than zero (unitless), not -1", system) == \
            "drag coefficient C_D must be more than zero, not -1"


def test_huge_and_tiny_numbers_are_written_in_scientific_notation():
    assert fmt.number(1e20, 3) == "1.00e+20"
    assert fmt.number(-2.5e9, 0) == "-2.50e+09"
    assert fmt.number(9_999_999.4, 0) == "9999999"  # below ten million: as before
    assert fmt.number(5.89e-11, 2) == "5.89e-11"  # not a zero that hides it
    assert fmt.number(1e-15, 2) == "0.00"  # the rounding noise of a zero
    assert fmt.number(-0.001, 2) == "0.00"  # never "-0.00"
    assert fmt.number(0.0, 2) == "0.00" and fmt.number(float("inf"), 2) == "—"
    # An input of 1e20 oz, as format.given writes it into step 1's lines.
    line = "Rocket empty weight = 100000000000000000000 oz."
    assert units.convert_text(line, "report") == "Rocket empty weight = 1.00e+20 oz."
    assert units.convert_text(line, "metric") == \
        f"Rocket empty weight = {1e20 * 28.349523125:.2e} g"
    assert units.quantity(1e20, "oz3", 3, "metric") == f"{1e20 * 28.349523125:.2e} g"
    # Digits that are part of a name are no number.
    assert units.convert_text("from the motor file 20230101_estes.eng", "report") == \
        "from the motor file 20230101_estes.eng"


async def test_the_work_area_in_metric_with_strange_values_and_warnings():
    app = make_app()  # the report's sample problem: an A8-3, 28 oz of thrust
    async with running(app, (120, 40)) as pilot:
        thrust = app.query_one("#stage-1-thrust")
        assert field_columns(app, "stage-1-thrust")[:2] == ("Average thrust T", "ozf")
        assert "a = 28.63 g's" in step_text(app, "3")
        await pilot.press("f4")  # metric
        assert field_columns(app, "stage-1-thrust")[1] == "N"
        assert thrust.placeholder == f"{28 * N_PER_OZF:.3f}"  # 4 significant digits
        step3 = step_text(app, "3")
        assert f"{28 * N_PER_OZF:.1f} N / " in step3 and "g's" in step3
        # Grams are "g"; an acceleration is in g's, never "g".
        assert all(line.endswith(" g's") for line in step3.splitlines() if line.startswith("a ="))
        await pilot.press("f4")
        # A C_D that is not a number: the message names no "(unitless)".
        await type_into(pilot, "cd", "abc")
        assert "C_D" in problem(app, "cd") and "unitless" not in problem(app, "cd")
        await type_into(pilot, "cd", "0.75")
        # 1e20 oz: no model rocket's weight (worksheet/plausible.py): refused in words, the
        # number written in scientific notation, never as 21 digits.
        await type_into(pilot, "empty-weight", "1e20")
        shown = summary(app) + "\n" + "\n".join(step_text(app, n) for n in ("1", "3"))
        assert not LONG_NUMBER.search(shown), shown
        assert "must be 0.01 to 1,000 oz" in step_text(app, "1") and "1e+20" in step_text(app, "1")

        # The summary shows the warnings, and the rod's field answers the rod's.
        assert await app.files.open_file(WORKSHEETS / "big-bertha.toml")  # slow off a 3 ft rod
        await settle(pilot)
        warnings = app.query_one("#summary-warnings")
        assert "3 ft launch rod" in warnings.render().plain
        # Off a rod the speed grows as the square root of its length (constant thrust, drag
        # negligible so slow): 20 ft is 2.6 times faster than 3 ft, well past the fins' 44 ft/s
        # from the 29 ft/s the warning gives.
        await type_into(pilot, "site-rod", "20")
        await settle(pilot)
        assert app.worksheet.site_rod_length_ft == 20.0
        assert "launch rod" not in warnings.render().plain
        assert not warnings.display
