"""An OpenRocket design as plain data: what :func:`~tr10tui.openrocket.reader.read_ork` returns.

SI units, as the file stores them: lengths [m], masses [kg], times [s], speeds
[m/s], temperatures [K].  Stages are numbered as OpenRocket numbers them, top
first (stage 0 is the sustainer).
"""

from __future__ import annotations

from dataclasses import field
from pathlib import Path

import numpy as np

from tr10tui.records import record

__all__ = [
    "OrkBodyTube",
    "OrkBranch",
    "OrkComponent",
    "OrkConditions",
    "OrkConfiguration",
    "OrkDesign",
    "OrkMotor",
    "OrkMotorMount",
    "OrkSimulation",
    "OrkStage",
]


@record(frozen=True)
class OrkMotor:
    """One motor of a mount in one configuration (a cluster's motors are ``count`` of these).

    ``delay_s`` is ``None`` for a plugged motor (``<delay>none</delay>``).
    """

    maker: str
    designation: str
    delay_s: float | None
    count: int
    mount: str
    stage: int
    diameter_m: float | None = None
    length_m: float | None = None
    ignition_event: str | None = None
    ignition_delay_s: float = 0.0

    @property
    def plugged(self) -> bool:
        """True for a motor without an ejection charge."""
        return self.delay_s is None

    @property
    def name(self) -> str:
        """Designation and delay as OpenRocket shows them ("A8-3"; "C6-P" when plugged)."""
        if self.delay_s is None:
            return f"{self.designation}-P"
        return f"{self.designation}-{self.delay_s:g}"


@record(frozen=True)
class OrkBodyTube:
    """A body tube of the outer chain and its outer diameter [m] (``None``: unknown)."""

    name: str
    outer_diameter_m: float | None
    auto: bool
    #: Where the diameter came from: "given", "inherited", "saved", "unknown".
    source: str
    length_m: float | None = None


@record
class OrkComponent:
    """A part of the design and the masses the file gives for it [kg].

    ``mass_kg`` is a mass component's own mass; ``override_kg`` a mass override,
    which replaces the part's mass and, when ``override_covers_children``, the
    mass of everything inside it as well.  Other parts' masses OpenRocket
    computes from their shapes and materials; the file does not hold them.
    """

    kind: str
    name: str
    mass_kg: float | None = None
    override_kg: float | None = None
    override_covers_children: bool = False
    material: str | None = None
    children: list[OrkComponent] = field(default_factory=list)


@record
class OrkMotorMount:
    """An inner tube (or body tube) that holds motors; ``motor_count`` from its cluster."""

    name: str
    kind: str
    cluster: str
    motor_count: int
    #: configuration id -> the motor (``count`` = ``motor_count``).
    motors: dict[str, OrkMotor] = field(default_factory=dict)


@record
class OrkStage:
    """One stage; ``number`` is OpenRocket's (0 = the top stage, the sustainer)."""

    number: int
    name: str
    body_tubes: list[OrkBodyTube] = field(default_factory=list)
    components: list[OrkComponent] = field(default_factory=list)
    mounts: list[OrkMotorMount] = field(default_factory=list)
    separation_event: str | None = None
    separation_delay_s: float | None = None
    override_kg: float | None = None
    override_covers_children: bool = False
    #: Parallel boosters or pods of this stage that hold motors (not imported), in words.
    assembly_motors: list[str] = field(default_factory=list)
    #: (fore, aft) radius [m] of each outer-chain component (nose cones, transitions, body
    #: tubes) front to back; None where unknown.
    outer_radii_m: list[tuple[float | None, float | None]] = field(default_factory=list)


@record
class OrkConfiguration:
    """A motor ("flight") configuration: which motors fly, per stage."""

    id: str
    name: str
    #: True when the file gives the name; False when it is made like OpenRocket's default.
    named: bool
    default: bool
    #: stage number -> active (stages the file does not list are active).
    active: dict[int, bool]
    #: stage number -> the motors of that stage (possibly several mounts).
    motors: dict[int, list[OrkMotor]]

    def is_active(self, stage: int) -> bool:
        return self.active.get(stage, True)


@record(frozen=True)
class OrkConditions:
    """A simulation's launch conditions (SI units; ``None`` where the file gives none)."""

    config_id: str | None
    rod_length_m: float | None
    rod_angle_deg: float | None
    launch_altitude_m: float | None
    wind_average_mps: float | None
    wind_turbulence: float | None
    #: "isa" or "extendedisa" (then the temperature and pressure at the launch site).
    atmosphere: str | None
    temperature_k: float | None
    pressure_pa: float | None


@record
class OrkBranch:
    """One ``<databranch>``: named columns (float arrays, SI) and its flight events."""

    name: str
    columns: dict[str, np.ndarray]
    #: (event type, time [s]) in the file's order ("launch", "burnout", "apogee", ...).
    events: list[tuple[str, float]]
    #: OpenRocket's "optimum altitude" [m]: the apogee with the recovery device deployed at
    #: the optimum delay (differs from the maximum altitude when it deployed before apogee).
    optimum_altitude_m: float | None = None
    #: The time of that altitude [s].
    time_to_optimum_s: float | None = None

    def column(self, name: str) -> np.ndarray | None:
        return self.columns.get(name)

    def event_times(self, kind: str) -> list[float]:
        return [t for k, t in self.events if k == kind]

    def __len__(self) -> int:
        first = next(iter(self.columns.values()), None)
        return 0 if first is None else len(first)


@record
class OrkSimulation:
    """A stored simulation: its conditions, summary and data branches."""

    index: int
    name: str
    status: str | None
    conditions: OrkConditions
    #: The ``<flightdata>`` attributes that are finite numbers (SI: m, s, m/s, m/s²).
    summary: dict[str, float]
    branches: list[OrkBranch]

    @property
    def config_id(self) -> str | None:
        return self.conditions.config_id

    @property
    def main(self) -> OrkBranch | None:
        """The first branch: the top stage's whole flight (lower stages follow)."""
        return self.branches[0] if self.branches else None


@record
class OrkDesign:
    """An OpenRocket design as read from its file."""

    path: Path
    version: str
    creator: str | None
    name: str
    #: Top first, as OpenRocket numbers them (stage 0 is the sustainer).
    stages: list[OrkStage]
    configurations: list[OrkConfiguration]
    simulations: list[OrkSimulation]
    #: Things the reader met and cannot use, in words, naming the part.
    notes: list[str]
    #: OpenRocket's reference type for C_D ("maximum", "nosecone", "custom").
    reference_type: str | None = None
    #: The custom reference length [m] (``<customreference>``) when the type is "custom".
    custom_reference_m: float | None = None

    def stage(self, number: int) -> OrkStage:
        """The stage OpenRocket numbers ``number`` (0 = the top stage); KeyError if none."""
        for stage in self.stages:
            if stage.number == number:
                return stage
        raise KeyError(number)

    def reference_diameter_m(self, stage_numbers) -> float | None:
        """OpenRocket's reference length for C_D [m] with these stages flying (None: unknown).

        As ``ReferenceType`` in OpenRocket: "maximum" (the default) is the
        largest diameter of the outer chain; "nosecone" the first end, front to
        back, at least 1 mm across; "custom" the design's own length.
        """
        kind = (self.reference_type or "maximum").lower()
        if kind == "custom":
            return self.custom_reference_m
        radii = [r for s in sorted(self.stages, key=lambda s: s.number)
                 if s.number in set(stage_numbers) for end in s.outer_radii_m for r in end]
        if any(r is None for r in radii):
            return None
        if kind == "nosecone":
            return next((2 * r for r in radii if r >= 0.0005), None)
        widest = max(radii, default=0.0)
        return 2 * widest if widest > 0.0005 else None

    def simulations_of(self, config_id: str) -> list[OrkSimulation]:
        """The stored simulations of a configuration, in file order."""
        return [s for s in self.simulations if s.config_id == config_id]
