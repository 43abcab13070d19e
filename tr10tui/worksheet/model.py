"""The inputs of a TR-10 worksheet, as a person fills them in.

Values are kept exactly as given (a float, or ``None`` when left blank), so a
bad value can be shown and corrected without losing anything else; checking
them is :func:`tr10tui.worksheet.validate.check`'s job.
"""

from dataclasses import field, replace

from tr10tui.records import record

#: The report's standard conditions: sea level, 59 °F.
STANDARD_ALTITUDE_FT = 0.0
STANDARD_TEMPERATURE_F = 59.0


@record
class Stage:
    """One stage: N identical motors, the first stage to fire first.

    ``motor`` is a catalogue designation with its delay ("A8-3"); the top stage's
    delay is the ejection delay.  The overrides replace the catalogue's figures.
    ``airframe_oz`` is a lower stage's booster airframe, which drops with it.
    ``motor_file`` names a RASP .eng file (relative to the worksheet) instead.
    ``manufacturer`` picks the maker of a designation several makers make (the
    current data set: "Quest", "AeroTech"); left out, Estes where Estes makes it.
    """

    motor: str | None = "A8-3"
    count: float | None = 1
    airframe_oz: float | None = None
    motor_weight_oz: float | None = None
    propellant_oz: float | None = None
    thrust_oz: float | None = None
    burn_s: float | None = None
    motor_file: str | None = None
    delay_s: float | None = None  # the delay flown (a designation's or a file's otherwise)
    manufacturer: str | None = None  # the maker, for a designation several makers make


@record(frozen=True)
class PracticeRecord:
    """A student's practice mode on the worksheet (the ``[practice]`` table).

    ``answers`` are the answers checked, by ``"step.result"`` ("7.apogee_ft") in the
    report's units; ``revealed`` the results shown; the counts are the score they made
    (:class:`tr10tui.worksheet.practice.Score`).  Frozen: the workbook replaces it.
    """

    answers: dict[str, float] = field(default_factory=dict)
    revealed: tuple[str, ...] = ()
    asked: int = 0
    right: int = 0
    report_readings: int = 0
    shown: int = 0


@record
class Worksheet:
    """Everything a TR-10 work area asks for (report units: oz, in, ft, °F)."""

    title: str = "Untitled rocket"
    body_tube: str | None = None
    diameter_in: float | None = None
    empty_weight_oz: float | None = None
    cd: float | None = None
    cda_in2: float | None = None
    site_altitude_ft: float | None = STANDARD_ALTITUDE_FT
    site_temperature_f: float | None = STANDARD_TEMPERATURE_F
    #: Launch-rod length [ft]; None: the default 3 ft (tr10tui.worksheet.limits).
    site_rod_length_ft: float | None = None
    stages: list[Stage] = field(default_factory=lambda: [Stage()])
    #: The motor data set (top-level ``motor_data``): "current" (today's motors, the
    #: bundled thrust-curve library) or "report" (TR-10's figures); None: not given,
    #: which flies "current" (docs/model.md §5.7).
    motor_data: str | None = None
    #: The report's own chart readings, shown for comparison (s_b_ft, v_b_fps, ...).
    report: dict[str, float] = field(default_factory=dict)
    #: OpenRocket's stored results for this rocket (``[openrocket]``, written by
    #: ``tr10tui import-ork``), shown beside the model's: keys of :data:`OPENROCKET_KEYS`.
    openrocket: dict[str, float | str] = field(default_factory=dict)
    #: Tables other parts of the product keep in the file (experiments, studies).
    extra: dict[str, object] = field(default_factory=dict)
    #: A student's practice (the ``[practice]`` table), or None.  Not compared: it is
    #: no input of the rocket (the report's readings still apply while practising).
    practice: PracticeRecord | None = field(default=None, compare=False)
    #: The TOML text this worksheet was loaded from, or None for a new one.  A save
    #: updates that text in place, so the file keeps its comments and key order
    #: (:func:`tr10tui.worksheet.file.dumps`).  Not compared: two worksheets with the
    #: same inputs are equal whatever file they came from.
    source_text: str | None = field(default=None, compare=False, repr=False)

    def copy(self, **changes) -> "Worksheet":
        """A deep-enough copy (stages and tables are copied too) with ``changes`` applied.

        The copy keeps ``source_text``; pass ``source_text=None`` for a worksheet that
        should be saved in the canonical form (a new one made from a template).
        """
        fresh = replace(
            self,
            stages=[replace(s) for s in self.stages],
            report=dict(self.report),
            openrocket=dict(self.openrocket),
            extra={k: (list(v) if isinstance(v, list) else dict(v) if isinstance(v, dict) else v)
                   for k, v in self.extra.items()},
        )
        return replace(fresh, **changes) if changes else fresh


#: Keys the [report] table may hold, with their meaning (report chart readings).
REPORT_KEYS = {
    "w_i_oz": "initial weight W_I",
    "cda_in2": "drag form factor C_DA",
    "beta_t": "thrusting β",
    "s_b_ft": "burnout altitude S_B",
    "v_b_fps": "burnout velocity V_B",
    "beta_c": "coasting β",
    "s_c_ft": "coasting altitude S_C",
    "apogee_ft": "apogee",
    "t_c_s": "coasting time t_c",
}


#: Keys the [openrocket] table may hold, with their meaning: where the results come from
#: (text) and what OpenRocket's stored simulation gave (numbers, in the report's units).
OPENROCKET_KEYS = {
    "file": "the OpenRocket design file",
    "configuration": "its motor configuration",
    "configuration_id": "the configuration's id in the file",
    "simulation": "the stored simulation the results come from",
    "max_altitude_ft": "max altitude [ft]",
    "time_to_apogee_s": "time to apogee, from ignition [s]",
    "optimum_delay_s": "optimum delay, top-stage burnout to apogee [s]",
    "rod_velocity_fps": "launch-rod velocity [ft/s]",
    "max_velocity_fps": "max velocity [ft/s]",
    "max_mach": "max Mach number [unitless]",
    "optimum_altitude_ft": "apogee without an early deployment [ft]",
    "wind_average_fps": "the simulation's average wind [ft/s]",
    "rod_length_ft": "the simulation's launch rod [ft]",
    "launch_altitude_ft": "the simulation's launch-site altitude [ft]",
}
#: The [openrocket] keys that hold text; the others hold numbers.
OPENROCKET_TEXT_KEYS = ("file", "configuration", "configuration_id", "simulation")


def sample_problem() -> Worksheet:
    """The report's sample problem: 0.43 oz rocket, BT-20, C_D 0.75, A8-3 (the report's data)."""
    return Worksheet(
        title="Sample problem",
        motor_data="report",
        body_tube="BT-20",
        empty_weight_oz=0.43,
        cd=0.75,
        cda_in2=0.33,
        stages=[Stage(motor="A8-3", count=1)],
        report={"s_b_ft": 61, "v_b_fps": 295, "s_c_ft": 510, "apogee_ft": 571, "t_c_s": 4.9,
                "beta_t": 2.86, "beta_c": 2.70, "cda_in2": 0.33},
    )
