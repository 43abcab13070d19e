"""Every text of a worksheet file has a length limit (worksheet/schema.py, in words there):
the title 1,000 characters, a name 200, a path 4,096 (Linux's PATH_MAX), a flight's note
2,000.  A text over its limit is refused in one line naming the file, the line and the key.

Line numbers are counted in the test's own text; the lengths are the test's own strings'.
"""

import time

import pytest

from tr10tui.errors import InputError, WorksheetFileError
from tr10tui.worksheet import Worksheet, load, loads, save
from tr10tui.worksheet.schema import read_flights

TEXT = """\
format = "tr10tui-worksheet"
version = 1
title = "TITLE"

[rocket]
body_tube = "BT-20"
empty_weight_oz = 0.7
cd = 0.75

[[stage]]
motor = "C6-5"
manufacturer = "MAKER"
motor_file = "FILE"
"""


def sheet(title="Short", maker="Estes", file="C6.eng") -> str:
    return TEXT.replace("TITLE", title).replace("MAKER", maker).replace("FILE", file)


def line_starting(text: str, start: str) -> int:
    return next(n for n, line in enumerate(text.splitlines(), start=1) if line.startswith(start))


def refusal(text: str) -> str:
    with pytest.raises(WorksheetFileError) as caught:
        loads(text, "t.toml")
    message = str(caught.value)
    assert "\n" not in message
    return message


def test_a_title_of_ten_thousand_characters_is_refused_naming_file_line_and_key():
    text = sheet(title="x" * 10_000)
    assert refusal(text) == (f"t.toml, line {line_starting(text, 'title =')}: title: "
                             "is longer than 1,000 characters (it has 10,000)")


def test_each_limit_is_where_the_schema_says():
    assert loads(sheet(title="t" * 1000)).title == "t" * 1000
    assert "title: is longer than 1,000 characters (it has 1,001)" in refusal(sheet(title="t" * 1001))
    assert loads(sheet(maker="m" * 200)).stages[0].manufacturer == "m" * 200
    text = sheet(maker="m" * 201)
    assert refusal(text) == (f"t.toml, line {line_starting(text, 'manufacturer =')}: "
                             "stage[1].manufacturer: is longer than 200 characters (it has 201)")
    assert loads(sheet(file="f" * 4096)).stages[0].motor_file == "f" * 4096
    text = sheet(file="f" * 4097)
    assert refusal(text) == (f"t.toml, line {line_starting(text, 'motor_file =')}: "
                             "stage[1].motor_file: is longer than 4,096 characters (it has 4,097)")


def test_a_flight_s_note_and_log_have_limits_too():
    assert read_flights([{"apogee_ft": 300.0, "note": "n" * 2000}])[0].note == "n" * 2000
    with pytest.raises(InputError, match=r"^flights\[2\]\.note: is longer than 2,000 characters "
                                         r"\(it has 2,001\)$"):
        read_flights([{"apogee_ft": 300.0}, {"apogee_ft": 300.0, "note": "n" * 2001}])
    with pytest.raises(InputError, match=r"^flights\[1\]\.log: is longer than 4,096 characters"):
        read_flights([{"apogee_ft": 300.0, "log": "l" * 5000}])


def test_a_twenty_megabyte_title_is_refused_at_once(tmp_path):
    path = tmp_path / "huge.toml"
    path.write_text(sheet(title="x" * 20_000_000))
    start = time.perf_counter()
    with pytest.raises(WorksheetFileError, match="larger than 1 MB"):
        load(path)
    with pytest.raises(WorksheetFileError, match="larger than 1 MB"):
        loads(path.read_text(), path)
    assert time.perf_counter() - start < 2.0


def test_a_title_too_long_for_the_file_is_not_saved(tmp_path):
    ws = Worksheet(title="x" * 1001, empty_weight_oz=0.7, body_tube="BT-20", cd=0.75)
    target = tmp_path / "long.toml"
    with pytest.raises(WorksheetFileError, match="cannot save: the worksheet would not read back "
                                                 r"\(title: is longer than 1,000 characters"):
        save(ws, target)
    assert not target.exists()
