"""One of the report's figures on screen, with the worksheet's operating point read off.

:class:`FigureScreen` draws a chart of :mod:`tr10tui.figures.charts` (with
:mod:`tr10tui.plots`); ``FigureScreen.for_step(solution, "4")`` opens the chart a
work-area step reads.  n/p step through the figures, ←/→ move a reader's cursor
along the x axis (every curve read under it, as with a ruler on the paper chart),
x swaps the axes of a motor chart, escape closes it.  The charts are the report's, in
its units: in metric (F4) a caption says so (:data:`REPORT_UNITS_CAPTION`) rather than
converting them.
"""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.reactive import reactive
from textual.widgets import Footer, Static

from tr10tui.app.modal import Modal
from tr10tui.app.plot_widgets import ChartPlot
from tr10tui.figures import charts
from tr10tui.plots import legend_text, reading_text
from tr10tui.plots.chart import cursor_stops, cursor_text
from tr10tui.plots.study_curves import nearest_stop
from tr10tui.worksheet.display_units import METRIC

__all__ = ["REPORT_UNITS_CAPTION", "FigureScreen"]

#: Under a chart while the work area is in metric: the figures stay TR-10's, in its units.
REPORT_UNITS_CAPTION = "TR-10's charts, in the report's units: oz, ozf, in, in², ft, ft/s, oz/in²"


class FigureScreen(Modal[None]):
    """One of the report's figures, regenerated, with the worksheet's reading.

    Parameters
    ----------
    solution : tr10tui.worksheet.Solution or None
        The solved worksheet whose operating point is marked (None: bare chart).
    figure : str
        "1" (density K; "9" is the same), "2", "2A" … "10B", "11A", "11B", or
        "motor-A" / "motor-B" for a first-stage motor the report has no chart for.
    against : {"beta", "weight"}
        x axis of a motor chart: β_t, one curve per W_I (the report's), or W_I.
    """

    CSS_PATH = "figures.tcss"
    BINDINGS = [
        Binding("escape", "close", "Close"),
        Binding("n", "next_figure", "Next figure"),
        Binding("p", "previous_figure", "Previous"),
        Binding("left", "cursor(-1)", "Read the curves", key_display="←→"),
        Binding("right", "cursor(1)", "Read the curves", show=False),
        Binding("x", "swap_axes", "Swap axes"),
    ]

    figure = reactive("1", init=False)
    against = reactive("beta", init=False)

    def __init__(self, solution=None, figure: str = "1", *, against: str = "beta", **kwargs) -> None:
        super().__init__(**kwargs)
        self.solution = solution
        keys = list(charts.figure_keys())
        if figure in ("motor-A", "motor-B"):
            keys[keys.index("2") + 1:keys.index("2") + 1] = ["motor-A", "motor-B"]
        else:
            figure = charts.normalise_key(figure)
        self.keys = keys
        self.set_reactive(FigureScreen.figure, figure)
        self.set_reactive(FigureScreen.against, against)

    @classmethod
    def for_step(cls, solution, step_number: str, **kwargs) -> FigureScreen | None:
        """The figure work-area step ``step_number`` reads ("2", "4", "6", "8"; "3", "5": K), or None."""
        keys = charts.figure_keys_for_step(solution, str(step_number))
        return cls(solution, keys[0], **kwargs) if keys else None

    def compose(self) -> ComposeResult:
        with Vertical(id="figure-box"):
            yield Static(id="figure-title", classes="figure-title")
            yield ChartPlot(id="figure-plot")
            yield Static(id="figure-legend", classes="figure-text")
            yield Static(id="figure-reading", classes="figure-text")
            yield Static(REPORT_UNITS_CAPTION, id="figure-units", classes="figure-text",
                         markup=False)
            yield Footer()

    def on_mount(self) -> None:
        self._draw()

    def current_chart(self):
        """The :class:`~tr10tui.figures.charts.Chart` on screen."""
        if self.solution is None:
            return charts.chart(self.figure, against=self.against)
        return charts.chart_for_solution(self.figure, self.solution, against=self.against)

    def _draw(self) -> None:
        chart = self.current_chart()
        self.chart = chart
        self.stops = cursor_stops(chart)
        x = chart.reading.x if chart.reading is not None else None
        self.stop = nearest_stop(self.stops, x)
        self.query_one("#figure-title", Static).update(
            f"{chart.title}    [dim]({self.keys.index(self.figure) + 1}/{len(self.keys)})[/]")
        self.query_one("#figure-legend", Static).update(legend_text(chart, mono=self.app.no_color))
        self._show_cursor()
        # The workbook's units (F4 is off while this screen is open); the bare figure
        # viewer (``tr10tui figure --tui``) has none: the report's.
        metric = getattr(self.app, "unit_system", None) == METRIC
        self.query_one("#figure-units", Static).display = metric

    def _show_cursor(self) -> None:
        """The reading, the curves read at the cursor, and the chart with the cursor drawn."""
        chart, x = self.chart, float(self.stops[self.stop])
        text = reading_text(chart)
        text.append("\n")
        text.append_text(cursor_text(chart, x))
        self.query_one("#figure-reading", Static).update(text)
        plot = self.query_one(ChartPlot)
        plot.cursor = x
        plot.chart = chart

    def action_cursor(self, step: int) -> None:
        """Move the cursor one round stop along the x axis (it stops at the ends)."""
        self.stop = min(max(self.stop + step, 0), len(self.stops) - 1)
        self._show_cursor()

    def watch_figure(self) -> None:
        self._draw()

    def watch_against(self) -> None:
        self._draw()

    def action_close(self) -> None:
        self.dismiss(None)

    def action_next_figure(self) -> None:
        self.figure = self.keys[(self.keys.index(self.figure) + 1) % len(self.keys)]

    def action_previous_figure(self) -> None:
        self.figure = self.keys[(self.keys.index(self.figure) - 1) % len(self.keys)]

    def action_swap_axes(self) -> None:
        self.against = "weight" if self.against == "beta" else "beta"

    def check_action(self, action: str, parameters) -> bool | None:
        if action == "swap_axes":
            return self.figure not in ("1", "2", "11A", "11B")
        return True
