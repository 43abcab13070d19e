"""The one number checker of the studies and the study commands (D10): its words.

The expected sentences are written out here as a person should read them; the
unit word is the one the caller gives, and a pure number has none.
"""

import math

import numpy as np
import pytest

from tests.helpers.cli import run_error
from tests.helpers.paths import DATA, WORKSHEETS
from tests.helpers.study import write_worksheet
from tr10tui.errors import InputError
from tr10tui.studies.checks import (
    check_number,
    check_numbers,
    check_whole,
    range_words,
    require_area,
    require_single_stage,
)
from tr10tui.studies.rocket import study_rocket
from tr10tui.worksheet import Stage, Worksheet, load


def message(call, *args, **kwargs) -> str:
    with pytest.raises(InputError) as caught:
        call(*args, **kwargs)
    return str(caught.value)


@pytest.mark.parametrize("unit, low, high, above, words", [
    ("ounces", 0.0, math.inf, False, "zero or more ounces"),
    ("inches", 0.0, math.inf, True, "more than zero inches"),
    ("°F", -60.0, 130.0, False, "between -60 and 130 °F"),
    ("ft", -1500.0, 36000.0, False, "between -1,500 and 36,000 ft"),
    ("ft/s", 2.0, math.inf, False, "at least 2 ft/s"),
    ("mm", 2.5, math.inf, True, "more than 2.5 mm"),
    ("ft", -math.inf, 36000.0, False, "at most 36,000 ft"),
    ("unitless", 0.0, math.inf, False, "zero or more"),
    ("", 0.0, math.inf, True, "more than zero"),
])
def test_range_words(unit, low, high, above, words):
    assert range_words(unit, low, high, above=above) == words


def test_a_number_in_range_comes_back_as_a_float():
    assert check_number(3, "rod length", "feet", above=True) == 3.0
    assert isinstance(check_number(np.float32(2.5), "rod length", "feet"), float)
    assert check_number(0, "safe speed", "ft/s") == 0.0  # zero is allowed unless above=True


@pytest.mark.parametrize("value, kwargs, words", [
    (0, {"above": True}, "rod length must be more than zero feet, not 0"),
    (-3, {}, "rod length must be zero or more feet, not -3"),
    ("long", {}, "rod length must be a number of feet, not 'long'"),
    (True, {}, "rod length must be a number of feet, not True"),
    (None, {}, "rod length must be a number of feet, not None"),
    (math.nan, {}, "rod length must be a finite number of feet, not nan"),
    (math.inf, {}, "rod length must be a finite number of feet, not inf"),
    (40.0, {"low": 1.0, "high": 30.0}, "rod length must be between 1 and 30 feet, not 40"),
])
def test_number_refusals_name_the_quantity_and_unit(value, kwargs, words):
    assert message(check_number, value, "rod length", "feet", **kwargs) == words


@pytest.mark.parametrize("value, words", [
    ("high", "C_D must be a number, not 'high'"),
    (math.nan, "C_D must be a finite number, not nan"),
    (-0.5, "C_D must be zero or more, not -0.5"),
])
def test_a_pure_number_has_no_unit_in_the_words(value, words):
    for unit in ("unitless", ""):
        text = message(check_number, value, "C_D", unit)
        assert text == words
        assert "unitless" not in text and " of " not in text and "()" not in text


def test_the_error_names_its_field():
    with pytest.raises(InputError) as caught:
        check_number(-1, "a booster airframe weight", "ounces", field="airframe_oz")
    assert caught.value.field == "airframe_oz"
    with pytest.raises(InputError) as caught:
        check_number(-1, "rod length", "feet")
    assert caught.value.field == "rod length"


def test_arrays_name_the_first_value_refused():
    got = check_numbers([[0.0, 1.0], [2.0, 3.0]], "payload", "ounces")
    assert got.tolist() == [0.0, 1.0, 2.0, 3.0]
    assert message(check_numbers, [0.0, -1.0, -2.0], "payload", "ounces") == \
        "each payload must be zero or more ounces, not -1"
    assert message(check_numbers, [1.0, np.nan], "drag coefficient C_D") == \
        "each drag coefficient C_D must be a finite number, not nan"
    assert message(check_numbers, [10.0, 200.0], "launch temperature", "°F", low=-60.0,
                   high=130.0) == "each launch temperature must be between -60 and 130 °F, not 200"
    assert "at least one" in message(check_numbers, [], "payload", "ounces")
    assert message(check_numbers, ["a", "b"], "payload", "ounces") == \
        "each payload must be a number of ounces"


@pytest.mark.parametrize("value, words", [
    (0, "motors in the cluster must be 1 to 12, not 0"),
    (13, "motors in the cluster must be 1 to 12, not 13"),
    (2.5, "motors in the cluster must be a whole number, not 2.5"),
    (True, "motors in the cluster must be a whole number, not True"),
    ("3", "motors in the cluster must be a whole number, not '3'"),
])
def test_whole_numbers(value, words):
    assert message(check_whole, value, "motors in the cluster", 1, 12) == words


def test_whole_numbers_in_range_and_large_bounds():
    assert check_whole(np.int64(4), "stage", 1, 4) == 4
    assert message(check_whole, 1, "the number of points", 2, 2_000_000) == \
        "the number of points must be 2 to 2,000,000, not 1"


def test_what_a_study_needs_of_its_rocket():
    two = study_rocket(load(WORKSHEETS / "two-stage.toml"))
    assert message(require_single_stage, two, "The cluster study") == (
        "The cluster study works on a single-stage rocket (one stage, clustered or not); "
        "this worksheet has 2 stages")
    typed = study_rocket(Worksheet(empty_weight_oz=0.43, cda_in2=0.3, cd=None,
                                   stages=[Stage("A8-3")]))
    assert "needs the body diameter" in message(require_area, typed, "A plot against C_D")
    sample = study_rocket(load(WORKSHEETS / "sample-problem.toml"))
    assert require_area(sample, "x") == pytest.approx(math.pi * sample.diameter_in**2 / 4)


# --------------------------------------------------------------------------- the commands


def test_a_study_command_names_the_file_not_the_rockets_title(capsys):
    bad = DATA / "worksheets" / "cannot-lift-off.toml"  # title = "Bad"
    line = bad.read_text().splitlines().index('motor = "A8-3"') + 1  # where the motor is named
    for command in ("drag-free", "sweep", "optimize-weight", "temperature"):
        err = run_error(capsys, command, bad, *(["cd"] if command == "sweep" else []))
        assert err.startswith(f"tr10tui: {bad}, line {line}: stage[1].motor: "), err
        assert "Bad:" not in err


def test_a_study_refusal_names_the_file(capsys, tmp_path):
    path = write_worksheet(tmp_path, stages=(("C6-0", 1, 0.45), ("C6-7", 1, None)))
    err = run_error(capsys, "cluster-study", path)
    assert err.startswith(f"tr10tui: {path}: The cluster study works on a single-stage rocket")


def test_command_options_use_the_same_words(capsys, tmp_path):
    path = write_worksheet(tmp_path)
    assert run_error(capsys, "rank-motors", path, "--rod-ft", "0") == \
        f"tr10tui: {path}: --rod-ft: rod length must be more than zero and at most 1,000 feet, " \
        "not 0\n"
    assert run_error(capsys, "cluster-study", path, "--max-payload", "-2") == \
        f"tr10tui: {path}: --max-payload must be more than zero ounces, not -2\n"
    assert run_error(capsys, "temperature", path, "--step", "0") == \
        f"tr10tui: {path}: --step must be more than zero °F, not 0\n"
    assert run_error(capsys, "temperature", path, "--from", "50", "--to", "10") == \
        f"tr10tui: {path}: --to must be at least 50 °F, not 10\n"


def test_a_saved_setting_out_of_range_names_the_file_and_the_key(capsys, tmp_path):
    path = write_worksheet(tmp_path, extra="\n[studies.rank_motors]\nrod_ft = -1.0\n")
    assert run_error(capsys, "rank-motors", path) == \
        f"tr10tui: {path}: [studies.rank_motors] rod_ft: rod length must be more than zero and " \
        "at most 1,000 feet, not -1\n"
    # The option given wins, and is the one named.
    assert run_error(capsys, "rank-motors", path, "--rod-ft", "5000") == \
        f"tr10tui: {path}: --rod-ft: rod length must be more than zero and at most 1,000 feet, " \
        "not 5000\n"


def test_the_studies_accept_what_the_worksheet_accepts(tmp_path):
    # The studies' limits (studies/limits.py) are the worksheet's: a value the
    # worksheet takes, a study takes; a value it refuses, a study refuses.
    from tr10tui.studies.sweep import sweep
    from tr10tui.studies.temperature import temperature_study
    from tr10tui.worksheet import solve

    rocket = study_rocket(load(write_worksheet(tmp_path)))
    for temperature, site in ((130.0, 36000.0), (-60.0, -1500.0), (130.5, 36000.5),
                              (-60.5, -1500.5)):
        ws = load(write_worksheet(tmp_path, name="edge.toml", site=(site, temperature)))
        takes = solve(ws).ok
        assert takes is (-60 <= temperature <= 130), (temperature, site)
        if takes:
            temperature_study(rocket, [temperature])
            sweep(rocket, "site-altitude", values=[site])
        else:
            with pytest.raises(InputError, match="between"):
                temperature_study(rocket, [temperature])
            with pytest.raises(InputError, match="between"):
                sweep(rocket, "site-altitude", values=[site])
