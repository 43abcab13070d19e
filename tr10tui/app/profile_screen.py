"""The flight profile on screen: altitude, velocity, net acceleration and drag against time.

:class:`ProfileScreen` draws the flight's time history (:mod:`tr10tui.studies.profile`,
with :mod:`tr10tui.plots`): every burnout, the apogee and the ejection marked.  The
model switch above the panels (or m) flies TR-10's closed forms, the measured thrust
curves, or the curves through the standard atmosphere
(:data:`~tr10tui.studies.profile.PROFILE_MODELS`); a numerical model is drawn with
the closed form dashed beside it, the closed form with the drag-free flight of
Experiment 1 dashed on request (d).  When the worksheet keeps measured
``[[flights]]``, a flight selector beside it puts one flight's measured apogee on
the altitude panel and its numbers under the panels (it is hidden otherwise).
1-4 zoom into one panel, 0 shows all four, escape closes it.
"""

from __future__ import annotations

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Grid, Horizontal, Vertical
from textual.reactive import reactive
from textual.widgets import Footer, Select, Static

from tr10tui.app.modal import Modal
from tr10tui.app.plot_widgets import ProfilePlot
from tr10tui.errors import Tr10Error
from tr10tui.plots import PROFILE_QUANTITIES, draw_profile_panel, events_text
from tr10tui.plots.profile import measured_text
from tr10tui.plots.style import POINT, hex_color
from tr10tui.studies.profile import DEFAULT_STEP_S, PROFILE_MODELS, profile_of
from tr10tui.textsafe import visible

__all__ = ["MODEL_WORDS", "ProfileScreen"]

#: Each model of the switch, in words.
MODEL_WORDS = {"closed": "TR-10's closed form", "curve": "measured thrust curve",
               "atmosphere": "measured curve, standard atmosphere"}


class ProfileScreen(Modal[None]):
    """The flight profile: altitude, velocity, net acceleration and drag against time.

    Parameters
    ----------
    solution : tr10tui.worksheet.Solution
        A solved worksheet (one that did not solve shows its first problem).
    drag_free : bool
        Also draw the drag-free flight (Experiment 1), dashed.
    step_s : float
        Time step of the profile [s].
    base_dir : path, optional
        The worksheet's folder (its motor files, and its flights' logs).
    model : str
        The model drawn first, one of :data:`~tr10tui.studies.profile.PROFILE_MODELS`.
    """

    CSS_PATH = "figures.tcss"
    CSS = """
    #profile-head { height: 1; background: $primary 30%; }
    #profile-head Static#profile-title { width: 1fr; background: transparent; }
    #profile-head Select { width: 40; margin-left: 1; }
    #profile-head Select, #profile-head SelectCurrent { background: transparent; }
    """
    BINDINGS = [
        Binding("escape", "close", "Close"),
        Binding("m", "next_model", "Model"),
        Binding("d", "toggle_drag_free", "Drag-free"),
        Binding("1", "zoom(1)", "Altitude", show=False),
        Binding("2", "zoom(2)", "Velocity", show=False),
        Binding("3", "zoom(3)", "Accel.", show=False),
        Binding("4", "zoom(4)", "Drag", show=False),
        Binding("0", "zoom(0)", "All four", show=False),
        Binding("z", "cycle_zoom", "1-4 zoom"),
    ]

    drag_free = reactive(False, init=False)
    zoom = reactive(0, init=False)
    model = reactive("closed", init=False)

    def __init__(self, solution, drag_free: bool = False, *, step_s: float = DEFAULT_STEP_S,
                 base_dir=None, model: str = "closed", **kwargs) -> None:
        super().__init__(**kwargs)
        self.solution = solution
        self.step_s = step_s
        self.base_dir = base_dir
        self.profile = None
        #: The drag-free flight (Experiment 1), once asked for.
        self.comparison = None
        self.problem = None
        #: Each model's profile, or why it cannot be flown, once drawn.
        self._flown: dict[str, object] = {}
        try:
            self.profile = self._fly("closed")
        except (Tr10Error, ValueError) as err:
            self.problem = str(err)
        self.flights, self.flights_problem = _recorded_flights(solution)
        #: The measured flight shown (its number in [[flights]], 1-based), or None.
        self.flight: int | None = None
        self.set_reactive(ProfileScreen.drag_free, bool(drag_free))
        if model in PROFILE_MODELS and model != "closed" and self.profile is not None:
            self.set_reactive(ProfileScreen.model, model)

    def _fly(self, model: str):
        """The profile of ``model`` (cached); raises what :func:`profile_of` raises."""
        if model not in self._flown:
            try:
                self._flown[model] = profile_of(self.solution, self.step_s, model=model,
                                                base_dir=self.base_dir)
            except (Tr10Error, ValueError) as err:
                self._flown[model] = err
        found = self._flown[model]
        if isinstance(found, Exception):
            raise found
        return found

    def compose(self) -> ComposeResult:
        title = getattr(getattr(self.solution, "worksheet", None), "title", "") or "Flight"
        with Vertical(id="profile-box"):
            with Horizontal(id="profile-head"):
                yield Static(f"Flight profile  {visible(title)}", id="profile-title",
                             classes="figure-title", markup=False)
                yield Select([(words, m) for m, words in MODEL_WORDS.items()], value=self.model,
                             allow_blank=False, compact=True, id="profile-model")
                flights = Select([(f"flight {k}: {_flight_words(f)}", k)
                                  for k, f in enumerate(self.flights, start=1)],
                                 prompt="no measured flight", compact=True, id="profile-flight")
                flights.display = bool(self.flights)
                yield flights
            with Grid(id="profile-grid"):
                for k, (quantity, _, _) in enumerate(PROFILE_QUANTITIES, start=1):
                    yield ProfilePlot(quantity, id=f"profile-{quantity.split('_')[0]}",
                                      classes=f"panel-{k}")
            yield Static(id="profile-events", classes="figure-text")
            yield Footer()

    def on_mount(self) -> None:
        if self.profile is None:
            self.query_one("#profile-head Select#profile-model").display = False
            self.query_one("#profile-grid").display = False
            self.query_one("#profile-events", Static).update(
                Text(f"No profile: {self.problem}", style="bold red"))
            return
        self._draw()

    # ------------------------------------------------------------------ drawing

    def shown_profile(self):
        """The profile drawn now: the chosen model's (None when it cannot be flown)."""
        try:
            return self._fly(self.model)
        except (Tr10Error, ValueError):
            return None

    def _draw(self) -> None:
        if self.profile is None:
            return
        grid = self.query_one("#profile-grid")
        events = self.query_one("#profile-events", Static)
        try:
            profile = self._fly(self.model)
        except (Tr10Error, ValueError) as err:
            grid.display = False
            events.update(Text(f"No {MODEL_WORDS[self.model]} profile: {err}\nm or the model "
                               "switch: another model", style="bold red"))
            return
        grid.display = True
        if self.model == "closed":
            if self.drag_free and self.comparison is None:
                self.comparison = profile_of(self.solution, self.step_s, drag_free=True)
            beside = self.comparison if self.drag_free else None
            text = events_text(profile, beside)
        else:  # the closed form dashed beside a numerical model's flight
            beside = self.profile
            text = events_text(profile)
            text.append(f"\n╌╌ TR-10's closed form: apogee {beside.apogee.altitude_ft:.0f} ft "
                        f"at {beside.apogee.t_s:.2f} s", style="bold")
        measured = self._measured()
        compared = self._compared() if measured is not None else None
        if compared is not None:  # the log's trace over the prediction, with the differences
            text.append("\n")
            text.append_text(measured_text(compared))
        elif measured is not None:
            text.append(f"\n━━ measured flight {self.flight} ({measured.source}): "
                        + _measured_words(measured), style=f"bold {hex_color(POINT)}")
        for plot in self.query(ProfilePlot):
            if plot.quantity == "altitude_ft" and compared is not None:
                plot.paint(lambda plt, width, c=compared: draw_profile_panel(
                    plt, c.profile, "altitude_ft", beside, width=width, measured=c))
            elif plot.quantity == "altitude_ft" and measured is not None \
                    and measured.apogee_ft is not None:
                plot.paint(_with_apogee_line(profile, beside, float(measured.apogee_ft)))
            else:
                plot.show(profile, beside)
        events.update(text)

    def _compared(self):
        """The chosen flight beside this model's prediction
        (:func:`tr10tui.studies.measured.compare_flight`), or None when it cannot be (its
        log unreadable, say: the flight's own numbers are then shown)."""
        from tr10tui.studies.measured import compare_flight

        try:
            return compare_flight(self.solution, self.flight, self.base_dir, self.model,
                                  step_s=self.step_s)
        except (Tr10Error, ValueError):
            return None

    def _measured(self):
        """The measured flight chosen (a FlightRecord), or None."""
        if self.flight is None or not 1 <= self.flight <= len(self.flights):
            return None
        return self.flights[self.flight - 1]

    # ------------------------------------------------------------------ keys and switches

    def watch_drag_free(self) -> None:
        self._draw()

    def watch_model(self, model: str) -> None:
        switch = self.query_one("#profile-model", Select)
        if switch.value != model:
            with switch.prevent(Select.Changed):
                switch.value = model
        self._draw()

    @on(Select.Changed, "#profile-model")
    def _model_switched(self, event: Select.Changed) -> None:
        if event.value is not Select.NULL and event.value in PROFILE_MODELS:
            self.model = str(event.value)

    @on(Select.Changed, "#profile-flight")
    def _flight_chosen(self, event: Select.Changed) -> None:
        self.flight = None if event.value is Select.NULL else int(event.value)
        self._draw()

    def watch_zoom(self, zoom: int) -> None:
        grid = self.query_one("#profile-grid")
        grid.set_class(zoom != 0, "zoomed")
        for plot in self.query(ProfilePlot):
            plot.set_class(plot.has_class(f"panel-{zoom}"), "shown")

    def action_close(self) -> None:
        self.dismiss(None)

    def action_next_model(self) -> None:
        if self.profile is not None:
            self.model = PROFILE_MODELS[(PROFILE_MODELS.index(self.model) + 1) % len(PROFILE_MODELS)]

    def action_toggle_drag_free(self) -> None:
        if self.profile is None:
            return
        if self.model != "closed":
            self.notify("The drag-free flight (Experiment 1) is the closed form's: switch the "
                        "model to TR-10's closed form (m) first.", timeout=4)
            return
        self.drag_free = not self.drag_free

    def action_zoom(self, panel: int) -> None:
        self.zoom = int(panel)

    def action_cycle_zoom(self) -> None:
        self.zoom = (self.zoom + 1) % (len(PROFILE_QUANTITIES) + 1)


def _recorded_flights(solution) -> tuple[list, str | None]:
    """The worksheet's [[flights]] (FlightRecords), and why they cannot be read (or None)."""
    ws = getattr(solution, "worksheet", None)
    table = None if ws is None else ws.extra.get("flights")
    if not table:
        return [], None
    from tr10tui.studies.flights import flights_from_table

    try:
        return flights_from_table(table), None
    except Tr10Error as err:
        return [], str(err)


def _flight_words(flight) -> str:
    """"log logs/f3.csv, 1094 ft" for the flight selector."""
    apogee = "" if flight.apogee_ft is None else f", {flight.apogee_ft:.0f} ft"
    return f"{flight.source}{apogee}"


def _measured_words(flight) -> str:
    parts = []
    if flight.apogee_ft is not None:
        parts.append(f"apogee {flight.apogee_ft:.0f} ft")
    if flight.time_s is not None:
        parts.append(f"{flight.time_s:.2f} s from lift-off to apogee")
    if flight.ejection_time_s is not None:
        parts.append(f"ejection at {flight.ejection_time_s:.2f} s")
    return ", ".join(parts) or "no apogee or time recorded"


def _with_apogee_line(profile, beside, apogee_ft: float):
    """A painter of the altitude panel with the measured apogee [ft] as a level line."""

    def paint(plt, width):
        x_range, (bottom, top) = draw_profile_panel(plt, profile, "altitude_ft", beside,
                                                    width=width)
        plt.horizontal_line(apogee_ft, color=POINT)
        if apogee_ft > top:
            top = apogee_ft * 1.05
            plt.ylim(bottom, top)
        return x_range, (bottom, top)

    return paint
