"""Clusters (the report's "Experiment 5"): N motors beside one motor, against payload.

numpy only: no textual, no rich.
"""

from __future__ import annotations

from dataclasses import replace
from typing import ClassVar

import numpy as np

from tr10tui.records import record
from tr10tui.studies.checks import check_numbers, check_whole, require_single_stage
from tr10tui.studies.jsonable import json_fields
from tr10tui.studies.limits import MAX_MOTORS_PER_STAGE, MIN_CLUSTER
from tr10tui.studies.motors import available_delays, best_delay, catalogue_motor, lift_limit_oz
from tr10tui.studies.rocket import StageSpec, StudyRocket

__all__ = ["ClusterStudy", "PayloadCurve", "cluster_study", "payload_at_thrust_to_weight"]

#: Payloads the default grid takes.
_DEFAULT_POINTS = 91


@record(frozen=True)
class PayloadCurve:
    """One rocket of the comparison against payload (``cluster`` or ``single`` in the JSON)."""

    apogee_ft: np.ndarray  #: [ft], NaN where it cannot lift the payload
    coast_time_s: np.ndarray  #: [s]
    delay_s: list  #: the delay to use at each payload [s] (None where it cannot fly)
    max_payload_oz: float  #: heaviest payload it lifts off with [oz]


@record
class ClusterStudy:
    """Clusters against payload: N motors beside one motor on the same airframe."""

    motor: str  #: the motor code, "C6"
    count: int  #: N of the cluster
    payload_oz: np.ndarray  #: [oz]
    cluster_apogee_ft: np.ndarray  #: [ft]
    cluster_coast_s: np.ndarray  #: [s]
    cluster_delay_s: list  #: the delay to use at each payload [s] (None where it cannot fly)
    single_apogee_ft: np.ndarray  #: [ft]
    single_coast_s: np.ndarray  #: [s]
    single_delay_s: list  #: [s]
    cluster_max_payload_oz: float  #: heaviest payload the cluster lifts off with [oz]
    single_max_payload_oz: float  #: [oz]
    current_payload_oz: float  #: 0: the worksheet as it is [oz]

    #: The ``cluster-study --json`` keys, in order.
    JSON_FIELDS: ClassVar[tuple] = ("motor", "count", "payload_oz", "cluster", "single")

    @property
    def cluster(self) -> PayloadCurve:
        """The cluster's curves."""
        return PayloadCurve(self.cluster_apogee_ft, self.cluster_coast_s, self.cluster_delay_s,
                            self.cluster_max_payload_oz)

    @property
    def single(self) -> PayloadCurve:
        """The single motor's curves."""
        return PayloadCurve(self.single_apogee_ft, self.single_coast_s, self.single_delay_s,
                            self.single_max_payload_oz)

    def to_json(self) -> dict:
        """The ``cluster-study --json`` contract."""
        return json_fields(self, self.JSON_FIELDS)


def _max_payload(rocket: StudyRocket) -> float:
    """Payload at which N·T equals the weight while thrusting (a = 0) [oz]."""
    return lift_limit_oz(rocket.stages[0]) - rocket.lift_off_weight_oz


def cluster_study(rocket: StudyRocket, payloads_oz=None, count: int | None = None) -> ClusterStudy:
    """Apogee and coast time of a cluster against payload, beside a single motor.

    The cluster is the worksheet's stage: its motor, ``count`` of them (the
    worksheet's count, or 2 when it has one motor).  The single-motor rocket
    has the same shape (C_DA) and the same empty weight and payload, with one
    motor of the same type (``docs/model.md §5.3``).  Payload is weight added
    to the empty weight.

    Parameters
    ----------
    rocket : StudyRocket
        Single stage.
    payloads_oz : array_like, optional
        Payloads [oz], zero or more; default from none to past where one motor
        gives up.
    count : int, optional
        Motors in the cluster, 2 to 12.

    Raises
    ------
    tr10tui.errors.InputError
        For a multi-stage rocket, a count out of range or a negative payload.
    """
    st = require_single_stage(rocket, "The cluster study")
    if count is None:
        count = st.count if st.count > 1 else MIN_CLUSTER
    count = check_whole(count, "motors in the cluster", MIN_CLUSTER, MAX_MOTORS_PER_STAGE,
                        field="count")
    cluster = rocket.with_(stages=[replace(st, count=count)])
    single = rocket.with_(stages=[replace(st, count=1)])
    max_c = _max_payload(cluster)
    max_s = _max_payload(single)
    if payloads_oz is None:
        # Past where the single motor gives up, to well short of the cluster's limit.
        top = min(0.9 * max_c, max(1.25 * max_s, 1.0))
        payloads_oz = np.linspace(0.0, top if top > 0 else 1.0, _DEFAULT_POINTS)
    payload = np.asarray(payloads_oz, dtype=float)
    check_numbers(payload, "payload", "ounces", field="payload_oz")
    fc = cluster.fly(empty_weight_oz=rocket.empty_weight_oz + payload)
    fs = single.fly(empty_weight_oz=rocket.empty_weight_oz + payload)
    return ClusterStudy(st.code, count, payload, fc.apogee_ft, fc.coast_time_s, _delays(st, fc),
                        fs.apogee_ft, fs.coast_time_s, _delays(st, fs), float(max_c),
                        float(max_s), 0.0)


def payload_at_thrust_to_weight(rocket: StudyRocket, ratio: float, count: int = 1) -> float:
    """The payload [oz] at which ``count`` of the stage's motors give N·T / W_actual = ``ratio``.

    W_actual is the lift-off weight with the payload and ``count`` motors; 0 when
    the rocket is already below ``ratio`` with none.  The screens' payload axis
    stops there (a thrust-to-weight of 3 to 5 is the usual least for a model rocket).
    """
    st = require_single_stage(rocket, "The cluster study")
    weight = rocket.with_(stages=[replace(st, count=count)]).lift_off_weight_oz
    return max(0.0, count * st.thrust_oz / ratio - weight)


def _delays(st: StageSpec, flight) -> list:
    """The delay to use for each coast time of ``flight`` (None where it cannot fly) [s]."""
    avail = available_delays(catalogue_motor(st))
    return [best_delay(st.delays, t, avail) for t in np.asarray(flight.coast_time_s, float).ravel()]
