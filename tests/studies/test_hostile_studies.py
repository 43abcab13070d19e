"""The study commands against hostile worksheets: bounded work, words, titles made visible.

* Titles (and notes) are printed with their control characters made visible and
  long titles cut (``tr10tui.textsafe.visible``): the expected heading is built
  here from the title given, by the escapes textsafe documents.
* The bounds: at most 1,000 flights read (a worksheet's [[flights]], or
  --apogee given), at most 100,000 sweep points or table rows; each refused in
  words naming the file.
* A setting refused names where it came from: the option, or the file's table and key.
* Experiment 2 over many flights is one vectorized bisection: each C_D found
  is the one an independent integrator (``tests/helpers/oracle.py``) flew, and a
  thousand flights take well under the rule's few seconds.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
import tomli_w

from tests.helpers import oracle
from tests.helpers.cli import run_error
from tr10tui.cli import main
from tr10tui.physics.inverse import cd_each
from tr10tui.studies.limits import MAX_FLIGHTS, MAX_POINTS

HOSTILE_TITLE = "Alpha\n\x1b[2J\x1b]0;x\x07\u202eIII"
#: The title as textsafe.visible shows it (its documented escapes, written out here).
SHOWN_TITLE = "Alpha\\n\\x1b[2J\\x1b]0;x\\x07\\u202eIII"
_RAW = ("\x1b", "\x07", "\u202e", "\r")


def worksheet(tmp_path, title="Hostile", extra=""):
    path = tmp_path / "rocket.toml"
    head = tomli_w.dumps({"format": "tr10tui-worksheet", "version": 1, "title": title})
    path.write_text(head + '[rocket]\nbody_tube = "BT-20"\nempty_weight_oz = 1.2\ncd = 0.75\n'
                    '[[stage]]\nmotor = "C6-5"\n' + extra, encoding="utf-8")
    return path


def run_ok(capsys, *argv):
    assert main([str(a) for a in argv]) == 0, capsys.readouterr().err
    out = capsys.readouterr()
    assert out.err == ""
    return out.out


COMMANDS = [["drag-free"], ["temperature"], ["sweep", "cd"], ["optimize-weight"],
            ["rank-motors"], ["cluster-study"], ["staging-study"], ["measure-cd", "--apogee", "300"]]


@pytest.mark.parametrize("command", COMMANDS, ids=lambda c: " ".join(c))
def test_a_title_is_shown_with_its_control_characters_visible(tmp_path, capsys, command):
    path = worksheet(tmp_path, HOSTILE_TITLE)
    out = run_ok(capsys, command[0], path, *command[1:])
    assert not any(ch in out for ch in _RAW)
    first = out.splitlines()[0]
    assert first.startswith(SHOWN_TITLE + ":"), first


def test_a_long_title_is_cut_with_its_length(tmp_path, capsys):
    title = "x" * 1000  # the longest a worksheet file may hold (worksheet/schema.py)
    out = run_ok(capsys, "drag-free", worksheet(tmp_path, title))
    assert out.splitlines()[0].startswith("x" * 200 + "… (1,000 characters): with and without")


def test_a_measured_flight_s_note_is_shown_visible(tmp_path, capsys):
    extra = '[[flights]]\napogee_ft = 300.0\nnote = "calm\\u001b[31m morning"\n'
    out = run_ok(capsys, "temperature", worksheet(tmp_path, extra=extra))
    assert "calm\\x1b[31m morning" in out and "\x1b" not in out


def test_at_most_a_thousand_flights_are_read(tmp_path, capsys):
    many = "[[flights]]\napogee_ft = 300.0\n" * (MAX_FLIGHTS + 1)
    path = worksheet(tmp_path, extra=many)
    for command in (["measure-cd"], ["drag-free"], ["temperature"]):
        err = run_error(capsys, command[0], path)
        assert err == (f"tr10tui: {path}: [[flights]]: {MAX_FLIGHTS + 1:,} flights: a study "
                       f"reads at most {MAX_FLIGHTS:,}\n")
    given = ["--apogee", "300"] * (MAX_FLIGHTS + 1)
    assert "a study reads at most 1,000" in run_error(capsys, "measure-cd", path, *given)


def test_a_thousand_flights_are_measured_at_once(tmp_path, capsys):
    path = worksheet(tmp_path, extra="[[flights]]\napogee_ft = 300.0\n" * MAX_FLIGHTS)
    start = time.perf_counter()
    out = run_ok(capsys, "measure-cd", path)
    assert time.perf_counter() - start < 3.0
    assert f"from {MAX_FLIGHTS} flight(s)" in out


def test_cd_each_recovers_the_c_d_the_oracle_flew():
    """Flights of one rocket at known C_Ds and densities, flown by the independent integrator."""
    rng = np.random.default_rng(3)
    cds = rng.uniform(0.3, 1.5, 40)
    sigmas = rng.uniform(0.6, 1.1, 40)
    w, wp, thrust, t_b, area = 1.0, 0.11, 28.0, 0.32, 0.44
    apogees = np.array([oracle.fly(w, wp, thrust, t_b, cd * area, s)["apogee"]
                        for cd, s in zip(cds, sigmas, strict=True)])
    times = np.array([t_b + oracle.fly(w, wp, thrust, t_b, cd * area, s)["t_c"]
                      for cd, s in zip(cds, sigmas, strict=True)])
    got, reasons = cd_each("apogee", apogees, w, wp, thrust, t_b, area, sigmas)
    assert reasons == [None] * 40
    np.testing.assert_allclose(got, cds, rtol=1e-6)
    got, _ = cd_each("time", times, w, wp, thrust, t_b, area, sigmas)
    np.testing.assert_allclose(got, cds, rtol=1e-6)
    # One out of reach among them: only it is refused, in words.
    apogees[5] = 0.01
    got, reasons = cd_each("apogee", apogees, w, wp, thrust, t_b, area, sigmas)
    assert np.isnan(got[5]) and "below what even C_D = 100 gives" in reasons[5]
    assert sum(r is not None for r in reasons) == 1


def test_sweep_and_table_points_are_bounded(tmp_path, capsys):
    path = worksheet(tmp_path)
    err = run_error(capsys, "sweep", path, "cd", "--points", "2000000")
    assert f"2 to {MAX_POINTS:,}" in err and str(path) in err
    for extra in ([], ["--max-payload", "5"]):
        err = run_error(capsys, "cluster-study", path, "--points", "1000000000", *extra)
        assert f"2 to {MAX_POINTS:,}" in err and str(path) in err


def test_a_sweep_stays_in_the_plausible_ranges(tmp_path, capsys):
    path = worksheet(tmp_path)
    err = run_error(capsys, "sweep", path, "cd", "--from", "0", "--to", "1e300")
    assert "each drag coefficient C_D must be at most 10, not" in err
    err = run_error(capsys, "sweep", path, "diameter", "--to", "1e300")
    assert "each body diameter must be at most 40 inches, not" in err


def test_a_saved_sweep_setting_names_its_key(tmp_path, capsys):
    path = worksheet(tmp_path, extra='[studies.sweep]\nparameter = "cd"\npoints = 5000000\n')
    err = run_error(capsys, "sweep", path)
    assert f"{path}: [studies.sweep] points: the number of points must be 2 to 100,000" in err


def test_an_implausible_number_is_refused_naming_its_field(tmp_path, capsys):
    path = worksheet(tmp_path).read_text().replace('motor = "C6-5"', 'motor = "C6-5"\n'
                                                                   'thrust_oz = 1e200')
    (tmp_path / "big.toml").write_text(path)
    for command in COMMANDS:
        err = run_error(capsys, command[0], tmp_path / "big.toml", *command[1:])
        assert "stage[1].thrust_oz: average thrust must be 0.01 to 359,694 oz" in err, err


def test_a_launch_rod_has_a_length_limit(tmp_path, capsys):
    err = run_error(capsys, "rank-motors", worksheet(tmp_path), "--rod-ft", "1e308")
    assert "--rod-ft: rod length must be more than zero and at most 1,000 feet" in err
