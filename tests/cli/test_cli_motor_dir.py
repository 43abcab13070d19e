"""``--motor-dir DIR``: a folder the user names on the command line for a worksheet's motor files.

A worksheet's ``motor_file`` is read only from the worksheet's folder, the user's
motor folder (``TR10TUI_MOTOR_DIR``, here an empty folder of the test) and the
folders named with ``--motor-dir``; anything else is refused before it is opened.
The motor's figures are checked against the test's own reading of the file's header
line (RASP: name, diameter, length, delays, propellant kg, loaded kg, maker).
"""

import importlib
import json
import os
import shutil

import pytest

from tests.helpers.cli import run_error
from tests.helpers.paths import DATA
from tr10tui.catalog.motor_files import checked_motor_file, motor_folders
from tr10tui.cli import main
from tr10tui.cli.commands import load_commands

MAIN = importlib.import_module("tr10tui.cli.main")  # the module (tr10tui.cli.main is the function)

ENG = DATA / "Estes_C6.eng"
SHEET = """\
format = "tr10tui-worksheet"
version = 1
title = "Curve"

[rocket]
body_tube = "BT-20"
empty_weight_oz = 1.0
cd = 0.75

[[stage]]
motor_file = "{file}"
"""
OZ_PER_KG = 1 / 0.028349523125  # the avoirdupois ounce, exact by definition


def header(path):
    """The header line of a RASP file's first motor, split (the test's own reading)."""
    for line in path.read_text().splitlines():
        if line.strip() and not line.startswith(";"):
            return line.split()
    raise AssertionError("no header line")


@pytest.fixture
def box(tmp_path, monkeypatch):
    """A worksheet folder, a motor folder elsewhere, and an empty user motor folder."""
    for name in ("sheets", "motors", "motors/sub", "elsewhere", "user"):
        (tmp_path / name).mkdir()
    monkeypatch.setenv("TR10TUI_MOTOR_DIR", str(tmp_path / "user"))
    shutil.copy(ENG, tmp_path / "motors")
    shutil.copy(ENG, tmp_path / "motors" / "sub")
    shutil.copy(ENG, tmp_path / "elsewhere")
    return tmp_path


def worksheet(box, file, name="w.toml"):
    path = box / "sheets" / name
    path.write_text(SHEET.format(file=file))
    return path


def test_a_motor_file_in_a_named_folder_is_read(box, capsys):
    path = worksheet(box, box / "motors" / "Estes_C6.eng")
    err = run_error(capsys, "solve", path)
    assert "stage[1].motor_file" in err and "outside the folders" in err and "--motor-dir" in err
    assert main(["solve", str(path), "--motor-dir", str(box / "motors"), "--json"]) == 0
    stage = json.loads(capsys.readouterr().out)["stages"][0]
    name, _, _, _, propellant_kg, _, _ = header(ENG)
    assert stage["motor"] == name and stage["motor_source"] == "Estes_C6.eng"
    assert stage["propellant_oz"] == pytest.approx(float(propellant_kg) * OZ_PER_KG, rel=1e-9)


def test_below_a_named_folder_too_and_several_folders(box, capsys):
    below = worksheet(box, box / "motors" / "sub" / "Estes_C6.eng")
    assert main(["solve", str(below), "--motor-dir", str(box / "motors")]) == 0
    two = box / "sheets" / "two.toml"
    two.write_text(SHEET.format(file=box / "motors" / "Estes_C6.eng").replace(
        "[[stage]]", f'[[stage]]\nmotor_file = "{box / "elsewhere" / "Estes_C6.eng"}"\n'
        "airframe_oz = 0.5\n\n[[stage]]", 1))
    err = run_error(capsys, "solve", two, "--motor-dir", box / "motors")  # elsewhere: not named
    assert "stage[1].motor_file" in err and "outside the folders" in err
    assert main(["solve", str(two), "--motor-dir", str(box / "motors"),
                 "--motor-dir", str(box / "elsewhere")]) == 0
    capsys.readouterr()


def test_outside_every_folder_is_refused_before_it_is_opened(box, capsys):
    missing = box / "elsewhere" / "no-such.eng"  # opening it would say "no such file"
    err = run_error(capsys, "solve", worksheet(box, missing), "--motor-dir", box / "motors")
    assert "outside the folders" in err and "no such" not in err
    os.symlink(box / "elsewhere" / "Estes_C6.eng", box / "motors" / "out.eng")  # a link out
    err = run_error(capsys, "solve", worksheet(box, box / "motors" / "out.eng"),
                    "--motor-dir", box / "motors")
    assert "outside the folders" in err


def usage_error(capsys, *args) -> str:
    with pytest.raises(SystemExit) as done:  # argparse's usage error: exit 2, one line
        main([str(a) for a in args])
    err = capsys.readouterr().err
    assert done.value.code == 2 and err.count("\n") == 1
    return err


def test_a_named_folder_must_be_a_folder(box, capsys):
    path = worksheet(box, "Estes_C6.eng")
    err = usage_error(capsys, "solve", path, "--motor-dir", box / "nothing-here")
    assert "--motor-dir" in err and "nothing-here: no such folder" in err
    err = usage_error(capsys, "solve", path, "--motor-dir", ENG)
    assert "Estes_C6.eng: not a folder" in err


def test_the_named_folders_last_as_long_as_the_command(box, capsys):
    path = worksheet(box, box / "motors" / "Estes_C6.eng")
    assert main(["drag-free", str(path), "--motor-dir", str(box / "motors")]) == 0
    capsys.readouterr()
    assert os.path.realpath(box / "motors") not in map(str, motor_folders(box / "sheets"))
    run_error(capsys, "drag-free", path)  # refused again without it


def test_the_workbook_takes_motor_dir_for_the_session(box, monkeypatch):
    target = box / "motors" / "Estes_C6.eng"
    seen = []

    def fake_app(file):  # stands in for the workbook: what it could read while running
        seen.append((file, checked_motor_file(str(target), base_dir=box / "sheets")))
        return 0

    monkeypatch.setattr(MAIN, "_run_app", fake_app)
    path = worksheet(box, target)
    assert main([str(path), "--motor-dir", str(box / "motors")]) == 0
    assert main(["--motor-dir", str(box / "motors")]) == 0
    assert seen == [(str(path), target.resolve()), (None, target.resolve())]


def test_every_command_that_reads_a_worksheet_takes_motor_dir(box):
    import argparse

    takers = []
    for name, module in load_commands().items():
        parser = argparse.ArgumentParser()
        module.add_arguments(parser)
        files = [a for a in parser._actions if a.dest == "file"]
        if files and "worksheet" in (files[0].help or ""):
            takers.append(name)
            assert any("--motor-dir" in a.option_strings for a in parser._actions), name
    assert {"solve", "print", "profile", "figure", "drag-free", "rank-motors", "sweep",
            "temperature", "measure-cd", "optimize-weight", "cluster-study",
            "staging-study", "flights"} <= set(takers)
