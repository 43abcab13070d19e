"""Experiment 1 of TR-10's Appendix II: drag versus no-drag altitudes (``tr10tui drag-free``).

numpy only: no textual, no rich.
"""

from __future__ import annotations

from dataclasses import asdict

from tr10tui.errors import InputError
from tr10tui.physics import drag_free_altitude
from tr10tui.records import record
from tr10tui.studies.checks import require_motor
from tr10tui.studies.jsonable import json_fields
from tr10tui.studies.motors import single_stage_totals
from tr10tui.studies.rocket import WHY_TEXT, StudyRocket

__all__ = ["DragComparison", "FlightNumbers", "drag_comparison"]


@record(frozen=True)
class FlightNumbers:
    """The numbers of one flight to apogee that Experiment 1 sets side by side."""

    burnout_altitude_ft: float  #: S_B [ft]
    burnout_velocity_fps: float  #: V_B [ft/s]
    coast_altitude_ft: float  #: S_C [ft]
    coast_time_s: float  #: t_c [s]
    apogee_ft: float  #: S_B + S_C [ft]

    @classmethod
    def of(cls, flight) -> FlightNumbers:
        """From a (scalar) :class:`~tr10tui.studies.rocket.StackFlight`."""
        return cls(float(flight.burnout_altitude_ft), float(flight.burnout_velocity_fps),
                   float(flight.coast_altitude_ft), float(flight.coast_time_s),
                   float(flight.apogee_ft))

    def to_json(self) -> dict:
        return asdict(self)


@record(frozen=True)
class DragComparison:
    """Experiment 1: the rocket with drag beside the same rocket without (C_DA = 0)."""

    real: FlightNumbers  #: the flight with the worksheet's drag
    drag_free: FlightNumbers  #: the same with no drag
    formula_ft: float | None  #: the report's ½·(T/W)(T/W − 1)·g·t_b² (single stage only) [ft]
    drag_cost_ft: float  #: drag-free apogee less the real one [ft]
    drag_cost_percent: float  #: of the drag-free apogee [%]
    measured_apogees_ft: list[float]  #: of the worksheet's [[flights]] [ft]

    #: The ``drag-free --json`` keys, in order: (key, attribute).
    JSON_FIELDS = (("with_drag", "real"), "drag_free", ("drag_free_formula_ft", "formula_ft"),
                   "drag_cost_ft", "drag_cost_percent", "measured_apogees_ft")

    def to_json(self) -> dict:
        """The ``drag-free --json`` contract."""
        return json_fields(self, self.JSON_FIELDS)


def drag_comparison(rocket: StudyRocket, flights=()) -> DragComparison:
    """Experiment 1: drag versus no-drag altitudes, and how much drag costs.

    The drag-free flight is the closed forms at C_DA = 0 (``docs/model.md §2.8``):
    S_B = ½·a·g·t_b², V_B = a·g·t_b, S_C = V_B²/2g, t_c = V_B/g.  For one stage
    the total is the report's ½·(T/W)(T/W − 1)·g·t_b² (W the average weight
    while thrusting, W_I − ½W_p; totals for a cluster), given as ``formula_ft``.

    Parameters
    ----------
    rocket : StudyRocket
    flights : sequence of FlightRecord, optional
        Their measured apogees are listed beside the two flights.

    Raises
    ------
    tr10tui.errors.InputError
        For a rocket without a motor, or one that cannot fly.
    """
    require_motor(rocket)
    real = rocket.fly()
    free = rocket.fly(cda_in2=0.0)
    if not (real.ok and free.ok):
        raise InputError(f"the rocket {WHY_TEXT[int(real.why)]}", "stage[1].motor")
    formula = None
    if len(rocket.stages) == 1:
        w, wp, thrust, t_b = single_stage_totals(rocket)
        try:
            formula = float(drag_free_altitude(thrust, w - 0.5 * wp, t_b))
        except ValueError as err:  # the physics' number domain, in words
            raise InputError(f"the drag-free formula cannot be computed: {err}",
                             "stage[1].motor") from None
    cost = float(free.apogee_ft - real.apogee_ft)
    measured = [f.apogee_ft for f in flights if f.apogee_ft is not None]
    free_apogee = float(free.apogee_ft)  # > 0 for any rocket that flies; 0 only underflowed
    percent = 100.0 * cost / free_apogee if free_apogee > 0 else 0.0
    return DragComparison(FlightNumbers.of(real), FlightNumbers.of(free), formula, cost,
                          percent, measured)
