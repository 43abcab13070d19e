"""Plotext plots on screen: a chart of the report, one panel of the flight profile.

The drawing is :mod:`tr10tui.plots` (shared with the command line); these widgets
only give it a canvas of the right size and theme, at each render.
"""

from __future__ import annotations

from textual.reactive import reactive
from textual_plotext import PlotextPlot

from tr10tui.plots import draw_chart, draw_profile_panel, set_ticks

__all__ = ["ChartPlot", "ProfilePlot", "TickedPlot"]


class TickedPlot(PlotextPlot):
    """A plotext plot drawn afresh at each render, with round ticks for its size.

    Drawing at render time means the plot's theme is in place first (plotext
    gives a text label the canvas colour current when it is drawn) and the
    ticks fit the size the plot has now.
    """

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self._painter = None

    def paint(self, painter) -> None:
        """Draw with ``painter(plt, width) -> (x_range, y_range)`` from now on."""
        self._painter = painter
        self.refresh()

    def render(self):
        if self._painter is not None:
            name = f"textual-auto-{self.app.theme}" if self.theme == "auto" else self.theme
            self.plt.theme(name)
            x_range, y_range = self._painter(self.plt, self.size.width)
            set_ticks(self.plt, y_range, self.size.height, self.size.width, x_range)
        return super().render()


class ChartPlot(TickedPlot):
    """A plotext plot of one chart, redrawn when :attr:`chart` changes.

    Without colour (``NO_COLOR``: the app draws in black and white) each curve has
    its own character, as the legend of :class:`~tr10tui.app.figure_screen.FigureScreen` says.
    """

    chart = reactive(None, always_update=True)
    #: Where a reader's cursor stands [x unit], or None (set it before :attr:`chart`).
    cursor = None

    def watch_chart(self, chart) -> None:
        if chart is not None:
            self.paint(lambda plt, width: self._paint_chart(plt, chart))

    def _paint_chart(self, plt, chart):
        draw_chart(plt, chart, title=False, mono=self.app.no_color, height=self.size.height,
                   cursor=self.cursor)
        return chart.x_range, chart.y_range


class ProfilePlot(TickedPlot):
    """One panel of the flight profile: ``quantity``, an attribute of a Profile."""

    def __init__(self, quantity: str, **kwargs) -> None:
        super().__init__(**kwargs)
        self.quantity = quantity

    def show(self, profile, comparison=None) -> None:
        """Draw ``profile`` (and the drag-free ``comparison``, dashed) from now on."""
        self.paint(lambda plt, width: draw_profile_panel(plt, profile, self.quantity, comparison,
                                                         width=width))
