"""The user's motor folder: RASP ``.eng`` files dropped there join the catalogue.

A rocketeer downloads thrust curves from thrustcurve.org (or exports them from
OpenRocket or RockSim) and puts the ``.eng`` files in one folder; the workbook
scans it at start and offers its motors in the motor picker beside the
catalogue, and ``tr10tui motors --user`` lists them.

Where the folder is (:func:`user_motor_dir`):

* ``$TR10TUI_MOTOR_DIR`` when that environment variable is set and not empty
  (``~`` is expanded; a relative path is taken from the current folder);
* otherwise ``motors`` in the platform's user data directory,
  ``platformdirs.user_data_path("tr10tui") / "motors"``: on Linux
  ``~/.local/share/tr10tui/motors`` (or under ``$XDG_DATA_HOME``), on macOS
  ``~/Library/Application Support/tr10tui/motors``, on Windows
  ``%LOCALAPPDATA%\\tr10tui\\tr10tui\\motors``.

What is scanned (:func:`scan_user_motors`): the files directly in the folder
whose names end in ``.eng`` (any case), in name order; sub-folders are *not*
searched, and names starting with a dot are skipped (editor backups, macOS
``._`` files).  A folder that does not exist yet is simply empty.  A file that
cannot be read or breaks the format is left out and reported in words (the
file, the line and the reason); it never stops the others from loading.  A FIFO,
device, symbolic link loop or link out of the folder is left out unopened with one
sentence each; the scan reads at most :data:`MAX_FILES` files and
:data:`MAX_TOTAL_BYTES` bytes, so it ends in bounded time whatever the folder holds.
Files are read by content (:mod:`tr10tui.catalog.motorfile`): a RockSim file saved
as ``.eng`` is read too, and the published delay spellings are accepted.

numpy and platformdirs only: no textual, no rich.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import TYPE_CHECKING

from tr10tui.catalog.motor_limits import MAX_MOTOR_FILE_BYTES, read_regular_bytes
from tr10tui.textsafe import visible

if TYPE_CHECKING:
    from tr10tui.catalog.eng import EngMotor

__all__ = ["ENV_VAR", "MAX_FILE_BYTES", "MAX_FILES", "MAX_TOTAL_BYTES", "scan_user_motors",
           "user_motor_dir"]

#: The environment variable that moves the folder (tests, or a user's own choice).
ENV_VAR = "TR10TUI_MOTOR_DIR"

#: Larger files are refused unread: the limit of every motor file
#: (:data:`tr10tui.catalog.motor_limits.MAX_MOTOR_FILE_BYTES`).
MAX_FILE_BYTES = MAX_MOTOR_FILE_BYTES
#: Most ``.eng`` files read in one scan; the others are left out with one note.
MAX_FILES = 1_000
#: Most bytes read in one scan, all files together; the files past it are left out.
MAX_TOTAL_BYTES = 20_000_000
#: Most folder entries looked at (of any name): a folder of millions ends the listing there.
MAX_ENTRIES = 100_000


def user_motor_dir(create: bool = False) -> Path:
    """The user's motor folder (see the module docstring), as an absolute path.

    With ``create=True`` the folder (and its parents) is made if missing; an
    :class:`OSError` from that is left to the caller.
    """
    override = os.environ.get(ENV_VAR, "").strip()
    if override:
        folder = Path(override).expanduser().absolute()
    else:
        import platformdirs

        folder = Path(platformdirs.user_data_path("tr10tui")) / "motors"
    if create:
        folder.mkdir(parents=True, exist_ok=True)
    return folder


def _eng_files(folder: Path) -> tuple[list[Path], bool]:
    """The folder's ``.eng`` entries in name order, and whether the listing was cut short."""
    names = []
    cut = False
    with os.scandir(folder) as entries:
        for count, entry in enumerate(entries):
            if count >= MAX_ENTRIES:
                cut = True
                break
            if entry.name.lower().endswith(".eng") and not entry.name.startswith("."):
                names.append(entry.name)
    names.sort(key=lambda n: (n.casefold(), n))
    return [folder / name for name in names], cut


def _left_out(path: Path, folder_real: str) -> str | None:
    """Why ``path`` is not read (in words, naming it), or None to read it.  Opens nothing."""
    if not path.name.isprintable():  # it would reach a table, a picker, a worksheet raw
        return (f"{_name(path)}: its name holds a character that is not printable (a control "
                "character or escape); left out (rename the file)")
    try:
        info = os.stat(path)  # follows a link; a loop is ELOOP
    except OSError as err:
        return f"{_name(path)}: cannot be read ({err.strerror or type(err).__name__})"
    if stat.S_ISDIR(info.st_mode):
        return f"{_name(path)}: is a folder, not an .eng file (sub-folders are not searched)"
    if not stat.S_ISREG(info.st_mode):
        return (f"{_name(path)}: is not a regular file (a FIFO, device or socket); only regular "
                "files are read; left out")
    real = os.path.realpath(path)
    if not real.startswith(folder_real.rstrip(os.sep) + os.sep):
        return (f"{_name(path)}: is a symbolic link to a file outside the motor folder; left out "
                "(a worksheet could not read it there: copy the file in instead)")
    if info.st_size > MAX_FILE_BYTES:
        return (f"{_name(path)}: {info.st_size:,} bytes is too large for a thrust-curve file "
                f"(the limit is {MAX_FILE_BYTES:,}); left out")
    return None


def _name(path) -> str:
    return visible(str(path), limit=400)


def scan_user_motors(folder=None) -> tuple[list[tuple[Path, EngMotor]], list[str]]:
    """Read every ``.eng`` file in the user's motor folder.

    Parameters
    ----------
    folder : path, optional
        The folder to scan; :func:`user_motor_dir` when None.

    Returns
    -------
    motors : list of (Path, EngMotor)
        Every motor found, with the file it came from: files in name order,
        each file's motors in file order.  A file may hold several motors.
    errors : list of str
        One sentence per file left out (or for a folder that cannot be
        listed), naming the file, and for a malformed file the line and the
        reason.  Empty when all went well, and when the folder does not exist.

    Never raises for a bad folder or a bad file, and never waits: a FIFO, a
    device, a folder named ``x.eng``, a symbolic link loop or a link out of the
    folder is left out with one sentence, unopened; at most :data:`MAX_FILES`
    files and :data:`MAX_TOTAL_BYTES` bytes are read (:data:`MAX_FILE_BYTES`
    each), and at most :data:`MAX_ENTRIES` folder entries looked at.
    """
    folder = user_motor_dir() if folder is None else Path(os.fspath(folder)).expanduser()
    motors: list[tuple[Path, EngMotor]] = []
    errors: list[str] = []
    try:
        files, cut = _eng_files(folder)
    except FileNotFoundError:
        return motors, errors
    except NotADirectoryError:
        return motors, [f"{_name(folder)}: is a file, not a folder of .eng motor files"]
    except OSError as err:
        return motors, [f"{_name(folder)}: the motor folder cannot be read "
                        f"({err.strerror or type(err).__name__})"]
    if cut:
        errors.append(f"{_name(folder)}: holds more than {MAX_ENTRIES:,} entries; only the first "
                      f"{MAX_ENTRIES:,} were looked at")
    if not files:  # nothing to read: the readers (and numpy) are not loaded
        return motors, errors
    from tr10tui.catalog.eng import EngFileError
    from tr10tui.catalog.motorfile import parse_motor_bytes

    folder_real = os.path.realpath(folder)
    total = 0
    for count, path in enumerate(files):
        if count >= MAX_FILES or total > MAX_TOTAL_BYTES:
            errors.append(f"{_name(folder)}: {len(files) - count} more .eng files left out (at most "
                          f"{MAX_FILES:,} files and {MAX_TOTAL_BYTES:,} bytes are read)")
            break
        reason = _left_out(path, folder_real)
        if reason:
            errors.append(reason)
            continue
        try:
            data = read_regular_bytes(path, MAX_FILE_BYTES, EngFileError, "an .eng file",
                                      follow=os.path.islink(path))
            total += len(data)
            found = parse_motor_bytes(data, source=str(path))
        except EngFileError as err:  # the format error names the file and the line
            errors.append(str(err))
            continue
        motors.extend((path, motor) for motor in found)
    return motors, errors
