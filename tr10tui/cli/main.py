"""The ``tr10tui`` command line.

``tr10tui [FILE]`` opens the interactive workbook; ``tr10tui COMMAND ...`` runs a
sub-command (see :mod:`tr10tui.cli.commands`).  Every error a user can cause ends
with one line on stderr and exit status 2, never a traceback.

The last line of defence (:func:`main`): whatever escapes a command ends as one
line on stderr naming the command and its file, with control characters made
visible (:func:`tr10tui.textsafe.visible`):

* :class:`~tr10tui.errors.Tr10Error`: its message, exit status 2;
* ``RecursionError``, ``MemoryError`` and ``OSError``: input the program could
  not take (nested too deeply, too large, a file the system refused), exit
  status 2; each is a cause to fix where it arose, not here;
* anything else is a bug: ``internal error: <type>: <message>; please report
  it``, exit status 1.

Warnings (numpy's ``RuntimeWarning`` above all) never reach stderr: they are
recorded in :data:`LAST_WARNINGS` for tests to look at.  With the environment
variable ``TR10TUI_DEBUG=1`` the traceback of an unexpected exception and every
warning are printed as Python prints them.
"""

import argparse
import difflib
import os
import sys
import warnings
from pathlib import Path

from tr10tui.cli.options import add_motor_dir, motor_dirs
from tr10tui.errors import Tr10Error
from tr10tui.textsafe import visible

PROG = "tr10tui"
#: The environment variable that lets tracebacks and warnings through.
DEBUG_VAR = "TR10TUI_DEBUG"
#: The warnings the last :func:`main` call recorded (``warnings.WarningMessage``).
LAST_WARNINGS: list = []
#: Longest error line [characters], after control characters are made visible.
MAX_MESSAGE_CHARS = 2000
#: Most command-line arguments read: argparse takes time quadratic in the number of
#: options (20,000 --apogee took 8 s); 5,000 hold 1,000 flights' --apogee and --time.
MAX_ARGUMENTS = 5_000


def _fail(message: str) -> int:
    print(f"{PROG}: {visible(message, limit=MAX_MESSAGE_CHARS)}", file=sys.stderr)
    return 2


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage mistake is one line (and exit status 2), like every other error."""

    def error(self, message):
        self.exit(2, f"{self.prog}: {visible(message, limit=MAX_MESSAGE_CHARS)} "
                     f"(see {self.prog} --help)\n")

    def parse_known_args(self, args=None, namespace=None):
        if args is not None and len(args) > MAX_ARGUMENTS:  # named by its first file
            first = next((f"{a}: " for a in args if not str(a).startswith("-")), "")
            self.error(f"{first}{len(args):,} arguments: at most {MAX_ARGUMENTS:,} are read")
        return super().parse_known_args(args, namespace)


def _app_parser(commands) -> argparse.ArgumentParser:
    listing = "\n".join(f"  {c.name:<16}{c.help}" for c in commands)
    parser = _Parser(
        prog=PROG,
        description="Estes TR-10 altitude prediction workbook.",
        epilog=f"commands (tr10tui COMMAND --help for each):\n{listing}",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("file", nargs="?", help="a saved worksheet (.toml) to open")
    add_motor_dir(parser)
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    return parser


def _version() -> str:
    from tr10tui import __version__

    return __version__


def _debug() -> bool:
    return os.environ.get(DEBUG_VAR, "").strip() not in ("", "0")


class _Doing:
    """What the command line is doing, in words, for a last-resort message."""

    def __init__(self, argv):
        self.words = "the workbook"
        if argv and not argv[0].startswith("-"):
            self.words = argv[0]

    def ran(self, name: str, args) -> None:
        files = [getattr(args, key, None) for key in ("file", "log", "design")]
        self.words = " ".join([name, *(str(f) for f in files if f)])


def main(argv=None) -> int:
    """Entry point of the console script; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    doing = _Doing(argv)
    stdout_errors = _lenient_stdout()
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                return _guarded(argv, doing)
            finally:
                LAST_WARNINGS[:] = caught
                if _debug():
                    for w in caught:
                        print(warnings.formatwarning(w.message, w.category, w.filename, w.lineno),
                              end="", file=sys.stderr)
    finally:
        _restore_stdout(stdout_errors)


def _guarded(argv, doing: _Doing) -> int:
    try:
        return _dispatch(argv, doing)
    except Tr10Error as err:
        return _fail(str(err))
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        _quiet_stdout()
        return 0
    except RecursionError:
        if _debug():
            raise
        return _fail(f"{doing.words}: the input is nested too deeply to be read")
    except MemoryError:
        if _debug():
            raise
        return _fail(f"{doing.words}: the input is too large to be read in the memory there is")
    except OSError as err:
        if _debug():
            raise
        where = f"{err.filename}: " if getattr(err, "filename", None) else ""
        return _fail(f"{doing.words}: {where}{err.strerror or type(err).__name__}")
    except Exception as err:
        if _debug():
            raise
        print(f"{PROG}: {visible(doing.words, limit=400)}: internal error: "
              f"{type(err).__name__}: {visible(str(err), limit=400)}; please report it",
              file=sys.stderr)
        return 1


def _dispatch(argv, doing: _Doing) -> int:
    from tr10tui.cli.commands import BY_NAME, COMMANDS, load

    if argv and argv[0] in BY_NAME:
        module = load(argv[0])  # only the command that runs is imported
        parser = _Parser(prog=f"{PROG} {module.NAME}", description=module.HELP)
        module.add_arguments(parser)
        args = parser.parse_args(argv[1:])
        doing.ran(module.NAME, args)
        with motor_dirs(args):  # --motor-dir, where a command has it
            return module.run(args)
    first = argv[0] if argv else ""
    if first and not first.startswith("-") and not first.endswith(".toml") \
            and not _exists(first):
        # Most likely a mistyped command (with or without its arguments), not a worksheet.
        near = difflib.get_close_matches(first, list(BY_NAME), n=1)
        hint = f"did you mean 'tr10tui {near[0]}'? " if near else ""
        return _fail(f"{first}: no such worksheet file or command; {hint}"
                     f"commands: {', '.join(BY_NAME)}")
    args = _app_parser(COMMANDS).parse_args(argv)
    doing.ran("the workbook", args)
    with motor_dirs(args):
        return _run_app(args.file)


def _exists(text: str) -> bool:
    try:
        return Path(text).exists()
    except (OSError, ValueError):  # a name too long, a NUL
        return False


def _lenient_stdout():
    """Let stdout show text it cannot encode (a lone surrogate) as escapes; the old setting."""
    stream = sys.stdout
    if hasattr(stream, "reconfigure") and getattr(stream, "errors", None) == "strict":
        try:
            stream.reconfigure(errors="backslashreplace")
        except (ValueError, OSError):  # pragma: no cover - a closed or odd stream
            return None
        return stream
    return None


def _restore_stdout(stream) -> None:
    if stream is not None:
        try:
            stream.reconfigure(errors="strict")
        except (ValueError, OSError):  # pragma: no cover
            pass


def _quiet_stdout() -> None:
    """After a broken pipe: no "Exception ignored" when Python flushes stdout at exit."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):  # pragma: no cover - no real stdout
        pass


def _run_app(path) -> int:
    from tr10tui.app import run_app  # textual is imported only when the workbook runs

    return run_app(path)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
