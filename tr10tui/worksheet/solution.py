"""What :func:`tr10tui.worksheet.solve` returns: numbers for programs beside words for people.

* :class:`CheckedInputs`: the worksheet's inputs after the checks, as typed
  numbers (a field is None when its input is missing or bad; a problem says why);
* :class:`Results` and :class:`StageResult`: the flight's numbers;
* :class:`Step` and :class:`Quantity`: the eight steps of the report's work area
  in words, with each result's precision;
* :class:`Problem` (with its :class:`InputGroup`), :class:`Verdict` (with its
  :class:`VerdictKind`), :class:`SolutionWarning` and :class:`FlierCheck` (the
  flier's checks, :mod:`tr10tui.worksheet.flier_checks`) and :class:`Solution`,
  which holds them all.

Studies, profiles, figures and the command line read numbers from
``Solution.inputs``, ``.stages`` and ``.results``, never from a step's text.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import field, fields
from enum import StrEnum

from tr10tui.records import record
from tr10tui.units import N_PER_OZF
from tr10tui.worksheet import format as fmt
from tr10tui.worksheet.deferred import DeferredWords
from tr10tui.worksheet.limits import STANDARD_ALTITUDE_FT, STANDARD_TEMPERATURE_F
from tr10tui.worksheet.model import Worksheet
from tr10tui.worksheet.verdict import Verdict, VerdictKind

__all__ = [
    "CheckedInputs",
    "CheckedStage",
    "FlierCheck",
    "InputGroup",
    "MotorData",
    "Problem",
    "Quantity",
    "Results",
    "Solution",
    "SolutionWarning",
    "StageResult",
    "Step",
    "Verdict",
    "VerdictKind",
]


class InputGroup(StrEnum):
    """The groups of inputs a problem belongs to and a step depends on.

    Declared in the order a blocked step looks for its reason.  The values are
    the strings the solution always used (``Problem.group == "motor"`` holds).
    """

    WEIGHTS = "weights"  #: empty weight, motor and propellant weights, counts, airframes
    MOTOR = "motor"  #: which motor (catalogue or file), the number of stages
    DRAG = "drag"  #: body tube, diameter, C_D, C_DA
    SITE = "site"  #: launch-site altitude and temperature
    THRUST = "thrust"  #: thrust and burn time, and whether the stack can fly
    DELAY = "delay"  #: the ejection delay
    LAUNCH = "launch"  #: the launch rod (the flier's checks only: no step depends on it)


@record(frozen=True)
class Problem:
    """A bad input: the field's TOML path, a sentence for a person, what it blocks."""

    field: str
    message: str
    group: InputGroup


@record
class Quantity:
    """One result of a step, with the report's precision and its own reading."""

    key: str
    label: str
    value: float
    unit: str
    decimals: int
    #: Relative tolerance a student's answer may have (practice mode): the
    #: report's chart-reading precision for chart steps, arithmetic slack otherwise.
    tolerance: float = 0.02
    report: float | None = None

    @property
    def text(self) -> str:
        return fmt.quantity(self.value, self.unit, self.decimals)

    def report_text(self) -> str | None:
        return None if self.report is None else fmt.quantity(self.report, self.unit, self.decimals)

    def accepts(self, answer: float) -> bool:
        """True when ``answer`` is within the step's tolerance of the model's value."""
        if not math.isfinite(answer):
            return False
        slack = max(abs(self.value) * self.tolerance, 0.5 * 10.0 ** (-self.decimals))
        return abs(answer - self.value) <= slack


@record
class Step:
    """One numbered step of the work area.

    ``blocked`` is the reason the step cannot be worked out (None when it is
    worked out): the solver alone decides it, by one rule (a step is blocked
    exactly when an input group it ``depends`` on has a problem; see
    :func:`tr10tui.worksheet.steps.blocking_problem`).  A blocked step has no
    lines, results or verdict.
    """

    number: str
    name: str
    formula: str = ""
    lines: list[str] = field(default_factory=list)
    results: list[Quantity] = field(default_factory=list)
    figure: str | None = None
    notes: list[str] = field(default_factory=list)
    blocked: str | None = None
    verdict: Verdict | None = None
    #: The groups of inputs this step depends on.
    depends: tuple[InputGroup, ...] = ()

    @property
    def is_blocked(self) -> bool:
        """True when the step cannot be worked out (``blocked`` holds why)."""
        return self.blocked is not None

    def result(self, key: str) -> Quantity | None:
        return next((q for q in self.results if q.key == key), None)


#: The data sets a stage's motor numbers come from (:attr:`MotorData.data_set`).
DATA_SET_WORDS = {
    "current": "today's motor (the bundled motor library)",
    "report": "the report's figures (TR-10's 1970s motors)",
    "file": "the worksheet's motor file",
}


@record(frozen=True)
class MotorData:
    """A stage's motor after its data set (or a .eng file) and the overrides."""

    designation: str  #: "A8-3"; a motor file's name when no delay is known
    code: str  #: without the delay: "A8"
    #: The ejection delay flown [s]; NaN when there is none (plugged), none is chosen
    #: (``delay_open``) or it is bad.
    delay_s: float
    delays: tuple  #: every delay the motor is made with [s]
    weight_oz: float  #: loaded motor weight [oz]
    propellant_oz: float  #: propellant weight W_p [oz]
    thrust_oz: float  #: average thrust T [oz]
    burn_s: float  #: burn time t_b [s]
    figures: tuple  #: the report's charts of the motor ("5A", "5B")
    discontinued: bool
    charts_as: str  #: the motor whose charts the report reads ("D12" for the D13)
    source: str  #: "catalogue", the library file ("Estes_C6_1.eng") or the motor file as written
    #: A .eng file's "P": no ejection charge (delay_s is NaN on a top stage without a delay).
    plugged: bool = False
    #: Sentences for step 1 (a motor file's figures, how its delay was chosen).
    notes: tuple = ()
    #: Where the numbers come from: "current" (the bundled library), "report" (TR-10's
    #: figures, catalog/motors.toml) or "file" (the stage's motor_file).
    data_set: str = "report"
    #: The file the numbers were read from: the library's file name, the motor file as the
    #: worksheet names it, or "motors.toml" for the report's figures.
    source_file: str = "motors.toml"
    maker: str = "Estes"  #: the maker (canonical for the library; as written in a motor file)
    diameter_mm: float | None = None  #: motor diameter [mm]; None where no source gives it
    #: The motor is made with several delays and the worksheet chose none: the flight does
    #: not need one, and step 8 names the one to fly.
    delay_open: bool = False
    #: Where :func:`tr10tui.worksheet.stage_motor.stage_curve` finds the measured curve:
    #: ("library", file name) or ("file", path, header line); None for the report's figures.
    curve_ref: tuple | None = field(default=None, compare=False, repr=False)

    @property
    def total_impulse_ns(self) -> float:
        """T·t_b of one motor [N·s] (the overrides included)."""
        return self.thrust_oz * self.burn_s * N_PER_OZF

    @property
    def data_words(self) -> str:
        """Step 1's line on where the numbers come from (data set and file)."""
        if self.data_set == "report":
            charts = "/".join(self.figures)
            shown = f"figures {charts}" if charts else "figures"
            return f"Data: report (TR-10's {shown}, {self.source_file})"
        if self.data_set == "current":
            return f"Data: current ({self.maker}, motor library file {self.source_file})"
        return f"Data: motor file {self.source_file}"


@record(frozen=True)
class CheckedStage:
    """One stage's checked inputs (None where the input is missing or bad)."""

    motor: MotorData | None
    count: int | None  #: N motors in the cluster
    airframe_oz: float  #: a lower stage's booster airframe [oz]; 0 when none


@record(frozen=True)
class CheckedInputs:
    """The worksheet's inputs as checked numbers (None: missing or bad, with a problem)."""

    empty_weight_oz: float | None  #: the rocket without motors (top stage) [oz]
    diameter_in: float | None  #: body diameter [in], typed or the tube's
    tube: object | None  #: the :class:`~tr10tui.catalog.BodyTube`, when one is named
    cd: float | None  #: drag coefficient C_D [unitless]
    typed_cda_in2: float | None  #: C_DA as typed [in²]
    cda_in2: float | None  #: C_DA the flight uses: typed, or C_D·πd²/4 [in²]
    site_altitude_ft: float | None  #: launch-site altitude [ft] (0 when left blank)
    site_temperature_f: float | None  #: launch temperature [°F] (59 when left blank)
    sigma: float | None  #: density ratio K = ρ/ρ0 at the site [unitless]
    stages: tuple[CheckedStage, ...]  #: first stage first
    #: The motor data set the designations were read from: "current" or "report".
    motor_data: str = "current"
    #: Launch-rod length [ft] (3 when left blank); None when the input is bad.
    rod_length_ft: float | None = None

    @property
    def standard_site(self) -> bool:
        """Sea level and 59 °F: the report's standard conditions (K = 1 is not shown)."""
        return (self.site_altitude_ft == STANDARD_ALTITUDE_FT
                and self.site_temperature_f == STANDARD_TEMPERATURE_F)


@record(frozen=True)
class StageResult:
    """What (C1)/(C2) (or A1/A2 for the first stage) gave for one stage."""

    number: int
    motor: str
    count: int
    motor_weight_oz: float
    propellant_oz: float
    thrust_oz: float
    burn_s: float
    ignition_weight_oz: float
    w_i_oz: float
    beta_t: float
    a: float
    ignition_velocity_fps: float
    altitude_gain_ft: float
    burnout_velocity_fps: float
    #: The data set of the stage's motor: "current", "report" or "file".
    motor_data: str = "report"
    #: The file its numbers were read from (see :attr:`MotorData.source_file`).
    motor_source: str = ""
    maker: str = ""
    total_impulse_ns: float = 0.0  #: of one motor [N·s]

    def to_json(self) -> dict:
        out = {"stage": self.number}
        out.update((f.name, getattr(self, f.name)) for f in fields(self)[1:])
        return out


@record(frozen=True)
class Results(Mapping):
    """The flight's numbers (steps 4–8).  Also a read-only mapping by field name,
    ``results["apogee_ft"]``, in this order (the ``solve --json`` keys)."""

    burnout_altitude_ft: float  #: S_B, the gains of every stage [ft]
    burnout_velocity_fps: float  #: V_B of the top stage [ft/s]
    beta_c: float  #: coasting β of the top stage [oz/in²]
    coast_altitude_ft: float  #: S_C (B1) [ft]
    coast_time_s: float  #: t_c (B2) [s]
    apogee_ft: float  #: S_B + S_C [ft]
    #: The top motor's delay [s]; None for a plugged motor (no ejection charge).
    delay_s: float | None
    #: When to deploy by other means (a plugged motor: t_c) [s]; else None.
    deploy_at_s: float | None
    recommended_delay_s: float | None
    recommended_motor: str | None
    ejection_altitude_ft: float
    ejection_velocity_fps: float
    #: False when the worksheet chose no delay: ``delay_s`` is then the one step 8 names.
    delay_chosen: bool = True

    def __getitem__(self, key: str):
        if key not in _RESULT_KEYS:
            raise KeyError(key)
        return getattr(self, key)

    def __iter__(self):
        return iter(_RESULT_KEYS)

    def __len__(self) -> int:
        return len(_RESULT_KEYS)


_RESULT_KEYS = tuple(f.name for f in fields(Results))


class SolutionWarning(str):
    """One warning of a solution: its words (the string itself) and its ``kind``.

    A ``str``, so that it reads as the sentence it always was; ``kind`` says which
    check it comes from ("cda-far", "booster-delay", or a
    :class:`FlierCheck` kind such as "rod-speed").
    """

    kind: str

    def __new__(cls, kind: str, message: str):
        obj = super().__new__(cls, message)
        obj.kind = kind
        return obj

    def __getnewargs__(self):
        return (self.kind, str(self))

    @property
    def message(self) -> str:
        return str(self)

    def to_json(self) -> dict:
        return {"kind": self.kind, "message": str(self)}


@record(frozen=True)
class FlierCheck:
    """One of the flier's checks (:mod:`tr10tui.worksheet.flier_checks`).

    ``passed`` is True or False, or None when the check could not be made (a body
    tube whose inside diameter is not known); a failed check is also a warning.
    """

    kind: str  #: "fit", "thrust-to-weight", "rod-speed", "v2-drag", "nar-...", "delay"
    passed: bool | None
    #: The check in words (written when first read: :class:`DeferredWords`).
    message: str = DeferredWords()
    value: float | None = None  #: the checked number, in the unit the message gives
    limit: float | None = None

    def to_json(self) -> dict:
        return {"kind": self.kind, "passed": self.passed, "message": self.message,
                "value": self.value, "limit": self.limit}


def _write(state: dict, until: str | None = None):
    """Write the deferred steps into ``state["_steps"]``: all, or up to step ``until``
    (that step returned).  A writer that fails fails every later read the same way,
    rather than leaving a short list of steps that reads as complete."""
    writer = state["_writer"]
    if writer is None:
        return None
    if isinstance(writer, BaseException):
        raise writer
    try:
        for step in writer:
            state["_steps"].append(step)
            if step.number == until:
                return step
    except Exception as err:
        state["_writer"] = err
        raise
    state["_writer"] = None
    return None


class _StepsSlot:
    """:attr:`Solution.steps`: the list of steps, written out when first read.

    :func:`tr10tui.worksheet.solve` hands the solution an iterator of its steps
    (:meth:`Solution.defer_steps`) instead of writing them: the numbers, verdict,
    warnings and checks never read a step's words, and most solves (a keystroke's
    summary, a sweep, ``--json``) show none.  Reading ``steps`` writes the rest of
    them; :meth:`Solution.step` only as far as the step asked for (the steps are
    written in order: a symbol is defined where it first appears).
    """

    def __get__(self, sol, owner=None):
        if sol is None:  # the class's: no default (dataclasses read this as a required field)
            raise AttributeError("steps")
        _write(sol.__dict__)
        return sol.__dict__["_steps"]

    def __set__(self, sol, steps) -> None:
        sol.__dict__["_steps"] = steps
        sol.__dict__["_writer"] = None


@record
class Solution:
    """A filled-in worksheet: its problems, the eight steps, and the numbers."""

    worksheet: Worksheet
    problems: list[Problem]
    #: The steps in order (written out when first read: see :class:`_StepsSlot`).
    steps: list[Step] = _StepsSlot()
    #: Warnings: each a :class:`SolutionWarning` (a sentence with a ``kind``); they never
    #: block the answer.
    warnings: list[str] = field(default_factory=list)
    sigma: float | None = None
    stages: list[StageResult] = field(default_factory=list)
    results: Results | None = None
    verdict: Verdict | None = None
    #: The checked inputs (every field None where its input is bad).
    inputs: CheckedInputs | None = None
    #: Every flier's check made, passed or not (the failed ones are also warnings).
    checks: list[FlierCheck] = field(default_factory=list)
    #: The worksheet's motor data set, "current" or "report".
    motor_data: str = "current"

    @property
    def ok(self) -> bool:
        return not self.problems

    def step(self, number: str) -> Step:
        """Step ``number`` ("1" … "8", "4.2"), written out with the steps before it only."""
        state = self.__dict__
        found = next((s for s in state["_steps"] if s.number == number), None)
        if found is None:
            found = _write(state, until=number)
        return found if found is not None else next(s for s in state["_steps"]
                                                    if s.number == number)

    def defer_steps(self, writer) -> None:
        """Let ``writer`` (an iterator of the steps, in order) write the steps when read."""
        self.__dict__["_steps"] = []
        self.__dict__["_writer"] = iter(writer)

    def __getstate__(self) -> dict:
        """Copies and pickles hold the steps themselves (an iterator is neither)."""
        self.steps  # noqa: B018  (writes them out)
        return dict(self.__dict__)

    def problem_for(self, field_path: str) -> Problem | None:
        return next((p for p in self.problems if p.field == field_path), None)

    def first_problem(self) -> str:
        return self.problems[0].message if self.problems else ""

    def to_json(self) -> dict:
        """The results as plain data (the ``solve --json`` contract)."""
        if not self.ok:
            return {"title": self.worksheet.title, "problems": [
                {"field": p.field, "message": p.message} for p in self.problems]}
        # "K", the report's name for the density factor; "sigma" kept as an alias for
        # one version (docs/model.md §4.1).
        out = {"title": self.worksheet.title, "K": self.sigma, "sigma": self.sigma}
        out["stages"] = [s.to_json() for s in self.stages]
        out.update(self.results)
        out["verdict"] = str(self.verdict.kind)
        out["verdict_text"] = self.verdict.message
        out["warnings"] = [_warning_json(w) for w in self.warnings]
        out["motor_data"] = self.motor_data
        out["checks"] = [c.to_json() for c in self.checks]
        return out


def _warning_json(warning) -> dict:
    if isinstance(warning, SolutionWarning):
        return warning.to_json()
    return {"kind": "note", "message": str(warning)}
