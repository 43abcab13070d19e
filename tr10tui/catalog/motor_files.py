"""A worksheet's motor files: the file a stage names, where it may be, read once, its motor.

A stage may name a thrust-curve file (``motor_file``: RASP ``.eng`` or RockSim
``.rse``, told apart by content, :mod:`tr10tui.catalog.motorfile`) instead of a
catalogue motor.  This module holds what the work area and the command line
share about such stages (numpy only; no textual, no rich):

* :func:`motor_file_path`: the path a stage's ``motor_file`` names (``~``
  expanded, a relative path taken from the worksheet's folder, ``base_dir``);
* :func:`checked_motor_file`: that path resolved, and refused unless it lies
  in a folder a motor file may be read from;
* :func:`stage_motor`: the file a stage names and the motor in it that the
  stage's ``motor`` chooses.

Where a motor file may be
-------------------------
A worksheet is a file anyone can hand over, so what it names is read only from
(:func:`motor_folders`):

* the worksheet's own folder, and the folders below it (``base_dir``; the
  current folder for a worksheet that has no file yet);
* the user's motor folder (:func:`tr10tui.catalog.user_folder.user_motor_dir`:
  ``$TR10TUI_MOTOR_DIR``, or the platform's user data folder), and below it;
* the folders the user named on the command line (``--motor-dir DIR``, which
  the command line passes to :func:`named_motor_dirs` around the command it
  runs), and below them;
* any further folder the caller names (``extra_dirs``).

The test is made on the *resolved* path (``os.path.realpath``: ``..`` and
symbolic links followed), before the file is opened: ``../../etc/passwd``, an
absolute path elsewhere, ``~/secret`` outside those folders, and a symbolic
link inside the folder that points out of it are all refused, unopened, with a
message that names the ``motor_file`` as written and says where motor files
may be.  Nothing under ``/proc``, ``/sys`` or ``/dev`` is ever read, even from a
worksheet kept at ``/``.  The file itself is then read as
:func:`tr10tui.catalog.motor_limits.read_regular_bytes` reads: a regular file
only (no FIFO, device or directory), within the size limit, opened
non-blocking and without following a symbolic link swapped in since the check.

Files are read once and kept while their size, modification time and identity
stay the same, so solving a worksheet again (as the workbook does on every
edit) does not re-read them.
"""

from __future__ import annotations

import contextlib
import os
from pathlib import Path

from tr10tui.catalog import eng, motorfile
from tr10tui.catalog.motor_limits import MAX_MOTOR_FILE_BYTES, MAX_PATH_CHARS, read_regular_bytes
from tr10tui.errors import CatalogError
from tr10tui.textsafe import visible

__all__ = [
    "MAX_PATH_CHARS",
    "SYSTEM_FOLDERS",
    "checked_motor_file",
    "motor_file_path",
    "motor_folders",
    "named_motor_dirs",
    "read_motor_file",
    "stage_motor",
]

#: Folders never read from, wherever the worksheet is (POSIX).
SYSTEM_FOLDERS = ("/proc", "/sys", "/dev")

#: The folders the user named on the command line (see :func:`named_motor_dirs`).
_NAMED: tuple[Path, ...] = ()

_CACHE: dict[str, tuple[tuple[int, int, int, int], list]] = {}
_CACHE_SIZE = 64


def motor_file_path(motor_file, base_dir=None) -> Path:
    """The file a stage's ``motor_file`` names: ``~`` expanded, a relative path
    taken relative to ``base_dir`` (the worksheet's folder; the current folder
    when ``base_dir`` is None).  Nothing is checked here: see :func:`checked_motor_file`.

    Raises
    ------
    tr10tui.catalog.eng.EngFileError
        ``~user`` names a user this machine does not know.
    """
    try:
        path = Path(os.fspath(motor_file)).expanduser()
    except RuntimeError:  # "~nobody": no such user, or no home folder
        raise eng.EngFileError(str(motor_file), "names a home folder that does not exist") \
            from None
    if not path.is_absolute() and base_dir is not None:
        path = Path(base_dir) / path
    return path


@contextlib.contextmanager
def named_motor_dirs(dirs):
    """While the block runs, motor files may also be read from ``dirs`` (and below them).

    The command line's ``--motor-dir DIR`` (repeatable): the folders a user
    names for the worksheets of one command, or of one workbook session.  Each
    is taken as written (``~`` expanded, a relative path from the current
    folder) and resolved when a motor file is checked; the folders named before
    are restored when the block ends.

    Parameters
    ----------
    dirs : iterable of path
    """
    global _NAMED
    before = _NAMED
    _NAMED = (*before, *(Path(os.fspath(d)).expanduser().absolute() for d in dirs))
    try:
        yield _NAMED
    finally:
        _NAMED = before


def motor_folders(base_dir=None, extra_dirs=()) -> tuple[Path, ...]:
    """The folders a motor file may be read from (see the module docstring), resolved.

    Parameters
    ----------
    base_dir : path, optional
        The worksheet's folder; the current folder when None.
    extra_dirs : iterable of path
        Further folders the caller names (beside those of :func:`named_motor_dirs`).
    """
    from tr10tui.catalog.user_folder import user_motor_dir

    folders = [Path(base_dir) if base_dir is not None else Path.cwd(), user_motor_dir()]
    folders += [*_NAMED, *(Path(os.fspath(d)).expanduser() for d in extra_dirs)]
    out = []
    for folder in folders:
        real = Path(os.path.realpath(folder))
        if real not in out:
            out.append(real)
    return tuple(out)


def _inside(path: str, folder: str) -> bool:
    return path == folder or path.startswith(folder.rstrip(os.sep) + os.sep)


def checked_motor_file(motor_file, base_dir=None, extra_dirs=()) -> Path:
    """The resolved path of a stage's ``motor_file``, if it may be read (nothing is opened).

    Raises
    ------
    tr10tui.catalog.eng.EngFileError
        The text is no file name (a NUL, too long), names a system folder, or
        resolves outside every folder of :func:`motor_folders`; the message
        names ``motor_file`` as written (control characters made visible).
    """
    text = os.fspath(motor_file)
    text = text if isinstance(text, str) else os.fsdecode(text)
    shown = visible(text, limit=200)
    if "\0" in text:
        raise eng.EngFileError(shown, "holds a NUL character, which no file name can")
    if len(text) > MAX_PATH_CHARS:
        raise eng.EngFileError(shown, f"is longer than {MAX_PATH_CHARS:,} characters, "
                                      "which no file name can be")
    path = motor_file_path(text, base_dir)
    try:
        real = os.path.realpath(path)
    except (OSError, ValueError) as err:
        raise eng.EngFileError(shown, f"cannot be resolved ({type(err).__name__})") from None
    if os.name == "posix":
        for system in SYSTEM_FOLDERS:
            if _inside(real, system):
                raise eng.EngFileError(shown, f"is in {system}, a system folder: never read as "
                                              "a motor file")
    folders = motor_folders(base_dir, extra_dirs)
    if not any(_inside(real, str(folder)) for folder in folders):
        raise eng.EngFileError(
            shown,
            f"is outside the folders a worksheet's motor files are read from "
            f"({_folders_text(folders)}); put the file beside the worksheet, or set "
            "TR10TUI_MOTOR_DIR to its folder, or name its folder with --motor-dir",
        )
    return Path(real)


def _folders_text(folders, most: int = 4) -> str:
    """The folders in words: ``"A and B"``, ``"A, B, C and D"``, ``"A, B, C, D and 3 more"``."""
    names = [visible(str(f), limit=200) for f in folders[:most]]
    if len(folders) > most:
        return ", ".join(names) + f" and {len(folders) - most} more"
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def read_motor_file(path, shown=None) -> list:
    """The motors of the thrust-curve file ``path`` (either format), remembered while unchanged.

    ``shown`` names the file in messages and in each motor's ``source``
    (default: ``path``).  ``path`` is read as it is: check it first with
    :func:`checked_motor_file`.

    Raises :class:`~tr10tui.catalog.eng.EngFileError` (missing, not a regular
    file, too large, unreadable) or :class:`~tr10tui.catalog.eng.EngFormatError`
    (malformed or beyond the limits of :mod:`~tr10tui.catalog.motor_limits`;
    names the line).
    """
    name = os.fspath(path)
    shown = name if shown is None else str(shown)
    try:
        info = os.stat(name)
        key = (info.st_mtime_ns, info.st_size, info.st_ino, info.st_dev)
    except (OSError, ValueError):
        key = None
    if key is not None:
        hit = _CACHE.get(name)
        if hit is not None and hit[0] == key and hit[1] and hit[1][0].source == shown:
            return list(hit[1])
    try:
        data = read_regular_bytes(name, MAX_MOTOR_FILE_BYTES, eng.EngFileError, follow=False)
    except eng.EngFileError as err:
        raise eng.EngFileError(shown, err.reason) from None
    motors = motorfile.parse_motor_bytes(data, source=shown)  # raises naming the file and line in words
    if key is not None:
        if len(_CACHE) >= _CACHE_SIZE:
            _CACHE.pop(next(iter(_CACHE)))
        _CACHE[name] = (key, motors)
    return list(motors)


def _shown(motor_file) -> str:
    """The file as the solution page names it: as written, or its name when absolute."""
    path = Path(os.fspath(motor_file))
    return visible(path.name if path.is_absolute() else str(motor_file))


def stage_motor(stage, base_dir=None, extra_dirs=()):
    """The motor file a stage names and the motor in it: ``(path, EngMotor)``.

    The file must be where :func:`checked_motor_file` allows.  ``stage.motor``
    chooses among the file's motors (see :func:`tr10tui.catalog.eng.find_motor`:
    ``"C6"``, ``"C6-0"``, or ``"C6-5"`` for the C6 made with a 5 s delay).  It
    may be left out when the file holds a single motor; a file with several
    needs it.  A name with a delay the motor is not made with ("C6-4") still
    finds the motor: checking the delay is the caller's job (the work area's,
    with the delays in words).

    Raises
    ------
    tr10tui.catalog.eng.EngFileError
        The file is outside the allowed folders, missing, unreadable, not a
        regular file, too large or malformed (the message names it).
    tr10tui.errors.CatalogError
        ``stage.motor`` matches none of the file's motors, or several; or the
        file holds several motors and ``stage.motor`` is not given.
    """
    real = checked_motor_file(stage.motor_file, base_dir, extra_dirs)
    path = motor_file_path(stage.motor_file, base_dir)
    motors = read_motor_file(real, shown=visible(str(path), limit=400))
    shown = _shown(stage.motor_file)
    name = "" if stage.motor is None else str(stage.motor).strip()
    if not name:
        if len(motors) == 1:
            return path, motors[0]
        raise CatalogError(
            f"{shown} holds {len(motors)} motors: say which one with motor = \"...\" "
            f"({_choices(motors, shown)})",
            field="motor",
        )
    try:
        return path, eng.find_motor(motors, name)
    except eng.MotorNotFoundError:
        pass
    except CatalogError as err:  # ambiguous: the message lists the matches
        raise CatalogError(f"{shown}: {err}", field="motor") from None
    head, sep, tail = name.rpartition("-")
    if sep and head and tail.isascii() and tail.isdigit() and len(tail) <= 4:
        # "C6-4": the C6 is there but not with a 4 s delay; the caller says which it has.
        try:
            return path, eng.find_motor(motors, head)
        except CatalogError:
            pass
    raise CatalogError(f"{shown} holds no motor '{visible(name, limit=40)}' "
                       f"({_choices(motors, shown)})", field="motor")


def _choices(motors, shown, most=12) -> str:
    names = list(dict.fromkeys(m.designation for m in motors))
    if len(names) <= most:
        return "the choices are: " + ", ".join(names)
    return (f"the choices include {', '.join(names[:most])} and {len(names) - most} more; "
            f"tr10tui motor-info {shown} lists them")
