"""The worksheet being edited, and where it came from.

A :class:`Session` is what the workbook knows about the worksheet it shows: the
worksheet itself, the file it was read from (None: a new one), the example it was
started from, the folder its motor files are found in, and the flight inputs it was
opened with (the report's chart readings in a file belong to those; once an input
changes they no longer apply).  No textual here: the app shows a session.
"""

import dataclasses
import re
from dataclasses import field
from pathlib import Path

from tr10tui.errors import WorksheetFileError
from tr10tui.records import record
from tr10tui.worksheet import Solution, fields, solve
from tr10tui.worksheet import display_units as units
from tr10tui.worksheet.model import Stage, Worksheet, sample_problem


def flight_inputs(ws: Worksheet) -> Worksheet:
    """The worksheet's flight inputs alone (no title, report readings or other tables)."""
    return ws.copy(title="", report={}, extra={})


def new_worksheet() -> tuple[Worksheet, str | None]:
    """A new worksheet prefilled with the report's sample problem, and the file it came from.

    The bundled sample file holds :func:`~tr10tui.worksheet.model.sample_problem` exactly
    (tests/app/test_examples.py checks it), so it is not parsed here: its text is kept
    beside the problem, for a save to start from (keeping its comments), and the file schema
    and msgspec stay off the workbook's start.  The text is read as a worksheet when it is
    first saved from (:meth:`Session.write`): if the file was edited to say something else,
    the save writes the worksheet in the canonical form instead.
    """
    from tr10tui import examples

    path = examples.sample_path()
    if path is not None:
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            return sample_problem(), None
        return dataclasses.replace(sample_problem(), source_text=text), path.name
    return sample_problem(), None


@record(eq=False)
class Session:
    """One worksheet in the workbook, and where it came from."""

    worksheet: Worksheet
    #: The file it was read from or last saved to (None: not saved yet).
    path: Path | None = None
    #: The bundled example a new worksheet was started from ("two-stage.toml").
    origin: str | None = None
    #: Where relative motor-file paths are found: the file's folder, else the working folder.
    base_dir: Path | None = None
    #: The flight inputs as opened (see :meth:`readings_apply`).
    loaded_inputs: Worksheet = field(init=False, repr=False)
    #: The worksheet's text is the sample file's, not read as a worksheet yet (new_worksheet).
    unread_text: bool = field(default=False, repr=False)

    def __post_init__(self) -> None:
        if self.base_dir is None:
            self.base_dir = self.path.parent if self.path is not None else Path.cwd()
        self.loaded_inputs = flight_inputs(self.worksheet)

    @classmethod
    def new(cls) -> "Session":
        """The report's sample problem, as a new worksheet."""
        ws, origin = new_worksheet()
        return cls(ws, origin=origin, unread_text=ws.source_text is not None)

    @classmethod
    def blank(cls) -> "Session":
        """A new worksheet with every input empty."""
        return cls(Worksheet(title="Untitled rocket", stages=[Stage(motor=None, count=1)]))

    @classmethod
    def open(cls, path: Path, *, as_example: bool = False) -> "Session":
        """The worksheet in ``path``; as an example, a new worksheet started from it.

        Raises :class:`~tr10tui.errors.WorksheetFileError` when it cannot be read.
        """
        from tr10tui.worksheet import file as io

        ws = io.load(path)
        if as_example:
            return cls(ws, origin=path.name, base_dir=path.parent)
        return cls(ws, path)

    @property
    def file_label(self) -> str:
        """What the title bar calls the worksheet: its file, or where a new one came from."""
        if self.path is not None:
            return self.path.name
        if self.origin:
            return f"new worksheet (from {self.origin})"
        return "new worksheet"

    def readings_apply(self) -> bool:
        """True while the report's readings (if any) still belong to the worksheet's inputs."""
        ws = self.worksheet
        return not ws.report or flight_inputs(ws) == self.loaded_inputs

    def solve(self) -> Solution:
        """The solution to show; the report's readings are left out once an input changed."""
        ws = self.worksheet if self.readings_apply() else self.worksheet.copy(report={})
        sol = solve(ws, self.base_dir)
        if sol.ok and all(st.motor_file for st in ws.stages):
            # Every stage flies a real curve: show what TR-10's assumptions cost, beside step 7.
            from tr10tui.worksheet.curve_flight import summary_line, thrust_curve_flight

            line = summary_line(thrust_curve_flight(sol, self.base_dir))
            if line:
                sol.step("7").notes.append(line)
        return sol

    def unsaveable(self, solution: Solution, system: str) -> str | None:
        """Why the worksheet cannot be written as it stands (None: it can), in ``system``'s units."""
        bad = fields.text_in_numbers(self.worksheet)
        if bad:
            words = []
            for path in bad:
                problem = solution.problem_for(path)
                words.append(units.convert_message(problem.message, system) if problem else path)
            return ("A field holds text that is not a number, so the file would not be a worksheet:\n• "
                    + "\n• ".join(words) + "\nCorrect it and save again.")
        from tr10tui.worksheet import file as io

        try:
            io.loads(io.dumps(self.worksheet))
        except WorksheetFileError as err:
            reason = str(err).split(": ", 1)[-1]
            return f"The worksheet is not complete enough to be a file: {reason}."
        return None

    def suggested_name(self) -> str:
        """The file name Save as offers: the worksheet's file, else one made from its title."""
        if self.path is not None:
            return str(self.path)
        slug = re.sub(r"[^a-z0-9]+", "-", (self.worksheet.title or "rocket").lower()).strip("-")
        return str(Path.cwd() / f"{slug or 'rocket'}.toml")

    def drop_stale_readings(self) -> bool:
        """Leave out the report's readings when they no longer fit; True when they were."""
        if self.readings_apply():
            return False
        # The report's chart readings belong to the rocket as it was opened; once
        # its inputs have changed they would mislead whoever opens the file next.
        self.worksheet.report = {}
        return True

    def write(self, path: Path) -> None:
        """Save the worksheet to ``path`` with its results; the session then belongs to ``path``.

        Raises :class:`~tr10tui.errors.WorksheetFileError` when the file cannot be written
        (the session is unchanged).
        """
        from tr10tui.worksheet import file as io

        if self.unread_text:  # the sample file's text: a save starts from it if it says the same
            self.unread_text = False
            try:
                same = io.loads(self.worksheet.source_text) == sample_problem()
            except WorksheetFileError:
                same = False
            if not same:
                self.worksheet.source_text = None
        io.save(self.worksheet, path, io.results_table(solve(self.worksheet, path.parent)))
        self.path = path
        self.base_dir = path.parent
        self.origin = None
