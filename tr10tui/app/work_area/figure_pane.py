"""The work area's third pane (from 160 columns): the focused step's figure, or the flight
profile, redrawn as the worksheet changes.

The step's figure is the one F7 opens (:func:`tr10tui.figures.charts.figure_keys_for_step`),
drawn by the plot widgets of :mod:`tr10tui.app.plot_widgets` with the worksheet's reading
marked; a step that reads no figure (1, 7, and 3 and 5 at the standard site) shows the
flight's altitude and velocity against time instead.  The screen loads this module only
when it is first that wide, so a narrower start pays nothing for the plots.
"""

from __future__ import annotations

from textual.containers import Vertical
from textual.widgets import Static

from tr10tui.app.plot_widgets import ChartPlot, ProfilePlot
from tr10tui.errors import Tr10Error
from tr10tui.figures import charts
from tr10tui.plots import reading_text
from tr10tui.studies.profile import profile_of
from tr10tui.worksheet import Solution
from tr10tui.worksheet import display_units as units

__all__ = ["FigurePane", "figure_key"]

#: The flight profile's panels in the pane: (attribute of a Profile, id suffix).
PANELS = (("altitude_ft", "altitude"), ("velocity_fps", "velocity"))


def figure_key(solution: Solution, step: str) -> str | None:
    """The figure the pane shows for ``step`` (None: the flight profile)."""
    keys = charts.figure_keys_for_step(solution, step)
    return keys[0] if keys else None


class FigurePane(Vertical):
    """The focused step's figure with the worksheet's reading, or the flight profile."""

    # Here, not in work_area.tcss: parsed when the pane is first made (from 160 columns).
    # (A widget's default CSS is scoped to it: each rule starts from the pane.)
    DEFAULT_CSS = """
    FigurePane > .figure-pane-title { height: auto; color: $text-primary; }
    FigurePane > ChartPlot { height: 1fr; min-height: 12; }
    FigurePane > #figure-pane-profile { height: 1fr; }
    FigurePane #figure-pane-profile > ProfilePlot { height: 1fr; min-height: 8; }
    FigurePane > .figure-pane-text { height: auto; max-height: 8; }
    """

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self._shown: tuple | None = None

    def compose(self):
        yield Static("", id="figure-pane-title", classes="figure-pane-title")
        yield ChartPlot(id="figure-pane-chart")
        with Vertical(id="figure-pane-profile"):
            for quantity, suffix in PANELS:
                yield ProfilePlot(quantity, id=f"figure-pane-{suffix}")
        yield Static("", id="figure-pane-reading", classes="figure-pane-text")

    @property
    def showing(self) -> str | None:
        """What the pane shows: a figure's key ("5A"), "profile", or None (a problem)."""
        return self._shown[1] if self._shown else None

    def show(self, solution: Solution, step: str, system: str) -> None:
        """Show the figure of ``step`` for ``solution`` (the same one again costs nothing)."""
        if not solution.ok:
            key = None
        else:
            key = figure_key(solution, step) or "profile"
        if self._shown is not None and self._shown[0] is solution and self._shown[1] == key:
            return
        self._shown = (solution, key)
        if key is None:
            self._message("No figure until the worksheet's problems are corrected: "
                          + units.convert_message(solution.first_problem(), system))
        elif key == "profile":
            self._profile(solution)
        else:
            self._chart(solution, key)

    def _parts(self, chart: bool, profile: bool) -> None:
        self.query_one("#figure-pane-chart").display = chart
        self.query_one("#figure-pane-profile").display = profile

    def _message(self, words: str) -> None:
        self._parts(False, False)
        self.query_one("#figure-pane-title", Static).update("")
        self.query_one("#figure-pane-reading", Static).update(words)

    def _chart(self, solution: Solution, key: str) -> None:
        try:
            chart = charts.chart_for_solution(key, solution)
        except (Tr10Error, ValueError) as err:
            self._message(f"No figure: {err}")
            return
        self._parts(True, False)
        self.query_one("#figure-pane-title", Static).update(
            f"[b]{chart.title}[/b]  [dim](F7: the full figure)[/]")
        self.query_one(ChartPlot).chart = chart
        self.query_one("#figure-pane-reading", Static).update(reading_text(chart))

    def _profile(self, solution: Solution) -> None:
        try:
            profile = profile_of(solution)
        except (Tr10Error, ValueError) as err:
            self._message(f"No flight profile: {err}")
            return
        self._parts(False, True)
        self.query_one("#figure-pane-title", Static).update(
            "[b]Flight profile[/b]  [dim](F8: all four panels)[/]")
        for plot in self.query(ProfilePlot):
            plot.show(profile)
        self.query_one("#figure-pane-reading", Static).update("")
