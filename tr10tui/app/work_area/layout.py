"""The work area's layout by the terminal's width, and the groups of the inputs pane.

Below :data:`WIDE_FROM` columns the work area is one column that scrolls: the inputs,
then the eight steps.  From :data:`WIDE_FROM` columns it is two panes side by side, each
scrolling on its own: the inputs (everything a user types) and the steps.  From
:data:`WIDER_FROM` columns a third pane shows the figure of the focused step, or the
flight profile (:mod:`tr10tui.app.work_area.figure_pane`, loaded only then).  The screen
carries the classes ``-wide`` (two panes or three) and ``-wider`` (three), and
``work_area.tcss`` does the rest.
"""

from textual.containers import Vertical

#: The layouts, narrowest first.
NARROW, WIDE, WIDER = "narrow", "wide", "wider"
#: Columns from which the inputs and the steps stand side by side.
WIDE_FROM = 120
#: Columns from which a third pane shows the focused step's figure or the flight profile.
WIDER_FROM = 160
#: The screen's classes in each layout.
CLASSES = {NARROW: (), WIDE: ("-wide",), WIDER: ("-wide", "-wider")}


def layout_for(width: int) -> str:
    """The layout for a terminal ``width`` columns wide."""
    if width >= WIDER_FROM:
        return WIDER
    return WIDE if width >= WIDE_FROM else NARROW


class InputGroup(Vertical):
    """A group of the inputs pane ("Rocket", "Drag", ...) and the step it feeds.

    F7 opens the figure of :attr:`number`, and the figure pane shows it, while a
    field of the group has the focus (as a step's own number does for the step).
    """

    def __init__(self, number: str, heading: str, *children, id: str):
        super().__init__(*children, id=id, classes="input-group")
        #: The step the group's inputs feed ("2": the drag form factor).
        self.number = number
        # The heading is the group's border title (in its top border line): one widget
        # fewer to mount per group than a heading of its own.
        self.border_title = heading
