"""Practice mode (F5): the results left blank, the student's answers marked.

The rule (what is right, the report's own readings and why they differ, which way a
wrong answer is off, when a step's working may show, the score) is
:mod:`tr10tui.worksheet.practice`'s; here is what the workbook keeps beside it and shows.

:class:`Practice` is the state (on or off, the text typed in each answer, and the
headless :class:`~tr10tui.worksheet.practice.PracticeState`); :class:`PracticeRow` is
one answer on the screen, and says what happened to it in messages of its own
(:class:`PracticeRow.Typed`, :class:`PracticeRow.Checked`, :class:`PracticeRow.Revealed`).
Only the answer's entry takes the focus: Enter checks it, Ctrl+R shows the answer, Up and
Down go to the answer above or below (the Check and Show buttons are for the mouse).
"""

from collections.abc import Callable

from textual import on
from textual.binding import Binding
from textual.containers import Horizontal
from textual.message import Message
from textual.widgets import Button, Input, Label, Static

from tr10tui.app.work_area.cached import CachedStatic
from tr10tui.app.work_area.text import report_text
from tr10tui.records import record
from tr10tui.worksheet import Quantity, Solution, Step
from tr10tui.worksheet import display_units as units
from tr10tui.worksheet.model import PracticeRecord, Worksheet
from tr10tui.worksheet.practice import PracticeState, Score, answer_key
from tr10tui.worksheet.practice import asked as asked

#: An answer's key on the screen: (step number, result key), e.g. ("7", "apogee_ft").
AnswerKey = tuple[str, str]
#: The key that shows an answer (Enter checks one).
SHOW_KEY = "ctrl+r"
#: A mark's kind -> the CSS class of its words ("shown" keeps the class it always had).
_CLASSES = {"right": "-right", "report": "-report", "wrong": "-wrong", "shown": "-revealed"}


class Practice:
    """Practice mode: on or off, the text typed in each answer, and the answers' state.

    ``solution`` gives the worksheet's current solution (the screen's): a mark's words
    need it (the report's readings of the other steps, the motor's data).
    """

    def __init__(self, solution: Callable[[], Solution], record: PracticeRecord | None = None):
        self.on = False
        self.state = PracticeState.from_record(record)
        self._solution = solution
        #: The text in each answer's entry, and the units it was typed in.
        self._typed: dict[str, tuple[str, str]] = {}
        #: Counts the worksheets practised on: the answer rows are made again for another.
        self.generation = 0
        #: The first answer not yet done takes the focus when its row is mounted.
        self.focus_pending = False

    @property
    def solution(self) -> Solution:
        return self._solution()

    def restore(self, record: PracticeRecord | None) -> None:
        """Another worksheet: its answers (none for None); on or off stays."""
        self.state = PracticeState.from_record(record)
        self._typed.clear()
        self.generation += 1
        self.focus_pending = self.on  # its answer rows are made again: the first takes it

    def clear(self) -> None:
        self.restore(None)

    def quantity(self, number: str, key: str) -> Quantity | None:
        """The result ``key`` of step ``number`` in the current solution (None: not there)."""
        step = next((s for s in self.solution.steps if s.number == number), None)
        return step.result(key) if step is not None else None

    # ------------------------------------------------------------------ typing

    def text(self, number: str, q: Quantity, system: str) -> str:
        """What the entry of ``q`` shows in ``system``'s units (an answer typed in the other
        units, or read from the file, converted)."""
        key = answer_key(number, q.key)
        typed = self._typed.get(key)
        if typed is not None and typed[1] == system:
            return typed[0]
        value = self.state.checked.get(key)
        if typed is not None:  # typed in the other units: as many digits, converted
            value = units.parse_input(typed[0], q.unit, typed[1])
            if isinstance(value, float) and system == units.REPORT:
                value = units.significant(value, 4)
        if isinstance(value, float | int) and not isinstance(value, bool):
            return units.input_text(float(value), q.unit, system)
        return value if isinstance(value, str) else ""

    def typed(self, number: str, q: Quantity, text: str, system: str) -> bool:
        """The entry of ``q`` shows ``text``: a new answer is unmarked until it is checked
        again; True when a mark went (the text already shown changes nothing)."""
        key = answer_key(number, q.key)
        self.focus_pending = False  # the student is at an answer already
        unchanged = text == self.text(number, q, system)
        self._typed[key] = (text, system)
        if unchanged or key not in self.state.checked:
            return False
        del self.state.checked[key]
        return True

    def check(self, number: str, q: Quantity, system: str) -> None:
        """Mark the answer in the entry of ``q`` (read in ``system``'s units)."""
        self.state.checked[answer_key(number, q.key)] = units.parse_input(
            self.text(number, q, system), q.unit, system)

    def reveal(self, number: str, key: str) -> None:
        self.focus_pending = False
        self.state.revealed.add(answer_key(number, key))

    # ------------------------------------------------------------------ marks and the score

    def mark(self, number: str, q: Quantity, system: str) -> tuple[str, str]:
        """(words, kind) of one answer; kind is '', 'right', 'report', 'wrong' or 'shown'.

        A right or shown answer also gives the report's own reading, when there is one.
        """
        m = self.state.mark(self.solution, number, q, system)
        if m is None:
            return "", ""
        words = m.words
        if m.kind in ("right", "shown"):
            reading = report_text(q, system)
            if reading:
                words += f"   (report {reading})"
        return words, m.kind

    def done(self, number: str, q: Quantity) -> bool:
        return self.state.done(number, q)

    def step_done(self, step: Step) -> bool:
        """Every answer ``step`` asks for is right, the report's reading, or shown."""
        return self.state.step_done(step)

    def working_shown(self, number: str) -> bool:
        """Step ``number``'s worked lines (and step 8's verdict) may show."""
        return self.state.working_shown(self.solution, number)

    def score(self) -> Score:
        return self.state.score(self.solution)

    def keep(self, worksheet: Worksheet) -> bool:
        """Put the answers and the score in ``worksheet``'s ``[practice]`` table (kept as it
        is when nothing was ever answered); True when the table changed."""
        record = self.state.record(self.solution)
        if record is None and worksheet.practice is None:
            return False
        if record is None:
            record = PracticeRecord(asked=self.score().asked)
        if record == worksheet.practice:
            return False
        worksheet.practice = record
        return True


class AnswerInput(Input):
    """An answer's entry: Enter checks it, Ctrl+R shows the answer, Up and Down move."""

    # Not in the footer (its room is the app's keys): the Check and Show buttons name them.
    BINDINGS = [
        Binding("enter", "submit", "Check", show=False,
                tooltip="check this answer (a right one moves on)"),
        Binding(SHOW_KEY, "reveal", "Show answer", show=False, tooltip="show this answer"),
        Binding("down", "move(1)", "Next answer", show=False),
        Binding("up", "move(-1)", "Previous answer", show=False),
    ]

    def on_mount(self) -> None:
        # Practice mode just turned on (or another worksheet came): the first answer not
        # yet done takes the focus, as its row is mounted (rows mount top to bottom).
        practice, row = getattr(self.screen, "practice", None), self.parent
        if isinstance(practice, Practice) and practice.focus_pending \
                and isinstance(row, PracticeRow) and not practice.done(row.number, row.q):
            practice.focus_pending = False
            self.focus()
            # Scrolled into view once laid out (it is not yet, as it mounts): at 80x24 the
            # answers are below the form, and the focus went to a field out of sight.
            self.call_after_refresh(self.scroll_visible, animate=False)

    def action_reveal(self) -> None:
        row = self.parent
        if isinstance(row, PracticeRow):
            row.post_message(PracticeRow.Revealed(row.key, row))

    def action_move(self, by: int) -> None:
        row = self.parent
        if isinstance(row, PracticeRow):
            move_focus(self.screen, row, by)


class PracticeRow(Horizontal):
    """One answer in practice mode: the label, the student's value, Check, Show, and the mark."""

    # Here, not in work_area.tcss: parsed when practice mode first shows a row, not at start.
    # A row narrower than MARK_BESIDE_FROM puts the mark under the answer, across the row
    # (beside it the mark had a column or two, and its words were cut).
    DEFAULT_CSS = """
    PracticeRow { height: auto; layout: grid; grid-size: 6 1; grid-rows: auto;
                  grid-columns: 11 14 8 10 10 1fr; }
    PracticeRow.-stacked { grid-size: 5 2; grid-columns: 11 14 8 10 10; }
    PracticeRow.-stacked .answer-mark { column-span: 5; padding-left: 0; }
    PracticeRow .answer-label { width: 11; }  /* "W_actual =" and a space */
    PracticeRow Input.answer { width: 14; }
    PracticeRow .answer-unit { width: 8; padding-left: 1; }
    PracticeRow Button { width: 9; min-width: 7; margin-right: 1; }
    PracticeRow .answer-mark { width: 1fr; height: auto; padding-left: 1; }
    PracticeRow .answer-mark.-right { color: $text-success; text-style: bold; }
    PracticeRow .answer-mark.-wrong { color: $text-error; text-style: bold; }
    PracticeRow .answer-mark.-revealed { color: $text-warning; }
    PracticeRow .answer-mark.-report { color: $text-accent; }
    """

    #: The narrowest row with the mark beside the answer: its parts, and 24 columns of words.
    MARK_BESIDE_FROM = 11 + 14 + 8 + 10 + 10 + 24

    @record
    class Typed(Message):
        """The student typed (or changed) the answer ``key``."""

        key: AnswerKey
        text: str
        row: "PracticeRow"

        @property
        def control(self) -> "PracticeRow":
            return self.row

    @record
    class Checked(Message):
        """The student asked for the answer ``key`` to be marked (Enter or Check)."""

        key: AnswerKey
        row: "PracticeRow"

        @property
        def control(self) -> "PracticeRow":
            return self.row

    @record
    class Revealed(Message):
        """The student asked to be shown the answer ``key`` (Ctrl+R or Show)."""

        key: AnswerKey
        row: "PracticeRow"

        @property
        def control(self) -> "PracticeRow":
            return self.row

    def __init__(self, number: str, q: Quantity, system: str, text: str, mark: tuple[str, str]):
        super().__init__(classes=f"practice-row answer-{q.key}")
        self.number = number
        self.key: AnswerKey = (number, q.key)
        self.q = q
        self.system = system
        self.text = text
        self.mark = mark

    def compose(self):
        yield Label(f"{self.q.label} =", classes="answer-label")
        yield AnswerInput(self.text, placeholder="your value", compact=True, classes="answer",
                          select_on_focus=False)
        yield Static(units.unit_label(self.q.unit, self.system), classes="answer-unit")
        # For the mouse: the keys do the same (Enter, Ctrl+R), so the buttons are no Tab stops.
        check, show = (Button("Check ⏎", classes="check", compact=True),
                       Button("Show ^R", classes="reveal", compact=True))
        check.can_focus = show.can_focus = False
        yield check
        yield show
        words, kind = self.mark
        self._mark = CachedStatic(words, hide_empty=False,
                                  classes=f"answer-mark {_CLASSES[kind]}" if kind else "answer-mark")
        yield self._mark

    def on_resize(self) -> None:
        self.set_class(self.size.width < self.MARK_BESIDE_FROM, "-stacked")

    @property
    def entry(self) -> Input:
        return self.query_one(AnswerInput)

    @on(Input.Changed, ".answer")
    def _typed(self, event: Input.Changed) -> None:
        event.stop()
        self.post_message(self.Typed(self.key, event.value, self))

    @on(Input.Submitted, ".answer")
    @on(Button.Pressed, ".check")
    def _check(self, event: Message) -> None:
        event.stop()
        self.post_message(self.Checked(self.key, self))

    @on(Button.Pressed, ".reveal")
    def _reveal(self, event: Button.Pressed) -> None:
        event.stop()
        self.post_message(self.Revealed(self.key, self))

    def show_mark(self, words: str, kind: str, q: Quantity) -> None:
        self.q = q
        self.mark = (words, kind)
        if not self.is_mounted or not self.children:
            return
        mark = self._mark
        mark.show(words)
        for name in _CLASSES.values():
            mark.set_class(name == _CLASSES.get(kind), name)


# --------------------------------------------------------------------------- moving between answers


def answer_rows(screen) -> list[PracticeRow]:
    """The answer rows on ``screen`` that are shown, top to bottom."""
    return [row for row in screen.query(PracticeRow)
            if row.is_mounted and all(node.display for node in row.ancestors_with_self
                                      if hasattr(node, "display"))]


def focus_answer(screen, practice: Practice, after: PracticeRow | None = None) -> bool:
    """Focus the first answer not yet done after ``after`` (from the top when None, and
    round to the top when none is left below); False when every answer is done."""
    rows = answer_rows(screen)
    start = rows.index(after) + 1 if after in rows else 0
    for row in rows[start:] + rows[:start]:
        if row is not after and not practice.done(row.number, row.q):
            row.entry.focus()
            return True
    return False


def move_focus(screen, row: PracticeRow, by: int) -> None:
    """Focus the answer ``by`` rows from ``row`` (1: the next, -1: the one before)."""
    rows = answer_rows(screen)
    if row in rows:
        k = rows.index(row) + by
        if 0 <= k < len(rows):
            rows[k].entry.focus()
