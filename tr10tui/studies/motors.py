"""The motors of a study rocket: totals, lift limit, the catalogue's delays, arrays of motors.

* :func:`catalogue_motor`, :func:`available_delays`, :func:`motor_code`: what the
  catalogue says of a stage's designation.
* :func:`lift_limit_oz`: the heaviest rocket a stage lifts (a = 0).
* :func:`single_stage_totals`: W_actual, N·W_p, N·T, t_b of a one-stage rocket.
* :func:`motor_arrays`: many motors as one stage of array fields, flown in one
  :func:`~tr10tui.studies.rocket.fly_stack` call (D14).

numpy only: no textual, no rich.
"""

from __future__ import annotations

import numpy as np

from tr10tui.catalog import Motor, resolve_designation
from tr10tui.catalog.designations import best_delay
from tr10tui.errors import Tr10Error
from tr10tui.records import record
from tr10tui.studies.rocket import StageSpec, StudyRocket

__all__ = [
    "MotorArrays",
    "available_delays",
    "best_delay",
    "catalogue_motor",
    "lift_limit_oz",
    "motor_arrays",
    "motor_code",
    "single_stage_totals",
]


def catalogue_motor(stage: StageSpec) -> Motor | None:
    """The catalogue's motor of a stage; None for a motor of a .eng file."""
    try:
        return resolve_designation(stage.designation)[0]
    except (Tr10Error, ValueError):
        return None


def available_delays(motor: Motor | None) -> tuple[int, ...]:
    """The delays of ``motor`` still made [s]; () for no catalogue motor."""
    return () if motor is None else tuple(d for d in motor.delays if motor.available(d))


def motor_code(designation: str) -> str:
    """The motor without its delay: ``"1/2A6-0"`` → ``"1/2A6"`` (the catalogue's code when known)."""
    try:
        return resolve_designation(designation)[0].code
    except (Tr10Error, ValueError):
        return designation.rsplit("-", 1)[0].strip().upper()


def lift_limit_oz(stage: StageSpec) -> float:
    """The lift-off weight at which N·T equals the weight while thrusting, a = 0 [oz].

    W − ½·N·W_p = N·T gives W = N·(T + ½·W_p) (``docs/model.md §2.2``, §5.3);
    any heavier rocket does not lift off.
    """
    return stage.count * (stage.thrust_oz + 0.5 * stage.propellant_oz)


def single_stage_totals(rocket: StudyRocket) -> tuple[float, float, float, float]:
    """(W_actual [oz], N·W_p [oz], N·T [oz], t_b [s]) of a single-stage rocket (``§5.3``)."""
    st = rocket.stages[0]
    return (rocket.lift_off_weight_oz, st.count * st.propellant_oz, st.count * st.thrust_oz,
            st.burn_s)


@record(frozen=True)
class MotorArrays:
    """One stage whose motor is each of many motors: the fields :func:`fly_stack` reads.

    ``count`` and ``airframe_oz`` are shared; the rest are arrays, one value per motor.
    """

    count: int  #: motors in the stage [motors]
    airframe_oz: float  #: the stage's airframe [oz]
    motor_weight_oz: np.ndarray  #: loaded weight of one motor [oz]
    propellant_oz: np.ndarray  #: W_p of one motor [oz]
    thrust_oz: np.ndarray  #: average thrust T of one motor [oz]
    burn_s: np.ndarray  #: t_b [s]


def motor_arrays(motors, count: int, airframe_oz: float = 0.0) -> MotorArrays:
    """``motors`` (catalogue :class:`~tr10tui.catalog.Motor` objects) as one stage of arrays."""
    motors = list(motors)
    return MotorArrays(
        count=count, airframe_oz=airframe_oz,
        motor_weight_oz=np.array([m.weight_oz for m in motors], dtype=float),
        propellant_oz=np.array([m.propellant_oz for m in motors], dtype=float),
        thrust_oz=np.array([m.thrust_oz for m in motors], dtype=float),
        burn_s=np.array([m.burn_s for m in motors], dtype=float))
