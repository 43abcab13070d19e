"""One numbered step of the work area: heading and formula, the worked lines, the results (or, in practice mode, a row for each answer), and step 8's delay verdict.

The screen pushes each step in with :meth:`StepView.show`; a view not mounted yet keeps the
last one, and makes its parts with it (so they are laid out once, drawn).
"""

from textual.containers import Vertical
from textual.content import Content

from tr10tui.app.work_area import text
from tr10tui.app.work_area.cached import CachedStatic
from tr10tui.app.work_area.practice import Practice, PracticeRow, asked
from tr10tui.worksheet import Step
from tr10tui.worksheet.verdict import VerdictKind

#: The verdict kinds step 8 colours (tr10tui.worksheet.solve's Verdict.kind).
#: Every verdict kind, each a CSS class ("-plugged", ...) styled in work_area.tcss.
VERDICT_KINDS = tuple(kind.value for kind in VerdictKind)


class StepView(Vertical):
    """One numbered step: heading and formula, the substituted lines, the results.

    The three are one text (:attr:`shown` keeps each part as last drawn): one widget to
    style, lay out and paint, not three; step 8 has its verdict in a box of its own below.
    In practice mode the results give way to answer rows (:class:`PracticeRow`).
    """

    #: The parts of the step's text, in order.
    PARTS = ("head", "lines", "results")

    def __init__(self, number: str, *, id: str | None = None):
        super().__init__(id=id or "step-" + number.replace(".", "-"), classes="step")
        # Every step takes the focus, so that Tab reaches it and F7 opens the figure it reads.
        self.can_focus = True
        self.number = number
        self.practice_keys: tuple = ()
        self._step: tuple[Step, str, Practice] | None = None
        self._drawn = False
        self._rows: list[PracticeRow] = []
        self._rows_box: Vertical | None = None
        #: The head, lines, results and (step 8) verdict as last drawn ('' for none).
        self.shown: dict[str, Content | str] = {}
        self._text: CachedStatic | None = None
        #: The step the parts were made with (see :meth:`compose`).
        self._composed: tuple | None = None
        self._verdict: CachedStatic | None = None

    def compose(self):
        # Made with what it shows (the step pushed in before mounting): drawn in the same
        # layout as it is mounted, not in a second one after.
        self._composed = self._step
        self.shown, kind = (self._contents(*self._step) if self._step is not None else
                            ({"head": text.head(self.number, text.step_name(self.number), None,
                                                ""), "lines": "", "results": "", "verdict": ""},
                             None))
        self._text = CachedStatic(self._joined(), classes="step-text")
        yield self._text
        if self.number == "8":
            self._verdict = CachedStatic(
                self.shown["verdict"], id="verdict",
                classes="verdict" + (f" -{kind}" if kind is not None else ""))
            yield self._verdict

    def _joined(self) -> Content:
        return Content("\n").join(Content(part) if isinstance(part, str) else part
                                   for part in (self.shown[name] for name in self.PARTS) if part)

    def on_mount(self) -> None:
        self._drawn = True
        if self._step is self._composed and self._step is not None:
            self._show_practice(*self._step)  # the text is drawn already: made with it
        elif self._step is not None:
            self._draw(*self._step)

    def show(self, step: Step, system: str, practice: Practice) -> None:
        """Show ``step`` (in ``system``'s units; ``practice.on``: practice mode)."""
        self._step = (step, system, practice)
        if self._drawn:
            self._draw(step, system, practice)

    def _contents(self, step: Step, system: str, practice: Practice) -> tuple[dict, str | None]:
        """What the head, lines, results and (step 8) verdict show, and the verdict's kind."""
        # In practice mode a step's lines quote the results of the steps before it (step 7
        # is S_B + S_C): they show once it and every step before it are answered.
        practising = practice.on
        worked = not practising or practice.working_shown(step.number)
        shown = {"head": text.head(step.number, step.name, step.figure, step.formula)}
        if step.blocked:
            shown["lines"], shown["results"] = "", text.blocked(step, system)
        else:
            shown["lines"] = text.worked(step, system) if worked else ""
            shown["results"] = text.results(step, system) if not practising else ""
        v = step.verdict if self.number == "8" and worked and not step.blocked else None
        shown["verdict"] = text.verdict_text(v, system) if v else ""
        return shown, (v.kind if v is not None else None)

    def _draw(self, step: Step, system: str, practice: Practice) -> None:
        self.shown, kind = self._contents(step, system, practice)
        self._text.show(self._joined())
        if self._verdict is not None:
            self._verdict.show(self.shown["verdict"])
            for each in VERDICT_KINDS:
                self._verdict.set_class(kind == each, f"-{each}")
        self._show_practice(step, system, practice)

    def _show_practice(self, step: Step, system: str, practice: Practice) -> None:
        """Practice mode's class and answer rows (or none)."""
        self.set_class(practice.on, "-practice")
        if practice.on:
            self._show_answers(step, system, practice)
        elif self._rows_box is not None:
            self._rows_box.remove()
            self._rows_box, self._rows, self.practice_keys = None, [], ()

    def _show_answers(self, step: Step, system: str, practice: Practice) -> None:
        questions = asked(step)
        keys = tuple((step.number, q.key) for q in questions) + (system, practice.generation)
        if keys != self.practice_keys or self._rows_box is None:
            self.practice_keys = keys
            if self._rows_box is not None:
                self._rows_box.remove()
            self._rows = [PracticeRow(step.number, q, system, practice.text(step.number, q, system),
                                      practice.mark(step.number, q, system))
                          for q in questions]
            self._rows_box = Vertical(*self._rows, classes="step-practice")
            self.mount(self._rows_box, after=self._text)
            return
        by_key = {q.key: q for q in step.results}
        for row in self._rows:
            q = by_key.get(row.key[1])
            if q is not None:
                row.show_mark(*practice.mark(step.number, q, system), q)
