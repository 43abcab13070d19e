"""A study's plot on screen: a :class:`~tr10tui.plots.study_curves.StudyChart` and its cursor.

The drawing is :mod:`tr10tui.plots.study_curves` (no Textual); this widget gives
it a canvas of the right size and theme at each render, takes the focus, and
turns the arrow keys into :class:`StudyPlot.CursorMoved` for its screen, which
moves the one cursor every plot of the screen shares and reads it.
"""

from __future__ import annotations

from textual.binding import Binding
from textual.message import Message
from textual_plotext import PlotextPlot

from tr10tui.plots.study_curves import StudyChart, draw_bars, draw_study_chart
from tr10tui.records import record

__all__ = ["Bars", "StudyPlot"]

#: Cursor stops one shift+arrow moves.
BIG_STEP = 5


@record(frozen=True)
class Bars:
    """A bar chart (Experiment 1's apogees): no cursor, round y ticks."""

    names: tuple[str, ...]
    values: tuple[float, ...]
    title: str


class StudyPlot(PlotextPlot):
    """A plotext plot of one study chart, redrawn at each render, with a cursor."""

    can_focus = True
    BINDINGS = [
        Binding("left", "cursor(-1)", "Cursor ←", show=False),
        Binding("right", "cursor(1)", "Cursor", key_display="←→"),
        Binding("shift+left", f"cursor({-BIG_STEP})", f"Cursor ← {BIG_STEP}", show=False),
        Binding("shift+right", f"cursor({BIG_STEP})", f"Cursor → {BIG_STEP}", show=False),
        Binding("home", "cursor_end(-1)", "First", show=False),
        Binding("end", "cursor_end(1)", "Last", show=False),
    ]

    @record
    class CursorMoved(Message):
        """Move the screen's cursor ``steps`` stops (``to_end``: to the first or last)."""

        plot: StudyPlot
        steps: int
        to_end: bool = False

        @property
        def control(self) -> StudyPlot:
            return self.plot

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.chart: StudyChart | Bars | None = None
        self.cursor: float | None = None  #: where the cursor stands [x unit]
        self.painted = 0  #: how many times it has been drawn (for tests)

    def show(self, chart: StudyChart | Bars, cursor: float | None = None) -> None:
        """Draw ``chart`` (with the cursor at ``cursor``) from now on."""
        self.chart = chart
        self.cursor = cursor
        self.refresh()

    def move_cursor(self, cursor: float | None) -> None:
        self.cursor = cursor
        self.refresh()

    def action_cursor(self, steps: int) -> None:
        if isinstance(self.chart, StudyChart):
            self.post_message(self.CursorMoved(self, steps))

    def action_cursor_end(self, direction: int) -> None:
        if isinstance(self.chart, StudyChart):
            self.post_message(self.CursorMoved(self, direction, to_end=True))

    def render(self):
        plt = self.plt
        plt.clear_figure()
        chart = self.chart
        if chart is not None:
            # The theme first: plotext gives a text label the canvas colour current when drawn.
            name = f"textual-auto-{self.app.theme}" if self.theme == "auto" else self.theme
            plt.theme(name)
            width, height = self.size.width, self.size.height
            if isinstance(chart, Bars):
                draw_bars(plt, chart.names, chart.values, chart.title, height=height)
            else:
                draw_study_chart(plt, chart, width=width, height=height, cursor=self.cursor)
            self.painted += 1
        return super().render()
