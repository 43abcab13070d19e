"""``motor-info`` and ``motors --user`` show a user's file names and paths with their control
characters made visible: an escape in a name (ESC [ 3 1 m, "red") never reaches the terminal.

The expected text is the name with ESC written as the four characters ``\\x1b``, as
tr10tui.textsafe documents it, worked out here with ``str.replace``.
"""

import json
import shutil

import pytest

from tests.helpers.paths import DATA
from tr10tui.cli import main

RED = "\x1b[31m"


def shown(text) -> str:
    return str(text).replace("\x1b", "\\x1b")


@pytest.fixture
def folder(tmp_path, monkeypatch):
    """A user motor folder whose own name holds an escape, with one file named with one too."""
    box = tmp_path / f"motors{RED}red"
    box.mkdir()
    shutil.copy(DATA / "Estes_C6.eng", box / "Estes_C6.eng")
    shutil.copy(DATA / "Estes_A8.eng", box / f"A8{RED}x.eng")
    shutil.copy(DATA / "rasp_robnee.eng", box / f"many{RED}.eng")
    monkeypatch.setenv("TR10TUI_MOTOR_DIR", str(box))
    return box


def test_motor_info_shows_the_file_name_visible(folder, capsys):
    path = folder / f"A8{RED}x.eng"
    assert main(["motor-info", str(path)]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out
    assert out.splitlines()[0] == shown(path) + ":"
    assert out.splitlines()[1].startswith("A8")  # the motor itself is still shown


def test_motor_info_of_several_motors_shows_the_file_name_visible(folder, capsys):
    path = folder / f"many{RED}.eng"
    assert main(["motor-info", str(path)]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out
    assert out.splitlines()[0].startswith(shown(path) + ": ")
    assert out.splitlines()[0].endswith(" motors")


def test_motors_user_shows_the_folder_and_names_visible(folder, capsys):
    assert main(["motors", "--user"]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out
    lines = out.splitlines()
    assert lines[0].startswith(f"Your motor folder: {shown(folder)}  (set TR10TUI_MOTOR_DIR")
    assert any(line.rstrip().endswith("Estes_C6.eng") for line in lines)  # a plain name listed
    # a name with an escape is left out of the catalogue, and said so, visibly
    assert any(line.startswith(f"left out: {shown(folder / f'A8{RED}x.eng')}: ")
               for line in lines), out


def test_motors_user_json_escapes_every_control(tmp_path, monkeypatch, capsys):
    """JSON escapes C0 controls itself; DEL and the C1 controls (U+009B is a terminal's CSI)
    it would leave raw with its letters kept readable: they are escaped as well, and the
    JSON still reads back to the same names."""
    box = tmp_path / "motors\x9bred\x7f"
    box.mkdir()
    shutil.copy(DATA / "Estes_C6.eng", box / "Estes_C6.eng")
    monkeypatch.setenv("TR10TUI_MOTOR_DIR", str(box))
    assert main(["motors", "--user", "--json"]) == 0
    out = capsys.readouterr().out
    assert not any(0x7F <= ord(c) <= 0x9F for c in out)
    assert "\\u009b" in out and "\\u007f" in out
    assert str(box) in json.dumps(json.loads(out), ensure_ascii=False)
