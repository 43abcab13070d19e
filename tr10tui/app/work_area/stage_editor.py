"""One stage's inputs: its motor, the motors in the cluster, a booster's airframe, and the
catalogue figures the user may type over (the overrides)."""

from collections.abc import Callable

from textual.containers import Vertical
from textual.widgets import Static

from tr10tui.app.work_area.field import Field, FieldInput, number_field, unit_label
from tr10tui.app.work_area.pickers import MotorChoice, stage_select_value
from tr10tui.app.work_area.press import PressLine
from tr10tui.worksheet import display_units as units
from tr10tui.worksheet import fields
from tr10tui.worksheet.model import Stage
from tr10tui.worksheet.solution import MotorData
from tr10tui.worksheet.stage_motor import data_set_motor

#: Each override of :data:`~tr10tui.worksheet.fields.OVERRIDES` (attribute, unit) on the
#: screen: its label, the catalogue motor's attribute, and its entry's id suffix.
OVERRIDE_FIELDS = {
    "motor_weight_oz": ("Motor weight (loaded)", "weight_oz", "motor-weight"),
    "propellant_oz": ("Propellant weight W_p", "propellant_oz", "propellant"),
    "thrust_oz": ("Average thrust T", "thrust_oz", "thrust"),
    "burn_s": ("Burn time t_b", "burn_s", "burn"),
}


def motor_hint(stage: Stage, motor: MotorData | None) -> str:
    """The motor picker's hint: the file the curve comes from, or the delays made of
    ``motor`` (the stage's, in the worksheet's data set)."""
    if stage.motor_file:
        return f"from the motor file {stage.motor_file}"
    if motor is None:
        return ""
    made = ", ".join(str(d) for d in motor.delays)
    old = " · no longer made" if motor.discontinued else ""
    return f"delays {made} s{old}" if made else f"no delays listed{old}"


def catalogue_value(motor: MotorData | None, attr: str):
    """The data set's figure for override ``attr`` of a stage flying ``motor`` (None: no
    motor, or a motor file)."""
    return None if motor is None else getattr(motor, OVERRIDE_FIELDS[attr][1])


def override_hint(stage: Stage, motor: MotorData | None, attr: str, unit: str, system: str) -> str:
    catalogue = catalogue_value(motor, attr)
    if getattr(stage, attr) is None:
        return "catalogue" if catalogue is not None else ""
    if catalogue is None:
        return "typed"
    shown = units.input_text(catalogue, unit, system)
    return f"typed (catalogue {shown} {units.unit_label(unit, system)})"


def _has_airframe(k: int, n: int, stage: Stage) -> bool:
    """A booster's airframe drops with it; a single stage shows one only when it has one."""
    return k < n or stage.airframe_oz is not None


def _placeholder(motor: MotorData | None, attr: str, unit: str, system: str) -> str:
    catalogue = catalogue_value(motor, attr)
    return "" if catalogue is None else units.input_text(catalogue, unit, system)


class StageEditor(Vertical):
    """Stage k of n's inputs: motor, motors in the cluster, dropped airframe, catalogue overrides.

    The fields are made when the editor is, so the screen can fill them in before
    they are mounted (:attr:`fields`).  ``data_set`` tells the worksheet's motor data set
    ("current" or "report") when asked: the catalogue figures shown are that data set's.
    """

    def __init__(self, k: int, n: int, stage: Stage, system: str, data_set: Callable[[], str]):
        super().__init__(id=f"stage-{k}", classes="stage-editor -first" if k == 1 else "stage-editor")
        self.k = k
        self.n = n
        self.stage = stage
        self._data_set = data_set
        motor = self.data_set_motor()
        self.motor = Field("Motor" if n == 1 else f"Stage {k} motor",
                           MotorChoice(k, stage_select_value(stage), id=f"stage-{k}-motor"),
                           path=fields.stage_path(k, "motor"), hint=motor_hint(stage, motor))
        #: The number fields by attribute ("count", "airframe_oz", the overrides).
        self.numbers: dict[str, Field] = {
            "count": self._number("count", "Motors in the cluster", "", "count", system)}
        self._airframe = _has_airframe(k, n, stage)
        if self._airframe:
            self.numbers["airframe_oz"] = self._number(
                "airframe_oz", "Booster airframe", "oz", "airframe", system, placeholder="0",
                hint="drops with the stage")
        #: The override fields by attribute ("thrust_oz": the average thrust's).
        self.overrides: dict[str, Field] = {}
        for attr, unit in fields.OVERRIDES:
            label, _, suffix = OVERRIDE_FIELDS[attr]
            self.overrides[attr] = self.numbers[attr] = self._number(
                attr, label, unit, suffix, system, placeholder=_placeholder(motor, attr, unit, system),
                hint=override_hint(stage, motor, attr, unit, system))
        self.fields: list[Field] = [self.motor, *self.numbers.values()]

    def data_set_motor(self) -> MotorData | None:
        """The stage's motor in the worksheet's data set, before any figure typed over it."""
        return data_set_motor(self.stage, self.k, self.n, self._data_set())

    def _number(self, attr, label, unit, suffix, system, **kwargs) -> Field:
        return number_field(label, fields.stage_path(self.k, attr), getattr(self.stage, attr), unit,
                            f"stage-{self.k}-{suffix}", system, **kwargs)

    def compose(self):
        k, n = self.k, self.n
        if n > 1:
            role = ("fires first" if k == 1 else f"lights when stage {k - 1} burns out")
            if k == n:
                role += "; the top stage: its delay ejects the parachute"
            yield Static(f"Stage {k} — {role}", classes="stage-heading")
        yield from self.fields
        if n > 1:
            yield PressLine(f"Remove stage {k}", id=f"remove-stage-{k}", classes="remove-stage")

    def fits(self, k: int, n: int, stage: Stage) -> bool:
        """True when this editor has the fields stage k of n needs, so it can show ``stage``."""
        return (self.k, self.n) == (k, n) and self._airframe == _has_airframe(k, n, stage)

    def show_stage(self, stage: Stage, system: str) -> None:
        """Show ``stage`` (another worksheet's, see :meth:`fits`) in place of the one shown."""
        self.stage = stage
        self.motor.control.show_motor(stage_select_value(stage))
        for attr, f in self.numbers.items():
            f.control.show_text(units.input_text(getattr(stage, attr), f.control.unit, system))
        self.refill(system)

    def refill(self, system: str) -> None:
        """Show the stage's motor figures again (after a motor change or a units switch)."""
        st, motor = self.stage, self.data_set_motor()
        for f in self.fields:
            if isinstance(f.control, FieldInput):
                f.set_unit(unit_label(f.control.unit, system))
        self.motor.set_hint(motor_hint(st, motor))
        for attr, unit in fields.OVERRIDES:
            entry = self.overrides[attr].control
            entry.placeholder = _placeholder(motor, attr, unit, system)
            entry.show_text(units.input_text(getattr(st, attr), unit, system))
        self.show_override_hints(system, motor)

    def show_override_hints(self, system: str, motor: MotorData | None = None) -> None:
        motor = motor if motor is not None else self.data_set_motor()
        for attr, unit in fields.OVERRIDES:
            self.overrides[attr].set_hint(override_hint(self.stage, motor, attr, unit, system))
