"""An OpenRocket design's motor configurations as tr10tui worksheets.

:func:`design_to_worksheets` makes, per motor configuration, a worksheet in the
TOML layout of the project README ("Worksheet files") plus notes that say where
every number came from.  The units are the report's (oz, in, ft, ft/s, °F),
converted with :mod:`tr10tui.units`.

Where the numbers come from
---------------------------
* ``diameter_in``: the largest outer diameter of the flown stages' body tubes
  (automatic radii resolved as :mod:`.radii` describes).
* ``empty_weight_oz`` and the lower stages' ``airframe_oz``: from a stored
  simulation of the configuration when there is one (Mass − Motor mass between
  stage separations), otherwise from the masses the file gives; tr10tui does
  not compute part masses from shapes and materials (:mod:`.weights`).
* ``cd``: the simulation's ``Drag coefficient`` averaged over the top stage's
  coast below Mach 0.3, weighted by dynamic pressure and rescaled to the body
  diameter (:mod:`.coast_cd`); without a simulation, the report's C_D = 0.75
  (TR-10, the sample problem, after G. H. Stine).
* the launch site (altitude, a temperature only when the simulation sets one
  with its "extended ISA" atmosphere, otherwise the ISA temperature at the
  site's altitude) and the rod length (:mod:`.site`); the stored results.

The stored results go into the worksheet's ``[openrocket]`` table (declared in
:mod:`tr10tui.worksheet.schema`, its keys in
:data:`tr10tui.worksheet.model.OPENROCKET_KEYS`): where they came from (``file``,
``configuration``, ``configuration_id``, ``simulation``) and the simulation's
numbers in the report's units (``max_altitude_ft``, ``time_to_apogee_s``,
``optimum_delay_s``, ``rod_velocity_fps``, ``max_velocity_fps``, ``max_mach``,
``optimum_altitude_ft``, ``wind_average_fps``, ``rod_length_ft``,
``launch_altitude_ft``), each only when the file stores it.  The simulation's
rod is also the worksheet's ``[site] rod_length_ft``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import field

from tr10tui import units
from tr10tui.errors import InputError, Tr10Error
from tr10tui.openrocket.coast_cd import coast_cd
from tr10tui.openrocket.design import (
    OrkConfiguration,
    OrkDesign,
    OrkMotor,
    OrkSimulation,
    OrkStage,
)
from tr10tui.openrocket.document import OrkFileError
from tr10tui.openrocket.site import site_table
from tr10tui.openrocket.weights import weights_from_parts, weights_from_simulation
from tr10tui.records import record

__all__ = [
    "REPORT_CD",
    "ImportedWorksheet",
    "MotorNamer",
    "default_motor_name",
    "design_to_worksheets",
]

#: The worksheet file's format name and version (``tr10tui.worksheet.io.FORMAT``/``VERSION``;
#: this room does not import the worksheet layer, a test checks they agree).
FORMAT = "tr10tui-worksheet"
VERSION = 1
#: The report's drag coefficient: TR-10's sample problem, after G. H. Stine.
REPORT_CD = 0.75

#: Turns a motor into the worksheet's ``motor`` text; ``top`` is True for the top stage.
#: It may raise :class:`tr10tui.errors.Tr10Error` or ValueError for a motor it cannot name.
MotorNamer = Callable[[OrkMotor, bool], str]

_KG_TO_OZ = units.OZ_PER_KG
_M_TO_FT = units.FT_PER_M
_M_TO_IN = 1000.0 * units.IN_PER_MM
_REQUIRED = ("Time", "Mass", "Motor mass")


def default_motor_name(motor: OrkMotor, top: bool) -> str:
    """The motor as tr10tui's catalogue writes it: designation, dash, delay ("A8-3").

    Parameters
    ----------
    motor : OrkMotor
        Maker, designation ("A8") and delay [s] (None when plugged).
    top : bool
        True for the top stage.

    Returns
    -------
    str
        ``"A8-3"``.  A plugged motor (no ejection charge) is written without a
        delay on the top stage (the worksheet then asks for one) and as a
        booster ("B6-0") on a lower stage, which TR-10 takes to light the
        stage above at its burnout.  The maker is not used: until the motor
        library resolves makers, the catalogue holds Estes's TR-10 motors only.
    """
    if motor.delay_s is None:
        return motor.designation if top else f"{motor.designation}-0"
    return f"{motor.designation}-{motor.delay_s:g}"


@record
class ImportedWorksheet:
    """One motor configuration as a worksheet, with notes and any reason it cannot be one."""

    #: Position of the configuration in the file (1-based).
    index: int
    config_id: str
    config_name: str
    #: The worksheet in the TOML layout, ``[openrocket]`` (the stored results) among its tables.
    data: dict
    notes: list[str] = field(default_factory=list)
    #: Why this configuration cannot be a worksheet (empty when it can).
    problems: list[str] = field(default_factory=list)
    #: The stored simulation the numbers came from (None: none stored).
    simulation: str | None = None

    @property
    def ok(self) -> bool:
        return not self.problems

    @property
    def openrocket(self) -> dict:
        """The stored results: max_altitude_ft, time_to_apogee_s, optimum_delay_s, ..."""
        return dict(self.data.get("openrocket", {}))

    def loadable(self) -> dict:
        """A copy of ``data`` (its tables copied too), which the worksheet loader reads whole."""
        return {k: (dict(v) if isinstance(v, dict) else [dict(s) for s in v] if k == "stage" else v)
                for k, v in self.data.items()}


# --------------------------------------------------------------------------- selection


def _shown(text: str, width: int = 40) -> str:
    return text if len(text) <= width else text[: width - 1] + "…"


def _choices(design: OrkDesign) -> str:
    return ", ".join(f"{k} {_shown(c.name)}" for k, c in enumerate(design.configurations, start=1))


def _select(design: OrkDesign, config) -> list[tuple[int, OrkConfiguration]]:
    configs = design.configurations
    numbered = list(enumerate(configs, start=1))
    if config is None:
        return numbered
    if isinstance(config, bool):
        raise InputError(f"{design.path}: a configuration is chosen by number or name", "config")
    if isinstance(config, str) and config.strip().isdigit():
        config = int(config.strip())
    if isinstance(config, int):
        if 1 <= config <= len(configs):
            return [numbered[config - 1]]
        raise InputError(f"{design.path}: there is no configuration {config}; the design has "
                         f"{len(configs)}: {_choices(design)}", "config")
    if not isinstance(config, str) or not config.strip():
        raise InputError(f"{design.path}: a configuration is chosen by number or name", "config")
    key = config.strip().casefold()
    exact = [(k, c) for k, c in numbered
             if key in (c.name.casefold(), c.name.strip("[]").casefold(), c.id.casefold())]
    if not exact and len(key) >= 4:
        exact = [(k, c) for k, c in numbered if c.id.casefold().startswith(key)]
    if len(exact) == 1:
        return exact
    what = "matches several configurations" if exact else "names no configuration"
    raise InputError(f"{design.path}: '{_shown(config.strip())}' {what}; give a number or a name: "
                     f"{_choices(design)}", "config")


# --------------------------------------------------------------------------- conversion


def design_to_worksheets(design: OrkDesign, config: int | str | None = None, *,
                         motor_name: MotorNamer = default_motor_name) -> list[ImportedWorksheet]:
    """Each motor configuration of ``design`` (or the chosen one) as a worksheet.

    Parameters
    ----------
    design : OrkDesign
        From :func:`tr10tui.openrocket.read_ork`.
    config : int, str or None
        None for every configuration; a number (1-based, file order), or a
        configuration's name (with or without its brackets) or id (or a
        unique id prefix of 4 characters or more).
    motor_name : callable
        ``motor_name(motor, top) -> str``: the worksheet's motor text for an
        :class:`~tr10tui.openrocket.design.OrkMotor` (maker, designation,
        delay); :func:`default_motor_name` by default.  An error it raises
        (:class:`~tr10tui.errors.Tr10Error`, ValueError) becomes a problem of
        that configuration.

    Returns
    -------
    list of ImportedWorksheet
        In file order.  One with problems cannot be a worksheet (its ``data``
        lacks what is missing); the others' ``data`` loads with
        :func:`tr10tui.worksheet.loads` (written as TOML), ``[openrocket]`` and all.

    Raises
    ------
    OrkFileError
        When the design has no motor configuration.
    tr10tui.errors.InputError
        When ``config`` names no configuration (the message lists them).
    """
    if not design.configurations:
        raise OrkFileError(f"{design.path}: the design has no motor configuration "
                           "(<motorconfiguration>): add one in OpenRocket's Motors & Configuration "
                           "tab and save again")
    return [_convert(design, k, cfg, motor_name) for k, cfg in _select(design, config)]


def _convert(design: OrkDesign, index: int, cfg: OrkConfiguration,
             motor_name: MotorNamer) -> ImportedWorksheet:
    notes = list(design.notes)
    problems: list[str] = []
    title = f"{design.name} {cfg.name}" if not cfg.named else f"{design.name}: {cfg.name}"
    data: dict = {"format": FORMAT, "version": VERSION, "title": title}
    out = ImportedWorksheet(index=index, config_id=cfg.id, config_name=cfg.name, data=data,
                            notes=notes, problems=problems)
    # Stages flown, bottom first (OpenRocket numbers them from the top).
    flown = [s for s in design.stages if cfg.is_active(s.number) and s.components]
    flown.sort(key=lambda s: s.number, reverse=True)
    if not flown:
        problems.append("no stage is active in this configuration")
        return out
    skipped = [s for s in design.stages if s not in flown]
    if skipped:
        notes.append("stages not flown in this configuration: "
                     + ", ".join(f"'{s.name}'" for s in skipped))
    stages_out = _stages(flown, cfg, motor_name, notes, problems)
    sim = _simulation(design, cfg, notes)
    out.simulation = None if sim is None else sim.name
    # Diameter: the largest body tube of the flown stages.
    tubes = [t for s in flown for t in s.body_tubes if t.outer_diameter_m]
    rocket: dict = {}
    diameter_m = None
    if tubes:
        widest = max(tubes, key=lambda t: t.outer_diameter_m)
        diameter_m = widest.outer_diameter_m
        rocket["diameter_in"] = round(diameter_m * _M_TO_IN, 4)
        how = {"given": "", "inherited": " (its automatic radius inherited from its neighbours)",
               "saved": " (the automatic radius OpenRocket saved)"}[widest.source]
        notes.append(f"diameter {rocket['diameter_in']:g} in: the largest body tube, "
                     f"'{widest.name}', {diameter_m * 1000:.2f} mm outside{how}")
    else:
        problems.append("no body tube with a known diameter: give the worksheet a body tube")
    # Weights.
    weights = None
    branch = sim.main if sim is not None else None
    if branch is not None and all(c in branch.columns for c in _REQUIRED):
        weights = weights_from_simulation(sim, branch, flown, notes)
    elif sim is not None:
        notes.append(f"the simulation '{sim.name}' has no Time, Mass and Motor mass data "
                     "(saved without simulation data, or in another language): masses are taken "
                     "from the design")
    if weights is None:
        weights = weights_from_parts(flown, notes, problems)
    if weights is not None:
        empty_kg, airframes_kg = weights
        rocket["empty_weight_oz"] = round(empty_kg * _KG_TO_OZ, 3)
        for entry, kg in zip(stages_out[:-1], airframes_kg, strict=True):
            entry["airframe_oz"] = round(kg * _KG_TO_OZ, 3)
    # Drag.
    cd = None
    if branch is not None and diameter_m is not None:
        reference_m = design.reference_diameter_m([s.number for s in flown])
        cd = coast_cd(sim, branch, diameter_m, reference_m, len(flown) > 1, notes)
    if cd is None:
        cd = REPORT_CD
        notes.append(f"C_D {REPORT_CD}: the report's value (TR-10's sample problem, after G. H. "
                     "Stine), for want of a stored simulation's drag coefficient")
    rocket["cd"] = cd
    data["rocket"] = rocket
    site = site_table(sim, notes)
    if site:
        data["site"] = site
    data["stage"] = stages_out
    data["openrocket"] = _results(design, cfg, sim)
    if sim is None:
        notes.append("no stored simulation of this configuration: no OpenRocket results to compare "
                     "(run and save it in OpenRocket with its simulation data)")
    return out


def _stages(flown: list[OrkStage], cfg: OrkConfiguration, motor_name: MotorNamer,
            notes: list[str], problems: list[str]) -> list[dict]:
    """The [[stage]] tables, bottom first."""
    out = []
    for position, stage in enumerate(flown):
        top = position == len(flown) - 1
        entry: dict = {}
        out.append(entry)
        words = f"stage '{stage.name}'"
        for text in stage.assembly_motors:
            problems.append(f"{words}: {text}, which a tr10tui worksheet cannot fly")
        motors = cfg.motors.get(stage.number, [])
        if not motors:
            problems.append(f"{words} has no motor in this configuration: every tr10tui stage "
                            "needs one")
            continue
        kinds = {(m.maker.casefold(), m.designation.casefold(), m.delay_s) for m in motors}
        if len(kinds) > 1:
            problems.append(f"{words} flies different motors ("
                            + ", ".join(sorted({m.name for m in motors}))
                            + "): a tr10tui stage has N identical motors")
            continue
        motor = motors[0]
        count = sum(m.count for m in motors)
        try:
            text = motor_name(motor, top)
        except (Tr10Error, ValueError) as err:
            problems.append(f"{words}: the {motor.maker} {motor.name}: {err}")
            continue
        entry["motor"] = text
        entry["count"] = count
        if count > 1:
            mounts = ", ".join(f"'{m.mount}' ({m.count})" for m in motors)
            notes.append(f"{words}: {count} × {motor.name} (cluster in {mounts})")
        if motor.plugged:
            notes.append(f"{words}: OpenRocket's {motor.name} is plugged (no ejection charge)"
                         + ("" if top else "; taken as a booster that lights the stage above "
                            "at burnout"))
        if motor.maker.casefold() != "estes" and motor_name is default_motor_name:
            notes.append(f"{words}: the motor is named by its designation only; its maker "
                         f"({motor.maker}) is not checked")
        if position > 0 and (motor.ignition_event not in (None, "automatic", "burnout")
                             or motor.ignition_delay_s):
            notes.append(f"{words}: OpenRocket ignites it on '{motor.ignition_event}' + "
                         f"{motor.ignition_delay_s:g} s; TR-10 lights an upper stage at the "
                         "burnout of the one below (its assumption 9)")
    return out


def _simulation(design: OrkDesign, cfg: OrkConfiguration, notes: list[str]) -> OrkSimulation | None:
    """The stored simulation to use: the first up to date one with data, else the first."""
    sims = design.simulations_of(cfg.id)
    if not sims:
        return None
    fresh = [s for s in sims if s.status in (None, "uptodate", "loaded", "external")]
    with_data = [s for s in fresh if s.main is not None and len(s.main)]
    chosen = (with_data or fresh or sims)[0]
    if chosen.status not in (None, "uptodate", "loaded", "external"):
        notes.append(f"the simulation '{chosen.name}' is marked '{chosen.status}' by OpenRocket: "
                     "the design may have changed since it ran")
    if len(sims) > 1:
        notes.append(f"{len(sims)} simulations of this configuration are stored; "
                     f"'{chosen.name}' is used")
    return chosen


def _results(design: OrkDesign, cfg: OrkConfiguration, sim: OrkSimulation | None) -> dict:
    """The [openrocket] table: where it came from and the stored results."""
    table: dict = {"file": design.path.name, "configuration": cfg.name, "configuration_id": cfg.id}
    if sim is None:
        return table
    table["simulation"] = sim.name
    s = sim.summary
    pairs = (("max_altitude_ft", "maxaltitude", _M_TO_FT, 1),
             ("time_to_apogee_s", "timetoapogee", 1.0, 3),
             ("optimum_delay_s", "optimumdelay", 1.0, 3),
             ("rod_velocity_fps", "launchrodvelocity", _M_TO_FT, 1),
             ("max_velocity_fps", "maxvelocity", _M_TO_FT, 1),
             ("max_mach", "maxmach", 1.0, 3))
    for key, source, factor, places in pairs:
        if source in s:
            table[key] = round(s[source] * factor, places)
    main = sim.main
    if main is not None and main.optimum_altitude_m is not None:
        table["optimum_altitude_ft"] = round(main.optimum_altitude_m * _M_TO_FT, 1)
    cond = sim.conditions
    if cond.wind_average_mps is not None:
        table["wind_average_fps"] = round(cond.wind_average_mps * _M_TO_FT, 2)
    if cond.rod_length_m is not None:
        table["rod_length_ft"] = round(cond.rod_length_m * _M_TO_FT, 2)
    if cond.launch_altitude_m is not None:
        table["launch_altitude_ft"] = round(cond.launch_altitude_m * _M_TO_FT, 1)
    return table
