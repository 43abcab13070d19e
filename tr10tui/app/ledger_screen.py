"""What each TR-10 assumption costs, on its own key: the ledger of :mod:`tr10tui.studies.ledger`.

:class:`LedgerScreen` shows :func:`tr10tui.studies.ledger.ledger`'s table for the
worksheet in front: each row a model (TR-10's closed form, today's measured motor
totals, the real thrust curve, the air thinning with height), its apogee, coasting
time and the change from the row above (ft and %); the report's average-altitude
refinement beside row 1; the rows that could not be computed, by reason; then the
best estimate and, when it differs from the report's method, its delay advice.
The ledger is computed in a worker thread when the screen opens (2 to 12 ms, some
20 ms more the first time), never on a keystroke; escape closes the screen.
Numbers are in the app's units (the report's, or metric).
"""

from __future__ import annotations

from functools import partial

from rich.text import Text
from textual import on
from textual.binding import Binding
from textual.containers import Vertical
from textual.widgets import DataTable, Footer, Static
from textual.worker import Worker, WorkerState

from tr10tui.app.dialogs import Dialog
from tr10tui.errors import Tr10Error
from tr10tui.textsafe import visible
from tr10tui.worksheet import display_units as units

__all__ = ["LedgerScreen", "ledger_rows"]


def _change(row, system: str) -> str:
    if row.change_ft is None:
        return ""
    shown = units.quantity(row.change_ft, "ft", 0, system)
    sign = "+" if row.change_ft >= 0 and not shown.startswith("-") else ""
    return f"{sign}{shown} ({row.change_percent:+.1f}%)"


def ledger_rows(led, system: str = units.REPORT) -> list[tuple[str, str, str, str, str]]:
    """The table's rows: (number, assumption, apogee, coast, change), the chain numbered
    from 1, the refinement unnumbered (its change is from row 1)."""
    out = []
    for k, row in enumerate(led.all_rows, start=1):
        number = str(k) if row in led.rows else ""
        out.append((number, row.assumption, units.quantity(row.apogee_ft, "ft", 0, system),
                    units.quantity(row.coast_time_s, "s", 1, system), _change(row, system)))
    return out


def notes_text(led, system: str = units.REPORT) -> Text:
    """Below the table: where rows came from, what was not computed (by reason), the best
    estimate and its delay advice (the solution page's words, in ``system``'s units)."""
    text = Text()
    first = True
    for kind, words in led.page_lines():
        if kind not in ("note", "result"):
            continue
        if not first:
            text.append("\n")
        first = False
        shown = units.convert_message(words, system)
        if kind == "result":
            text.append(shown, style="bold")
        elif shown.startswith("Not computed"):
            text.append(shown, style="italic")
        elif led.best_estimate.delay_advice and words == led.best_estimate.delay_advice:
            text.append(shown, style="bold yellow")
        else:
            text.append(shown, style="dim")
    return text


class LedgerScreen(Dialog[None]):
    """The assumptions ledger of ``solution`` (a solved worksheet), its motor files in
    ``base_dir``, in ``system``'s units."""

    BINDINGS = [Binding("escape,q", "close", "Close")]
    # CSS, not DEFAULT_CSS: the app's dialogs.tcss (.dialog's width) would win over a default.
    CSS = """
    LedgerScreen .dialog.-ledger { width: 110; max-width: 98%; height: 90%; padding: 0 1; }
    LedgerScreen #ledger-table { height: auto; max-height: 12; margin-bottom: 1; }
    LedgerScreen #ledger-notes { height: 1fr; overflow-y: auto; }
    """

    def __init__(self, solution, base_dir=None, system: str = units.REPORT) -> None:
        super().__init__(classes=None)  # a page of its own, not a question
        self.solution = solution
        self.base_dir = base_dir
        self.system = system
        #: The ledger once computed (None before, or when it cannot be).
        self.ledger = None
        #: Why there is no ledger, in words (None: there is one, or it is being computed).
        self.problem: str | None = None

    def compose(self):
        title = getattr(self.solution.worksheet, "title", "") or "the rocket"
        with Vertical(classes="dialog -ledger"):
            yield Static(f"What each TR-10 assumption costs — {visible(title)}", classes="dialog-title",
                         markup=False)
            yield Static("Flying the rocket once for each assumption relaxed…", id="ledger-status",
                         markup=False)
            yield DataTable(id="ledger-table", cursor_type="row", zebra_stripes=True,
                            show_cursor=False)
            yield Static("", id="ledger-notes")
            yield Footer()

    def on_mount(self) -> None:
        table = self.query_one("#ledger-table", DataTable)
        for label, width in (("", 2), ("assumption", 46), ("apogee", 9), ("coast", 7),
                             ("change", 20)):
            table.add_column(label, width=width)
        table.display = False
        if not self.solution.ok:
            self._failed(f"the worksheet has problems: {self.solution.first_problem()}")
            return
        from tr10tui.studies.ledger import ledger  # the physics: on first use, not at start-up

        self.run_worker(partial(ledger, self.solution, self.base_dir), thread=True,
                        name="ledger", group="ledger", exit_on_error=False)

    @on(Worker.StateChanged)
    def _worker_done(self, event: Worker.StateChanged) -> None:
        if event.worker.name != "ledger":
            return
        if event.state == WorkerState.SUCCESS:
            self.show_ledger(event.worker.result)
        elif event.state == WorkerState.ERROR:
            err = event.worker.error
            if isinstance(err, (Tr10Error, ValueError)):
                self._failed(str(err))
            else:  # a bug: say so in words, never a traceback over the work area
                self._failed(f"the ledger could not be computed ({type(err).__name__}: {err})")

    def show_ledger(self, led) -> None:
        """Show ``led`` (a :class:`~tr10tui.studies.ledger.Ledger`)."""
        self.ledger = led
        table = self.query_one("#ledger-table", DataTable)
        table.clear()
        for k, row in enumerate(ledger_rows(led, self.system)):
            table.add_row(*row, key=str(k))
        table.display = True
        self.query_one("#ledger-status", Static).update(
            "Each row relaxes one more of the report's assumptions; the change is from the row "
            "above (the refinement's from row 1).")
        self.query_one("#ledger-notes", Static).update(notes_text(led, self.system))

    def _failed(self, why: str) -> None:
        self.problem = why
        self.query_one("#ledger-status", Static).update(
            Text(f"No ledger: {units.convert_message(why, self.system)}", style="bold red"))

    def action_close(self) -> None:
        self.dismiss(None)
