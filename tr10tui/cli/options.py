"""Options every command that reads a worksheet shares, declared once.

* :func:`add_worksheet_file`: the worksheet ``FILE`` argument and ``--motor-dir``;
* :func:`add_motor_dir`: ``--motor-dir DIR`` alone (a command whose worksheet
  is optional, and ``tr10tui [FILE]``, the workbook);
* :func:`motor_dirs`: what the command line does with it, around the command
  it runs (:func:`tr10tui.cli.main.main`): a worksheet's ``motor_file`` may then
  also be read from those folders
  (:func:`tr10tui.catalog.motor_files.named_motor_dirs`).

A worksheet is a file anyone can hand over, so the motor files it names are
read only from its own folder and the user's motor folder
(:mod:`tr10tui.catalog.motor_files`); ``--motor-dir`` is how a user lets one
run read from a further folder of their choosing, without moving the files or
setting ``TR10TUI_MOTOR_DIR``.

Standard library only at import (the catalogue is imported when a folder is named).
"""

from __future__ import annotations

import argparse
import contextlib
import os
from pathlib import Path

from tr10tui.textsafe import visible

__all__ = ["add_motor_dir", "add_worksheet_file", "motor_dir", "motor_dirs"]


def motor_dir(text: str) -> Path:
    """argparse type of ``--motor-dir``: an existing folder (a bad one is a usage error, exit 2)."""
    shown = visible(text, limit=200)
    try:
        path = Path(os.path.expanduser(text))
        is_dir = path.is_dir()
        exists = is_dir or path.exists()
    except (OSError, ValueError) as err:  # a NUL, a name too long
        raise argparse.ArgumentTypeError(f"{shown}: not a folder name ({type(err).__name__})") \
            from None
    if not exists:
        raise argparse.ArgumentTypeError(f"{shown}: no such folder")
    if not is_dir:
        raise argparse.ArgumentTypeError(f"{shown}: not a folder")
    return path


def add_motor_dir(parser) -> None:
    """``--motor-dir DIR``, repeatable: further folders a worksheet's motor files may be in."""
    parser.add_argument(
        "--motor-dir", dest="motor_dir", metavar="DIR", action="append", type=motor_dir,
        help="a folder a worksheet's motor_file may also be read from (and the folders "
             "below it), besides the worksheet's own folder and your motor folder; "
             "may be given more than once")


def add_worksheet_file(parser) -> None:
    """The worksheet ``FILE`` a command reads, and ``--motor-dir`` for its motor files."""
    parser.add_argument("file", help="a worksheet file (.toml)")
    add_motor_dir(parser)


@contextlib.contextmanager
def motor_dirs(args):
    """While the block runs, the folders of ``args.motor_dir`` (if any) hold motor files too."""
    dirs = getattr(args, "motor_dir", None) or ()
    if not dirs:
        yield ()
        return
    from tr10tui.catalog.motor_files import named_motor_dirs

    with named_motor_dirs(dirs) as named:
        yield named
