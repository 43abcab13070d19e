"""The work area's two pickers: the body tube (a list), and a stage's motor (a table).

A motor field's value is a designation ("A8-3", "C6"), ``"maker:<maker>::<designation>"``
for a motor of another maker than Estes (the stage's ``manufacturer``), or for a motor
of the user's motor folder ``"file:<path>::<designation>"`` (:func:`pick_value`,
:func:`parse_value`).  The field (:class:`MotorChoice`) opens the motor picker
(:mod:`.motor_picker`) on Enter or a click, which lists the worksheet's motor data
set; :func:`set_stage_motor` puts a pick in the worksheet.
"""

from functools import cache
from pathlib import Path
from typing import NamedTuple

from tr10tui.app.work_area.choice import Choice
from tr10tui.catalog import all_motors, all_tubes, designation, get_tube, resolve_designation
from tr10tui.errors import Tr10Error
from tr10tui.worksheet import fields
from tr10tui.worksheet.model import Stage

#: A picker value that names a motor in a .eng file: "file:<path>::<designation>".
FILE_PREFIX = "file:"
#: A picker value that names a motor's maker: "maker:<maker>::<designation>".
MAKER_PREFIX = "maker:"


def catalogue_tube(name: str | None):
    """The catalogue tube ``name`` names, or None."""
    if not name:
        return None
    try:
        return get_tube(str(name))
    except (Tr10Error, ValueError):
        return None


def catalogue_motor(text: str | None):
    """The catalogue motor a designation names, or None."""
    if not text:
        return None
    try:
        return resolve_designation(str(text))[0]
    except (Tr10Error, ValueError):
        return None


def tube_label(name: str) -> str:
    """A tube's name, marked when the catalogue lacks it."""
    return name if name in _tube_names() else f"{name} (not in the catalogue)"


@cache
def _tube_names() -> frozenset[str]:
    return frozenset(t.name for t in all_tubes())


def tube_options(current: str | None = None) -> list[tuple[str, str]]:
    """The catalogue's tubes, and ``current`` marked when the catalogue lacks it."""
    options = [(t.name, t.name) for t in all_tubes()]
    if current and current not in _tube_names():
        options.append((tube_label(current), current))
    return options


#: What the tube field shows, and the tube list offers, for no tube: the diameter is typed.
TYPED_DIAMETER = "(typed diameter)"


class TubeChoice(Choice):
    """The body tube: one of the catalogue's, or none ("I type the diameter"); Enter, space,
    ↓ or a click opens the list of tubes (:class:`~.tube_list.TubeListScreen`)."""

    PROMPT = TYPED_DIAMETER

    def __init__(self, value: str | None, **kwargs):
        super().__init__(value, **kwargs)
        self.path = "rocket.body_tube"

    def label(self, value: str) -> str:
        return tube_label(value)

    def show_tube(self, name: str | None) -> None:
        """Show tube ``name`` (None: a typed diameter) without it counting as a pick."""
        self.show_value(name)

    def action_choose(self) -> None:
        from tr10tui.app.work_area.tube_list import TubeListScreen
        from tr10tui.worksheet import display_units as units

        system = self.app.unit_system
        unit = units.unit_label("in", system)
        by_name = {t.name: t for t in all_tubes()}
        shown = [(f"{label:<8} {units.input_text(by_name[v].diameter_in, 'in', system)} {unit}"
                  if v in by_name else label, v) for label, v in tube_options(self.value)]
        self.app.push_screen(TubeListScreen(shown, self.value), callback=self._picked)

    def _picked(self, answer) -> None:
        if answer is not None:  # (value,): a tube, or (None,) for the typed diameter
            self.value = answer[0]
        self.focus()


def file_value(path: str, motor: str) -> str:
    return f"{FILE_PREFIX}{path}::{motor}"


def pick_value(motor: str, *, maker: str | None = None, path: str | None = None) -> str:
    """A motor field's value: the designation, with its maker (not Estes) or its file."""
    if path is not None:
        return file_value(path, motor)
    if maker and not _is_estes(maker):
        return f"{MAKER_PREFIX}{maker}::{motor}"
    return motor


def _is_estes(maker: str) -> bool:
    from tr10tui.catalog.makers import canonical_maker  # no library index

    try:
        return canonical_maker(maker) == "Estes"
    except Tr10Error:
        return False


def parse_file_value(value: str | None) -> tuple[str, str | None] | None:
    """(path, designation) of a motor-file picker value, or None for a catalogue one."""
    if not value or not value.startswith(FILE_PREFIX):
        return None
    path, _, motor = value[len(FILE_PREFIX):].rpartition("::")
    return path, motor or None


def parse_value(value: str | None) -> tuple[str | None, str | None, str | None]:
    """(designation, maker, motor file) of a motor field's value (None where there is none)."""
    picked = parse_file_value(value)
    if picked is not None:
        return picked[1], None, picked[0]
    if value and value.startswith(MAKER_PREFIX):
        maker, _, motor = value[len(MAKER_PREFIX):].partition("::")
        return motor or None, maker or None, None
    return value or None, None, None


def stage_select_value(stage: Stage) -> str | None:
    """What a stage's motor field shows: its designation (and maker), or its motor file."""
    if stage.motor_file:
        return file_value(stage.motor_file, stage.motor or "")
    if not stage.motor:
        return None
    maker = str(stage.manufacturer).strip() if stage.manufacturer else None
    return pick_value(stage.motor, maker=maker)


@cache
def _catalogue_designations() -> tuple[tuple[str, str], ...]:
    out = []
    for motor in all_motors():
        for delay in motor.delays:
            name = designation(motor, delay)
            old = motor.discontinued or delay in motor.discontinued_delays
            out.append((f"{name} (not made)" if old else name, name))
    return tuple(out)


class UserMotors(NamedTuple):
    """The user's motor folder, scanned once (:func:`user_motors`)."""

    options: tuple[tuple[str, str], ...]  #: (label, field value) of each motor and delay
    problems: tuple[str, ...]  #: a file left out, in words
    motors: tuple = ()  #: (path, EngMotor) of each motor found


@cache
def user_motors() -> UserMotors:
    """The .eng motors of the user's motor folder, scanned once: (options, problems, motors)."""
    from tr10tui.catalog.user_folder import scan_user_motors

    found, problems = scan_user_motors()
    options = []
    for path, motor in found:
        head, sep, tail = motor.designation.rpartition("-")
        base = head if sep and tail.isdigit() else motor.designation
        for delay in motor.delays or (None,):
            name = base if delay is None else f"{base}-{delay}"
            options.append((f"{name} ({path.name})", file_value(str(path), name)))
    return UserMotors(tuple(options), tuple(problems), tuple(found))


def user_motors_scanned() -> bool:
    """True once :func:`user_motors` has scanned the folder (after the first frame: the
    scan reads its .eng files with numpy, which costs the start a third of its time)."""
    return user_motors.cache_info().currsize > 0


def _user_options() -> tuple[tuple[str, str], ...]:
    """(label, field value) of the user's motors, once the folder is scanned (else none)."""
    return user_motors().options if user_motors_scanned() else ()


@cache
def _labels(user_options: tuple[tuple[str, str], ...]) -> dict[str, str]:
    """Each motor's label by its field value: the catalogue's, and ``user_options``."""
    return {value: label for label, value in _catalogue_designations() + user_options}


def motor_label(value: str | None) -> str | None:
    """What a motor field shows for ``value``: its label in the list ("A8-5 (not made)", "C6-5
    (Estes_C6_1.eng)"), or for a motor the list lacks its designation and maker or file."""
    if not value:
        return None
    label = _labels(_user_options()).get(value)
    if label is not None:
        return label
    motor, maker, path = parse_value(value)
    return (f"{motor or 'motor'} ({Path(path).name})" if path
            else f"{motor} ({maker})" if maker else value)


class MotorChoice(Choice):
    """A stage's motor: shows the motor, and opens the motor picker (Enter, space, ↓, a click).

    The picker (:mod:`.motor_picker`) makes its list when it opens (the library's index is
    read then).  The value is the field's (:func:`pick_value`), or None for no motor.
    """

    PROMPT = "choose a motor"

    def __init__(self, k: int, value: str | None, **kwargs):
        super().__init__(value, classes="motor-select", **kwargs)
        self.stage = k
        self.path = fields.stage_path(k, "motor")
        #: The picker's last answer, read by :func:`set_stage_motor` (None: set directly).
        self.picked = None

    def label(self, value: str) -> str:
        return motor_label(value) or value

    def show_motor(self, value: str | None) -> None:
        """Show ``value`` (None: no motor) without it counting as a pick."""
        self.show_value(value)

    def action_choose(self) -> None:
        self.open_picker()

    def open_picker(self) -> None:
        """Open the motor picker over the work area for this stage."""
        from tr10tui.app.work_area.motor_picker import MotorPickerScreen
        from tr10tui.worksheet.limits import DEFAULT_MOTOR_DATA

        ws = self.app.worksheet
        n = len(ws.stages)
        title = "Motor" if n == 1 else f"Stage {self.stage} motor"
        self.app.push_screen(
            MotorPickerScreen(title, ws.motor_data or DEFAULT_MOTOR_DATA, parse_value(self.value),
                              user_motors().motors, booster=self.stage < n,
                              system=self.app.unit_system),
            callback=self._picked)

    def _picked(self, pick) -> None:
        if pick is None:
            return
        self.picked = pick
        if pick.value == self.value:  # the same motor, perhaps from the other data set
            self.post_message(self.Changed(self, self.value))
        else:
            self.value = pick.value
        self.focus()


#: What :func:`set_stage_motor` changed: nothing, the stage, or every stage (the data set).
NOTHING, STAGE, EVERY_STAGE = 0, 1, 2


def set_stage_motor(ws, k: int, value: str | None, pick=None) -> int:
    """Put motor field ``value`` (and the picker's ``pick``) in stage ``k`` of ``ws``.

    A designation sets the stage's ``motor`` and ``manufacturer`` (None for Estes); a
    motor file, its ``motor_file`` and ``motor``.  Another motor (another code or maker)
    clears the stage's typed figures (its overrides): the new motor's replace them; a
    pick clears ``delay_s``, as the designation names the delay.  A pick from the other
    data set sets the worksheet's ``motor_data``.

    Returns
    -------
    int
        :data:`NOTHING`, :data:`STAGE` or :data:`EVERY_STAGE` (the data set changed).
    """
    from tr10tui.catalog.designations import code_of
    from tr10tui.worksheet.limits import DEFAULT_MOTOR_DATA

    st = ws.stages[k - 1]
    data_set = getattr(pick, "data_set", None)
    switch = data_set is not None and data_set != (ws.motor_data or DEFAULT_MOTOR_DATA)
    if value == stage_select_value(st) and not switch:
        return NOTHING
    if switch:
        ws.motor_data = data_set
    motor, maker, path = parse_value(value)
    old = (code_of(st.motor) if st.motor else None, st.manufacturer or None, st.motor_file)
    if path is not None:
        # A motor from the user's .eng folder: the file's curve replaces the catalogue.
        st.motor_file, st.motor, st.manufacturer = path, motor, None
        st.delay_s = None
    else:
        st.motor, st.manufacturer = motor, maker
        if st.motor_file and motor is not None:
            # A designation picked for a stage that read a motor file: the data set's motor.
            st.motor_file, st.delay_s = None, None
        if pick is not None:
            st.delay_s = None
    if old != (code_of(motor) if motor else None, st.manufacturer, st.motor_file) \
            or path is not None:
        # Another motor: its figures replace the old motor's overrides.
        for attr, _ in fields.OVERRIDES:
            setattr(st, attr, None)
    return EVERY_STAGE if switch else STAGE


def booster_for(top: str | None) -> str:
    """A booster (-0) motor for a new first stage: the same motor's if it has one."""
    motor = catalogue_motor(top)
    if motor is not None and 0 in motor.delays:
        return designation(motor, 0)
    for m in all_motors():
        if 0 in m.delays and not m.discontinued and m.code.startswith("C"):
            return designation(m, 0)
    return "C6-0"
