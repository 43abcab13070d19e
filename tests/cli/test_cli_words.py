"""The words and units of the command line's outputs (issue 14, "Words and units").

* one name for the density factor, the report's K ("a correction factor (K) for density",
  TR-10 p. 9, Figure 1): never "sigma", "σ" or "density ratio" in what a user reads; the
  JSON says "K", with "sigma" kept beside it for one version;
* no "(unitless)" in a message about a plain number (C_D);
* a huge or tiny input is written in scientific notation, three significant digits, as
  the work area writes one, never as 21 digits or rounded to "0.0001";
* a thrust is a force, "ozf"; an acceleration is in g's ("g" is grams).

Each test reads the output (the CLI through ``main``, or the solver's messages) and checks
the words; the numbers come from the report's sites and the density law written out in
tests.helpers.study, not from the code under test.
"""

import dataclasses
import re

import pytest

from tests.helpers.cli import run_json
from tests.helpers.paths import SAMPLE, WORKSHEETS
from tests.helpers.study import A8, sigma, write_worksheet
from tr10tui.cli import main
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet import load, solve

#: The other names the density factor has had in the outputs.
OLD_NAMES = re.compile(r"sigma|σ|density ratio", re.IGNORECASE)
#: A number of twelve digits or more: a huge value printed in fixed notation.
LONG_NUMBER = re.compile(r"\d{12,}")
#: The report's Experiment 4 sites (altitude ft, temperature °F), as its text gives them.
REPORT_SITES = {"Standard": (0.0, 59.0), "Denver": (5000.0, 90.0), "Pike's": (14110.0, 40.0)}


def _out(capsys, *args) -> str:
    assert main([*map(str, args)]) == 0
    return capsys.readouterr().out


def test_the_temperature_study_names_k_the_density_factor(capsys):
    out = _out(capsys, "temperature", WORKSHEETS / "denver.toml")
    assert not OLD_NAMES.search(out), out
    k = sigma(5000.0, 90.0)  # the worksheet's site: 5,000 ft, 90 °F
    assert f"this worksheet (5,000 ft, 90 °F, K {k:.3f}):" in out
    for name, site in REPORT_SITES.items():
        line = next(x for x in out.splitlines() if x.strip().startswith(name))
        assert f": K {sigma(*site):.3f}, apogee " in line, line
    assert "K: the density factor" in out


def test_the_temperature_json_says_k_with_sigma_as_an_alias(capsys):
    data = run_json(capsys, "temperature", WORKSHEETS / "denver.toml")
    sites = [data["current"], *data["cases"]]
    for case in sites:
        keys = list(case)
        assert keys.index("K") + 1 == keys.index("sigma")  # the alias beside it
        assert case["K"] == case["sigma"]
        assert case["K"] == pytest.approx(sigma(case["altitude_ft"], case["temperature_f"]),
                                          rel=1e-9)
    assert {c["name"].split(" ")[0] for c in data["cases"]} == set(REPORT_SITES)


@pytest.mark.parametrize("form", [[], ["--markdown"]])
def test_the_solution_says_k_the_density_factor(capsys, form):
    out = _out(capsys, "solve", WORKSHEETS / "denver.toml", *form)
    assert not OLD_NAMES.search(out), out
    k = sigma(5000.0, 90.0)
    assert f"K = {k:.3f} (the density factor at 5000 ft and 90 °F; 1 at sea level and 59 °F)" \
        in out.replace("\\", "")  # Markdown may escape the brackets


@pytest.mark.parametrize(("cd", "expected"), [
    (None, "drag coefficient C_D is missing: enter a number"),
    ("abc", "drag coefficient C_D must be a number, not 'abc'"),
    (float("nan"), "drag coefficient C_D is not a number (NaN): enter a number"),
    (-1.0, "drag coefficient C_D must be more than zero, not -1"),
])
def test_a_plain_number_names_no_unit_in_its_message(cd, expected):
    """C_D has no unit: its messages say "a number", never "a number of (unitless)"."""
    ws = dataclasses.replace(load(SAMPLE), cd=cd, cda_in2=None)
    messages = [p.message for p in solve(ws).problems]
    assert messages == [expected]


def test_a_number_with_a_unit_still_names_it():
    ws = dataclasses.replace(load(SAMPLE), empty_weight_oz="abc")
    assert [p.message for p in solve(ws).problems] == \
        ["rocket empty weight must be a number of ounces, not 'abc'"]


def test_given_inputs_huge_and_tiny_in_scientific_notation():
    # Three significant digits in exponent form, as the work area writes a huge number.
    assert fmt.given(1e20) == "1.00e+20" and fmt.given(-2.5e9) == "-2.50e+09"
    assert fmt.given(7e-05) == "7.00e-05"  # four decimals would print "0.0001"
    assert fmt.given(9_999_999) == "9999999" and fmt.given(0.0001) == "0.0001"
    assert fmt.given(0.43) == "0.43" and fmt.given(28.0) == "28" and fmt.given(0.0) == "0"
    assert fmt.given(1e-13) == "0"  # the rounding noise of a zero


def test_the_printed_page_gives_a_huge_input_in_scientific_notation(tmp_path, capsys):
    path = write_worksheet(tmp_path, empty=1e20)  # refused (no model rocket), still printed
    assert main(["print", str(path)]) == 0
    page = capsys.readouterr().out
    assert "Rocket empty weight</td><td>1.00e+20 oz<" in page
    assert not LONG_NUMBER.search(page)


def test_a_tiny_typed_cda_is_shown_as_it_is(tmp_path, capsys):
    """C_DA 0.00007 in² (plausible: the range starts at 0.00005) is not "0.0001 in²"."""
    path = write_worksheet(tmp_path, cda=0.00007)
    out = _out(capsys, "solve", path)
    assert "0.0001 in²" not in out
    shown = re.search(r"^\s*C_DA = (\S+) in²$", out, re.MULTILINE)[1]
    assert float(shown) == pytest.approx(7e-05, rel=1e-9)
    assert main(["print", str(path)]) == 0
    assert "(given)</td><td>7.00e-05 in²<" in capsys.readouterr().out


def test_a_motor_charts_thrust_is_in_ounce_force(capsys):
    out = _out(capsys, "figure", "5A", SAMPLE)
    thrust = f"{A8['thrust']:g}"  # the report's A8: 28 oz of average thrust
    assert f"T = {thrust} ozf, t_b = " in out
    assert f"T = {thrust} oz," not in out


@pytest.mark.parametrize("form", [[], ["--markdown"]])
def test_the_solution_gives_the_thrust_in_ozf_and_the_acceleration_in_gs(capsys, form):
    """Step 3 of the report's sample problem: a = T/(W_I − ½W_p) − 1 with the A8's 28 oz of
    thrust and W_I − ½W_p = 1.00 − ½·0.110 = 0.945 oz: 28/0.945 − 1 = 28.63 g's."""
    out = _out(capsys, "solve", SAMPLE, *form).replace("\\", "")
    a = A8["thrust"] / (0.43 + A8["weight"] - A8["prop"] / 2) - 1
    assert f"= {A8['thrust']:g} ozf / 0.945 oz − 1 = {a:.2f} g's" in out
    assert f"({A8['thrust']:g} ozf for the A8)" in out
    assert not re.search(r"\d g$|\d g\)|28 oz\.", out, re.MULTILINE)


def test_the_printed_page_gives_the_thrust_in_ozf_and_the_acceleration_in_gs(capsys):
    assert main(["print", str(SAMPLE)]) == 0
    page = capsys.readouterr().out
    assert "28 ozf / 0.945 oz − 1 = 28.63 g&#x27;s" in page and "28 oz." not in page


def test_the_profile_panels_say_gs_and_ounce_force(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "120")
    monkeypatch.setenv("LINES", "40")
    out = _out(capsys, "profile", SAMPLE)
    assert "net acceleration [g's] against t [s]" in out and "drag [ozf] against t [s]" in out
    assert "[g]" not in out and "[oz]" not in out



def test_a_library_motors_average_thrust_is_in_ounce_force(tmp_path, capsys):
    """Today's motors: the note works the average thrust out of the file's impulse and burn
    time; the result is a force (1 N = 1/0.278013851 ozf: 1 ozf = 0.028349523125 kg × g0)."""
    text = SAMPLE.read_text(encoding="utf-8").replace('motor_data = "report"',
                                                       'motor_data = "current"')
    path = tmp_path / "today.toml"
    path.write_text(text, encoding="utf-8")
    out = _out(capsys, "solve", path)
    found = re.search(r"impulse/burn time = ([\d.]+) N·s / ([\d.]+) s = ([\d.]+) (\S+);", out)
    assert found, out
    impulse, burn, thrust, unit = found.groups()
    assert unit == "ozf"
    ozf_per_n = 1 / (0.028349523125 * 9.80665)
    assert float(thrust) == pytest.approx(float(impulse) / float(burn) * ozf_per_n, rel=2e-3)
