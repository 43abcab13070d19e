"""The line of a worksheet's file that a checker's problem was read from (worksheet/where.py).

Each expected line number is counted here in the test's own text (the index of
the line in ``TEXT.splitlines()``), never taken from tr10tui's locator.
"""

from tr10tui.worksheet import Stage, Worksheet, loads, solve
from tr10tui.worksheet.where import field_line, file_problems, in_file, key_path, problems_text

TEXT = """\
# two stages, the booster's thrust typed far beyond any motor
format = "tr10tui-worksheet"
version = 1
title = "Two stages"
motor_data = "report"

[rocket]
body_tube = "BT-20"
empty_weight_oz = 0.7
cd = 0.75

[site]
temperature_f = 500.0

[[stage]]
motor = "C6-0"
airframe_oz = 0.45

[[stage]]
motor = "C6-7"
thrust_oz = 1e20
"""
LINES = TEXT.splitlines()


def line_of(text_line: str, occurrence: int = 1) -> int:
    """The 1-based number of the ``occurrence``-th line of TEXT that reads ``text_line``."""
    found = [n for n, line in enumerate(LINES, start=1) if line == text_line]
    return found[occurrence - 1]


def test_a_field_names_its_key_path():
    assert key_path("stage[2].thrust_oz") == ("stage", 1, "thrust_oz")
    assert key_path("rocket.cd") == ("rocket", "cd")
    assert key_path("motor_data") == ("motor_data",)
    assert key_path("stage[0].count") is None  # fields are 1-based
    assert key_path("not a field") is None


def test_each_problem_names_the_line_its_value_was_read_from():
    ws = loads(TEXT, "t.toml")
    sol = solve(ws)
    fields = [p.field for p in sol.problems]
    assert fields == ["site.temperature_f", "stage[2].thrust_oz"]
    assert field_line(ws, "stage[2].thrust_oz") == line_of("thrust_oz = 1e20")
    assert field_line(ws, "site.temperature_f") == line_of("temperature_f = 500.0")
    text = problems_text(ws, sol.problems)
    first, second = text.split("; ")
    assert first.startswith(f"line {line_of('temperature_f = 500.0')}: site.temperature_f: ")
    assert second.startswith(f"line {line_of('thrust_oz = 1e20')}: stage[2].thrust_oz: ")
    assert file_problems("t.toml", ws, sol.problems) == f"t.toml, {text}"


def test_a_key_left_out_names_its_table():
    ws = loads(TEXT, "t.toml")
    # stage 2 gives no burn time: the schema's default (None) is what was read, in that table
    assert field_line(ws, "stage[2].burn_s") == line_of("[[stage]]", 2)
    assert field_line(ws, "stage[1].burn_s") == line_of("[[stage]]", 1)


def test_no_line_where_the_value_was_not_read_from_the_text():
    ws = loads(TEXT, "t.toml")
    # built in memory: no text at all
    fresh = Worksheet(empty_weight_oz=0.7, body_tube="BT-20", cd=0.75,
                      stages=[Stage("C6-0"), Stage("C6-7", thrust_oz=1e20)])
    assert field_line(fresh, "stage[2].thrust_oz") is None
    # edited since it was loaded (the workbook keeps the text for saving)
    edited = ws.copy()
    edited.stages[1].thrust_oz = 2e20
    assert field_line(edited, "stage[2].thrust_oz") is None
    assert field_line(edited, "rocket.cd") == line_of("cd = 0.75")  # unchanged: still its line
    # a stage removed: stage indices no longer match the text's
    fewer = ws.copy(stages=[ws.stages[1]])
    assert field_line(fewer, "stage[1].thrust_oz") is None
    # a value typed where the file left the key out
    typed = ws.copy()
    typed.stages[1].burn_s = 0.5
    assert field_line(typed, "stage[2].burn_s") is None
    # not an input of the form
    assert field_line(ws, "flights[1].apogee_ft") is None
    assert problems_text(fresh, solve(fresh).problems).startswith("stage[2].thrust_oz: ")


def test_in_file_puts_the_file_first():
    assert in_file("a.toml", "line 3: rocket.cd: bad") == "a.toml, line 3: rocket.cd: bad"
    assert in_file("a.toml", "rocket.cd: bad") == "a.toml: rocket.cd: bad"
    assert in_file("a.toml", "lines of text: bad") == "a.toml: lines of text: bad"
