"""Experiment 2 on screen: record flights, solve each for C_D, Figures 12 and 13 with the flights.

A flight is typed (its apogee and/or time to apogee), read from an altimeter's log
("Add log": :func:`tr10tui.studies.flights.flight_from_log`, the log inside the
worksheet's folder), or reduced from tracking stations' angles ("Add tracked flight":
:func:`tr10tui.studies.flights.flight_from_tracking`, TR-3's reductions, the same
[[flights]] entry as ``tr10tui flights FILE --add-tracking``; a two-station track
whose answers differ by more than 10 % is refused in words unless "keep an open
track" is ticked); the table says where each came from (typed, log, tracking).
When flights have logs, the C_D that best fits each log's whole coast is shown too
(:func:`tr10tui.studies.trace_fit.fit_trace` with the numerical prediction,
:func:`tr10tui.studies.measure_cd.measure_cd_traces`), beside TR-10's one-number C_Ds.
"""

from __future__ import annotations

from pathlib import Path

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Grid, Horizontal, VerticalScroll
from textual.widgets import Button, Checkbox, DataTable, Input, Select, Static

from tr10tui.app.studies.base import StudyScreen, field, number_input, reset_table
from tr10tui.app.studies.plot import StudyPlot
from tr10tui.errors import InputError, Tr10Error
from tr10tui.plots.study_curves import Curve, Mark, StudyChart
from tr10tui.plots.style import GUIDE, OWN, POINT, POINT_MARKER, hex_color
from tr10tui.studies.checks import require_single_stage
from tr10tui.studies.flights import (
    TRACKING_KEYS,
    TRACKING_WORDS,
    FlightRecord,
    flight_from_log,
    flight_from_tracking,
    flights_from_table,
    flights_to_table,
    log_path,
)
from tr10tui.studies.measure_cd import WHAT, cd_curves, cd_grid, measure_cd
from tr10tui.studies.tables import cell
from tr10tui.worksheet.limits import MAX_NOTE_CHARS

__all__ = ["MeasureCdScreen", "flight_source"]

#: The form's fields, in the order a flight is typed (the focus returns to the first).
_FIELDS = ("flight-apogee", "flight-time", "flight-temperature", "flight-note")
#: The prediction the logs' traces are fitted by (the real curve through the atmosphere).
TRACE_METHOD = "numerical"
#: Each tracking reading typed in the form: (input, label, name in words, unit, top of range).
#: same_side is the in-line form's choice (#track-side), not a number.
TRACKING_INPUTS = {
    "distance_ft": ("track-distance", "distance to the pad [ft]",
                    "the distance from the station to the pad", "feet", None),
    "elevation_deg": ("track-elevation", "elevation angle [deg]", "the elevation angle",
                      "degrees", 90),
    "baseline_ft": ("track-baseline", "baseline [ft]", "the baseline between the stations",
                    "feet", None),
    "elevation1_deg": ("track-elevation1", "station 1 elevation [deg]",
                       "station 1's elevation angle", "degrees", 90),
    "azimuth1_deg": ("track-azimuth1", "station 1 azimuth [deg]",
                     "station 1's azimuth from the baseline", "degrees", 180),
    "elevation2_deg": ("track-elevation2", "station 2 elevation [deg]",
                       "station 2's elevation angle", "degrees", 90),
    "azimuth2_deg": ("track-azimuth2", "station 2 azimuth [deg]",
                     "station 2's azimuth from the baseline", "degrees", 180),
}
#: Where the rocket was, for two stations in line (the value: same_side).
SIDE_WORDS = {"between": ("between the stations", False),
              "same-side": ("beyond both (same side)", True)}


def _blank_ok(entry: Input) -> Input:
    """A number field that may stay empty (not marked invalid once a flight is added)."""
    entry.valid_empty = True
    return entry


def flight_source(flight: FlightRecord) -> str:
    """Where a flight's numbers came from, in a word: "typed", "log" or "tracking" (the
    log's file and the tracking method are :attr:`FlightRecord.source`'s)."""
    if flight.log:
        return "log"
    if flight.tracking:
        return "tracking"
    return "typed"


class MeasureCdScreen(StudyScreen):
    """Experiment 2: record flights, solve each for C_D, Figures 12 and 13 with the flights."""

    TITLE_TEXT = "Experiment 2: drag coefficient from flights"
    BINDINGS = [
        Binding("escape", "close", "Close"),
        Binding("ctrl+r", "add_flight", "Record flight"),
        Binding("delete", "delete_flight", "Delete flight"),
    ]

    def __init__(self, worksheet, base_dir=None, **kwargs) -> None:
        super().__init__(worksheet, base_dir, **kwargs)
        try:
            self.flights = flights_from_table(self.worksheet.extra.get("flights"))
        except Tr10Error as err:
            self.flights = []
            self.problem = f"the file's flights cannot be read: {err}"
            self.rocket = None
        self.measurement = None
        #: The logs' traces fitted (:class:`~tr10tui.studies.measure_cd.TraceMeasurement`),
        #: None when no flight has a log.
        self.traces = None
        #: Per flight with a log: its TraceFit, or why its log cannot be read (in words).
        self.trace_fits: dict[int, object] = {}
        self._fitted: dict[tuple, object] = {}
        self._curve = None

    @property
    def folder(self) -> Path:
        """The worksheet's folder: where its logs lie."""
        return Path(self.base_dir) if self.base_dir is not None else Path.cwd()

    def compose_body(self) -> ComposeResult:
        # One scrolling column: the tracking fields may not leave the plots their room at 80x24.
        with VerticalScroll(id="cd-body"):
            yield from self._compose_column()

    def _compose_column(self) -> ComposeResult:
        site = f"{self.rocket.site_temperature_f:g} (site)"
        with Grid(classes="study-form"):
            yield field("measured apogee [ft]",
                        _blank_ok(number_input("flight-apogee", placeholder="e.g. 520", minimum=0)))
            yield field("time to apogee [s]",
                        _blank_ok(number_input("flight-time", placeholder="t_b + t_c", minimum=0)))
            yield field("launch temperature [°F]",
                        _blank_ok(number_input("flight-temperature", placeholder=site)))
            yield field("note", Input(placeholder="wind, tracking …", id="flight-note",
                                      compact=True, max_length=MAX_NOTE_CHARS))
            yield Button("Add flight", id="add-flight", compact=True)
            yield Horizontal(Static("altimeter log", classes="label"),
                             Input(placeholder="file in the worksheet's folder", id="flight-log",
                                   compact=True),
                             Button("Add log", id="add-log", compact=True), classes="field")
        yield from self._compose_tracking()
        error = Static("", id="flight-error", classes="form-error")
        error.display = False
        yield error
        yield DataTable(id="flights", cursor_type="row", zebra_stripes=True)
        yield Static(id="cd-summary", classes="study-text")
        with Horizontal(classes="plots"):
            yield StudyPlot(id="cd-apogee-plot")
            yield StudyPlot(id="cd-time-plot")
        yield Static(id="study-reading", classes="study-reading")

    def _compose_tracking(self) -> ComposeResult:
        """The tracking stations' form: the method, then only the readings it takes (none
        until a method is picked: :meth:`_show_tracking_fields`)."""
        hidden = [field("the rocket", Select([(w, k) for k, (w, _s) in SIDE_WORDS.items()],
                                             value="between", allow_blank=False,
                                             id="track-side", compact=True)),
                  Checkbox("keep an open track", id="track-keep-open", compact=True),
                  *(field(label, _blank_ok(number_input(input_id, minimum=0, maximum=top)))
                    for input_id, label, _name, _unit, top in TRACKING_INPUTS.values()),
                  Button("Add tracked flight", id="add-tracking", compact=True)]
        with Grid(classes="study-form", id="tracking-form"):
            yield field("tracking", Select([(w, m) for m, w in TRACKING_WORDS.items()],
                                           prompt="none (angles)", id="track-method",
                                           compact=True))
            for widget in hidden:
                widget.display = False
                yield widget
        said = Static("", id="track-said", classes="study-text")
        said.display = False
        yield said

    @on(Select.Changed, "#track-method")
    def _method_changed(self, event: Select.Changed) -> None:
        self._show_tracking_fields()
        first = self._tracking_ids()
        if first and self.focused is event.select:  # picked: its first reading is next
            self.query_one(f"#{first[0]}", Input).focus()

    def _tracking_method(self) -> str | None:
        value = self.query_one("#track-method", Select).value
        return value if value in TRACKING_KEYS else None

    def _tracking_ids(self) -> list[str]:
        """The inputs of the method picked, in :data:`TRACKING_KEYS` order."""
        method = self._tracking_method()
        return [TRACKING_INPUTS[k][0] for k in TRACKING_KEYS.get(method, ()) if k != "same_side"]

    def _show_tracking_fields(self) -> None:
        """Only the readings the picked method takes (nothing but the choice before one is)."""
        method = self._tracking_method()
        shown = set(self._tracking_ids())
        for _key, (input_id, *_rest) in TRACKING_INPUTS.items():
            self.query_one(f"#{input_id}", Input).parent.display = input_id in shown
        self.query_one("#track-side", Select).parent.display = method == "in-line"
        self.query_one("#track-keep-open", Checkbox).display = method == "azimuth"
        self.query_one("#add-tracking", Button).display = method is not None

    def compute(self) -> None:
        require_single_stage(self.rocket, WHAT)
        table = self.query_one("#flights", DataTable)
        self.measurement = None
        if self.flights:
            self.measurement = measure_cd(self.rocket, self.flights)
        self._fit_traces()
        # A column only when a flight fills it: the table fits 80 columns with the logs' C_Ds.
        temps = any(f.temperature_f is not None for f in self.flights)
        notes = any(f.note for f in self.flights)
        columns = ["#", "from", "apogee", "time", *(["°F"] if temps else []),
                   *(["note"] if notes else []), "C_D (apogee)", "C_D (time)",
                   *(["C_D (trace)"] if self.trace_fits else [])]
        reset_table(table, *columns)
        found = {} if self.measurement is None else {
            (m.flight, m.kind): m for m in self.measurement.measurements}
        for k, f in enumerate(self.flights, start=1):
            def solved(kind, k=k):
                m = found.get((k, kind))
                if m is None:
                    return ""
                return Text("refused", style="bold red") if m.cd is None else cell(m.cd, 3)
            row = [str(k), flight_source(f), "" if f.apogee_ft is None else f"{f.apogee_ft:g} ft",
                   "" if f.time_s is None else f"{f.time_s:g} s"]
            if temps:
                row.append("" if f.temperature_f is None else f"{f.temperature_f:g}")
            if notes:
                row.append(f.note)
            row += [solved("apogee"), solved("time")]
            if self.trace_fits:
                row.append(self._trace_cell(k))
            table.add_row(*row, key=str(k))
        self.query_one("#cd-summary", Static).update(
            Text.assemble(self._summary_text(), "\n", self._key_text()))
        self._show_plots()

    def _summary_text(self) -> Text:
        text = Text()
        m = self.measurement
        if m is None:
            text.append("No flights yet: enter a measured apogee and/or the time from lift-off "
                        "to apogee, then Add flight. The report advises at least three.",
                        style="dim")
            return text
        text.append(f"C_D = {cell(m.cd_mean, 3)}", style="bold")
        text.append(f"  (sample std {cell(m.cd_std, 3)}, {len(m.cd_values)} value(s) from "
                    f"{m.flights} flight(s); C_D on the {self.rocket.diameter_in:g} in body)")
        for w in m.warnings:
            text.append(f"\n⚠ {w}", style="yellow")
        for r in m.refused:
            text.append(f"\n✗ {r.refused}", style="red")
        self._traces_text(text)
        return text

    # ------------------------------------------------------------------ the logs' traces

    def _fit_traces(self) -> None:
        """Fit each logged flight's whole coast (each log read and fitted once)."""
        from tr10tui.flightlog import read_flight_log
        from tr10tui.studies.measure_cd import measure_cd_traces
        from tr10tui.studies.trace_fit import fit_trace, worksheet_curve

        self.trace_fits, self.traces = {}, None
        for k, f in enumerate(self.flights, start=1):
            if not f.log:
                continue
            key = (f.log, f.temperature_f)
            if key not in self._fitted:
                try:
                    if self._curve is None:
                        self._curve = worksheet_curve(self.worksheet, self.rocket, self.base_dir)
                    log = read_flight_log(log_path(f.log, self.folder, f"flights[{k}].log"))
                    self._fitted[key] = fit_trace(log, self.rocket, self._curve,
                                                  temperature_f=f.temperature_f,
                                                  methods=(TRACE_METHOD,))
                except Tr10Error as err:
                    self._fitted[key] = f"flight {k}: {err}"
            self.trace_fits[k] = self._fitted[key]
        fits = [fit for fit in self.trace_fits.values() if not isinstance(fit, str)]
        if fits:
            self.traces = measure_cd_traces(fits, TRACE_METHOD)

    def _trace_cell(self, k: int):
        fit = self.trace_fits.get(k)
        if fit is None:
            return ""
        if isinstance(fit, str) or fit.reason(TRACE_METHOD) is not None:
            return Text("refused", style="bold red")
        found = fit.fits[TRACE_METHOD]
        return f"{cell(found.cd, 3)}±{cell(found.cd_uncertainty, 3)}"

    def _traces_text(self, text: Text) -> None:
        """The logs' C_D, below the typed numbers' (nothing when no flight has a log)."""
        t = self.traces
        if t is not None and t.cd_mean is not None:
            how = t.accepted[0].fits[TRACE_METHOD].flown_by
            text.append(f"\nFrom the logs' whole coasts: C_D = {cell(t.cd_mean, 3)}", style="bold")
            text.append(f"  (sample std {cell(t.cd_std, 3)}, {t.flights} log(s); fitted by "
                        f"{how})")
            for w in t.warnings:
                text.append(f"\n⚠ {w}", style="yellow")
        elif t is not None:
            text.append("\nNo log gives a drag coefficient from its coast.", style="bold")
        for fit in self.trace_fits.values():
            why = fit if isinstance(fit, str) else fit.reason(TRACE_METHOD)
            if why:
                text.append(f"\n✗ {why}", style="red")

    def _show_plots(self) -> None:
        rocket = self.rocket
        grid = cd_grid(self.measurement, rocket.cd)
        apogee, total = cd_curves(rocket, grid)
        accepted = [] if self.measurement is None else self.measurement.accepted
        mean = None if self.measurement is None else self.measurement.cd_mean
        marks = [Mark(rocket.cd)]
        if mean is not None:
            marks.append(Mark(mean, guide_color=POINT))

        def chart(y, kind, title, quantity, unit, decimals):
            points = [(m.cd, m.measured) for m in accepted if m.kind == kind]
            curves = [Curve(grid, y, "this rocket", unit, decimals)]
            if points:
                curves.append(Curve([p[0] for p in points], [p[1] for p in points],
                                    "measured", unit, decimals, points=True))
            return StudyChart(title, quantity, "drag coefficient C_D", "", unit, tuple(curves),
                              tuple(marks))

        self.show_charts({
            "cd-apogee-plot": chart(apogee, "apogee", "Figure 12: total altitude",
                                    "total altitude", "ft", 0),
            "cd-time-plot": chart(total, "time", "Figure 13: t_b + t_c to apogee",
                                  "time to apogee", "s", 2),
        })

    @staticmethod
    def _key_text() -> Text:
        """What the marks on Figures 12 and 13 are."""
        return Text.assemble((f"{POINT_MARKER} measured flights   │ their mean C_D", hex_color(POINT)),
                             "   ", ("│", hex_color(GUIDE)), " ", (POINT_MARKER, hex_color(OWN)),
                             " the worksheet's C_D", style="dim")

    @on(Input.Submitted, ", ".join(f"#{f}" for f in _FIELDS))
    @on(Button.Pressed, "#add-flight")
    def _add_from_form(self) -> None:
        self.action_add_flight()

    def action_add_flight(self) -> None:
        """Add the flight typed in the form (apogee, time, temperature, note)."""
        def typed() -> FlightRecord:
            apogee = self.read_number("flight-apogee", "the apogee", "ft")
            time_s = self.read_number("flight-time", "the time to apogee", "s")
            temp = self.read_number("flight-temperature", "the launch temperature", "°F")
            if apogee is None and time_s is None:
                raise InputError("enter a measured apogee, a time from lift-off to apogee, or both")
            return FlightRecord(apogee, time_s, temp,
                                self.query_one("#flight-note", Input).value.strip())

        # The next flight's apogee goes in the first field.
        self._add(typed, _FIELDS, focus=_FIELDS[0])

    @on(Input.Submitted, "#flight-log")
    @on(Button.Pressed, "#add-log")
    def action_add_log(self) -> None:
        """Add the flight of the altimeter's log named in the log field."""
        def logged() -> FlightRecord:
            text = self.query_one("#flight-log", Input).value.strip()
            if not text:
                raise InputError("give the path of an altimeter's log (a file in the "
                                 f"worksheet's folder, {self.folder})")
            path = Path(text).expanduser()
            path = path if path.is_absolute() else self.folder / path
            temp = self.read_number("flight-temperature", "the launch temperature", "°F")
            flight, _ = flight_from_log(path, self.folder, temperature_f=temp,
                                        note=self.query_one("#flight-note", Input).value.strip())
            return flight

        self._add(logged, ("flight-log", "flight-note", "flight-temperature"))

    @on(Input.Submitted, ", ".join(f"#{i}" for i, *_r in TRACKING_INPUTS.values()))
    @on(Button.Pressed, "#add-tracking")
    def action_add_tracking(self) -> None:
        """Add the flight the tracking stations' angles give (the time to apogee, launch
        temperature and note typed above go with it); the stations' positions stay for
        the next flight, and the focus goes to its first angle."""
        method = self._tracking_method()
        if method is None:
            return
        found = []

        def tracked() -> FlightRecord:
            if self.query_one("#flight-apogee", Input).value.strip():
                raise InputError("a tracked flight's apogee comes from its angles: empty the "
                                 "measured apogee field (or Add flight to record it as typed)")
            readings = {}
            for key in TRACKING_KEYS[method]:
                if key == "same_side":
                    readings[key] = SIDE_WORDS[self.query_one("#track-side", Select).value][1]
                    continue
                input_id, _label, name, unit, _top = TRACKING_INPUTS[key]
                readings[key] = self.read_number(input_id, name, unit)
                if readings[key] is None:
                    raise InputError(f"enter {name} ({TRACKING_WORDS[method]})")
            flight, result = flight_from_tracking(
                method, readings,
                time_s=self.read_number("flight-time", "the time to apogee", "s"),
                temperature_f=self.read_number("flight-temperature", "the launch temperature",
                                               "°F"),
                note=self.query_one("#flight-note", Input).value.strip(),
                keep_open=self.query_one("#track-keep-open", Checkbox).value)
            found.append(result)
            return flight

        angles = [i for i in self._tracking_ids() if i not in ("track-distance", "track-baseline")]
        flight = self._add(tracked, [*angles, "flight-time", "flight-temperature", "flight-note"],
                           focus=angles[0])
        if flight is not None:
            result = found[0]
            words = Text(f"Added flight {len(self.flights)}: {flight.apogee_ft:g} ft from "
                         f"{result.method}" + (f" (closure {result.closure_percent:.1f} %)"
                                               if result.closed else ""))
            for w in result.warnings:
                words.append(f"\n⚠ {w}", style="yellow")
            said = self.query_one("#track-said", Static)
            said.update(words)
            said.display = True

    def _add(self, make, cleared, focus=None) -> FlightRecord | None:
        """Add the flight ``make()`` reads from the form, once Experiment 2 can use it:
        a refusal is shown under the form and nothing is added; the fields ``cleared``
        are emptied and ``focus`` takes the focus.  The flight added, or None."""
        error = self.query_one("#flight-error", Static)
        if self.rocket is None:
            return None
        self.query_one("#track-said", Static).display = False  # the last tracked flight's words
        try:
            flight = make()
            trial = measure_cd(self.rocket, [flight])
            if trial.refused:
                k = len(self.flights) + 1
                raise InputError("; ".join(m.refused.replace("flight 1:", f"flight {k}:", 1)
                                           for m in trial.refused))
        except Tr10Error as err:
            error.update(f"Not added: {err}")
            error.display = True
            return None
        error.update("")
        error.display = False
        self.flights.append(flight)
        for input_id in cleared:
            self.query_one(f"#{input_id}", Input).value = ""
        if focus is not None:
            self.query_one(f"#{focus}", Input).focus()
        self._flights_changed()
        return flight

    def action_delete_flight(self) -> None:
        table = self.query_one("#flights", DataTable)
        if not self.flights or table.row_count == 0:
            return
        row = min(max(table.cursor_row, 0), len(self.flights) - 1)
        del self.flights[row]
        self._flights_changed()

    def _flights_changed(self) -> None:
        self.worksheet.extra["flights"] = flights_to_table(self.flights)
        self.changes["flights"] = self.worksheet.extra["flights"]
        self.update_study()
