"""The interactive workbook (Textual): the only part of tr10tui that imports textual.

:func:`make_app` builds the app for the command line and the tests alike;
:func:`run_app` is what ``tr10tui [FILE]`` calls.  Nothing is imported here until
one of them is called, so that ``tr10tui.app.figures`` (the command line's figures)
does not pay for the workbook.
"""

import sys
from pathlib import Path

__all__ = ["make_app", "new_worksheet", "run_app"]


def new_worksheet():
    """A new worksheet prefilled with the report's sample problem, and the file it came from."""
    from tr10tui.app.session import new_worksheet

    return new_worksheet()


def make_app(path: str | Path | None = None, worksheet=None):
    """The workbook for ``worksheet``, or the file at ``path``, or a new sample problem.

    Raises :class:`~tr10tui.errors.WorksheetFileError` when ``path`` cannot be read.
    """
    from tr10tui.app.startup import paused_collection

    with paused_collection():  # no garbage to find among the modules and widgets made here
        from tr10tui.app.app import WorkbookApp
        from tr10tui.app.session import Session

        if worksheet is not None:
            session = Session(worksheet, Path(path) if path is not None else None)
        elif path is not None:
            session = Session.open(Path(path))
        else:
            session = Session.new()
        return WorkbookApp(session)


def run_app(path: str | None = None) -> int:
    """Run the workbook; 2 with one line on stderr when ``path`` cannot be read."""
    from tr10tui.errors import WorksheetFileError

    try:
        app = make_app(path)
    except WorksheetFileError as err:
        print(f"tr10tui: {err}", file=sys.stderr)
        return 2
    app.run()
    return app.return_code or 0
