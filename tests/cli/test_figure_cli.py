"""``tr10tui figure KEY [FILE]``: a regenerated figure as text."""

import os
import re
import subprocess
import sys

import pytest

from tests.helpers.paths import ROOT, SAMPLE
from tr10tui.cli import main
from tr10tui.figures import charts
from tr10tui.worksheet import load, solve


@pytest.fixture(autouse=True)
def _terminal(monkeypatch):
    monkeypatch.setenv("COLUMNS", "80")
    monkeypatch.setenv("LINES", "24")


def test_figure_with_reading(capsys):
    assert main(["figure", "5a", str(SAMPLE)]) == 0
    out = capsys.readouterr().out
    assert "Figure 5A  A8: burnout altitude S_B" in out
    assert "S_B = 46.1 ft" in out  # docs/model.md §6.1, sample problem
    assert "1 (yours)" in out
    assert max(len(line) for line in out.splitlines()) <= 80
    assert "\x1b[" not in out


def test_bare_figure_against_weight(capsys):
    assert main(["figure", "9", "--against", "weight"]) == 0  # Figure 9 of Experiment 4 is Figure 1
    out = capsys.readouterr().out
    assert "density correction factor K" in out and "no operating point" in out


@pytest.mark.parametrize("key", ["12", "5C"])
def test_unknown_figure(key, capsys):
    assert main(["figure", key]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no such figure" in err


def _inside(line):
    """A printed plot line's data area: between the left frame (or a y tick) and the right."""
    left = re.match(r"^[^│┤├]*[│┤├]", line)
    return None if left is None or "│" not in line[left.end():] else \
        line[left.end():line.rindex("│")]


def test_piped_figure_names_each_curve_by_its_character():
    """Piped, with no colour to tell the curves apart, each is drawn with the character
    the legend gives it: at β_t = 10 (the right edge) the curves stand in the order of
    their values there, which come from the chart's data, not from the drawing.  Each
    curve's name is written at its right end: read a column left of the names."""
    env = dict(os.environ, COLUMNS="80", LINES="24", PYTHONPATH=str(ROOT))
    env.pop("NO_COLOR", None)
    done = subprocess.run([sys.executable, "-m", "tr10tui", "figure", "5A", str(SAMPLE)],
                          capture_output=True, text=True, env=env, cwd=ROOT, timeout=60)
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert "\x1b" not in out
    legend = next(line for line in out.splitlines() if line.startswith("W_I [oz]:"))
    named = dict((label, mark) for mark, label in
                 re.findall(r"  (\S) (\S+(?: \(yours\))?)", legend.removeprefix("W_I [oz]:")))
    chart = charts.chart_for_solution("5A", solve(load(SAMPLE)))
    assert sorted(named) == sorted(c.label + (" (yours)" if c.own else "") for c in chart.curves)
    assert len(set(named.values())) == len(named)  # one character each
    assert named["1 (yours)"] == "@"
    names = max(len(n) for n in named)
    edge = [area[-names - 2] for area in map(_inside, out.splitlines())
            if area and len(area) > names + 2]
    seen = [mark for mark in edge if mark in named.values()]
    by_height = sorted(chart.curves, key=lambda c: -c.y[-1])  # top of the plot first
    assert seen == [named[c.label + (" (yours)" if c.own else "")] for c in by_height]
    for name in named:  # each curve named at its end, as on the paper chart
        assert any(area.rstrip().endswith(name) for area in map(_inside, out.splitlines()) if area)
