"""Every study result's ``to_json``: the JSON keys of the contract, in order, plain JSON only.

The key lists below are the ``--json`` contract of each command as it stood
before the results became dataclasses (typed here, not read from the code);
each result's ``to_json`` must give exactly them, and the values must be the
result's own attributes.
"""

import dataclasses
import json
import math

import numpy as np
import pytest

from tests.helpers.cli import run_json
from tests.helpers.paths import WORKSHEETS
from tests.helpers.study import write_worksheet
from tr10tui.studies.clusters import cluster_study
from tr10tui.studies.drag_free import FlightNumbers, drag_comparison
from tr10tui.studies.flights import FlightRecord
from tr10tui.studies.jsonable import json_fields, json_value
from tr10tui.studies.measure_cd import measure_cd
from tr10tui.studies.optimum_weight import optimum_weight
from tr10tui.studies.rank_motors import rank_motors
from tr10tui.studies.rocket import study_rocket
from tr10tui.studies.staging import StageLayout, StagingFlight, staging_study
from tr10tui.studies.sweep import sweep
from tr10tui.studies.tables import DRAG_FREE_ROWS, cell, stages_text, staging_rows
from tr10tui.studies.temperature import SiteCase, temperature_study
from tr10tui.worksheet import load

FLIGHT = ["burnout_altitude_ft", "burnout_velocity_fps", "coast_altitude_ft", "coast_time_s",
          "apogee_ft"]
DRAG_FREE = ["with_drag", "drag_free", "drag_free_formula_ft", "drag_cost_ft",
             "drag_cost_percent", "measured_apogees_ft"]
MEASURE_CD = ["cd_per_flight", "cd_mean", "cd_std", "std", "measurements", "flights",
              "drag_free_apogee_ft", "drag_free_time_s", "warnings"]
MEASUREMENT = ["flight", "kind", "measured", "cd"]
TEMPERATURE = ["site_altitude_ft", "temperature_f", "apogee_ft", "coast_time_s", "current",
               "cases", "flights"]
SITE_CASE = ["name", "altitude_ft", "temperature_f", "K", "sigma", "apogee_ft", "coast_time_s",
             "report_apogee_ft"]
MARKED = ["temperature_f", "apogee_ft", "note"]
CLUSTER = ["motor", "count", "payload_oz", "cluster", "single"]
CLUSTER_SIDE = ["apogee_ft", "coast_time_s", "delay_s", "max_payload_oz"]
STAGING = ["three_stage", "two_stage", "lift_off_weight_oz", "total_impulse_ns", "higher",
           "answer", "assumed"]
STAGING_ROCKET = ["stages", "apogee_ft", "coast_time_s", "burnout_altitude_ft",
                  "burnout_velocity_fps", "recommended_motor", "verdict", "verdict_headline",
                  "verdict_text"]
STAGE = ["motor", "count", "airframe_oz"]
SWEEP = ["parameter", "label", "unit", "values", "apogee_ft", "coast_time_s", "current_value",
         "current_apogee_ft", "current_coast_time_s", "problems"]
OPTIMUM = ["ballast_oz", "best_lift_off_weight_oz", "apogee_ft", "already_heavier",
           "optimum_lift_off_weight_oz", "current_lift_off_weight_oz", "current_apogee_ft",
           "coast_time_s", "recommended_delay_s", "message"]
RANKING = ["rod_ft", "min_speed_fps", "count", "current", "motors", "excluded", "warnings",
           "notes"]
RANKED = ["motor", "designation", "count", "lift_off_weight_oz", "thrust_to_weight",
          "apogee_ft", "coast_time_s", "delay_s", "rod_exit_speed_fps", "safe", "available",
          "notes"]
EXCLUDED = ["motor", "reason"]


@pytest.fixture(scope="module")
def sample():
    return study_rocket(load(WORKSHEETS / "sample-problem.toml"))


def plain(data):
    """The data after a JSON round trip (fails on numpy values, NaN or tuples as keys)."""
    return json.loads(json.dumps(data, allow_nan=False))


def test_drag_free(sample):
    result = drag_comparison(sample, [FlightRecord(apogee_ft=480.0)])
    data = result.to_json()
    assert list(data) == DRAG_FREE and plain(data) == data
    assert list(data["with_drag"]) == FLIGHT and list(data["drag_free"]) == FLIGHT
    assert data["with_drag"] == dataclasses.asdict(result.real)
    assert data["drag_free_formula_ft"] == result.formula_ft
    assert data["measured_apogees_ft"] == [480.0]
    # The rows of the table read the same numbers.
    for _label, key, _unit, _d in DRAG_FREE_ROWS:
        assert getattr(result.real, key) == data["with_drag"][key]


def test_measure_cd(sample):
    result = measure_cd(sample, [FlightRecord(apogee_ft=300.0), FlightRecord(apogee_ft=1e5),
                                 FlightRecord(apogee_ft=320.0, time_s=4.0)])
    data = result.to_json()
    assert list(data) == MEASURE_CD and plain(data) == data
    assert data["std"] == "sample standard deviation (ddof=1); null with fewer than two values"
    assert data["cd_per_flight"] == result.cd_values and data["flights"] == 2
    assert [list(m) for m in data["measurements"]] == [MEASUREMENT] * len(result.accepted)
    assert [m["flight"] for m in data["measurements"]] == [m.flight for m in result.accepted]


def test_temperature(sample):
    result = temperature_study(sample, [30.0, 60.0],
                               [FlightRecord(apogee_ft=500.0, temperature_f=45.0, note="n")])
    data = result.to_json()
    assert list(data) == TEMPERATURE and plain(data) == data
    assert data["temperature_f"] == [30.0, 60.0]
    assert list(data["current"]) == SITE_CASE and data["current"] == {
        **dataclasses.asdict(result.current), "K": result.current.sigma}  # "sigma": an alias
    assert all(list(c) == SITE_CASE for c in data["cases"])
    assert data["flights"] == [dict(zip(MARKED, (45.0, 500.0, "n"), strict=True))]
    assert result.flights == [(45.0, 500.0, "n")]  # still a tuple to unpack


def test_cluster():
    rocket = study_rocket(load(WORKSHEETS / "scrambler.toml"))
    result = cluster_study(rocket, [0.0, 40.0])
    data = result.to_json()
    assert list(data) == CLUSTER and plain(data) == data
    for side, apogee, delays in (("cluster", result.cluster_apogee_ft, result.cluster_delay_s),
                                 ("single", result.single_apogee_ft, result.single_delay_s)):
        assert list(data[side]) == CLUSTER_SIDE
        assert data[side]["delay_s"] == delays
        assert data[side]["apogee_ft"] == [None if math.isnan(a) else a for a in apogee]
    assert data["single"]["apogee_ft"][-1] is None  # one C6 cannot lift 40 oz: null, not NaN


def test_staging(tmp_path):
    result = staging_study(load(write_worksheet(tmp_path)))
    data = result.to_json()
    assert list(data) == STAGING and plain(data) == data
    for key, layout, flight in (("three_stage", result.three_stage, result.three),
                                ("two_stage", result.two_stage, result.two)):
        assert list(data[key]) == STAGING_ROCKET
        assert [list(s) for s in data[key]["stages"]] == [STAGE] * len(layout)
        assert {k: v for k, v in data[key].items() if k != "stages"} == \
            dataclasses.asdict(flight)
    assert result.two_stage[0] == ("1/2A6-0", 2, 0.3)  # still a tuple
    assert isinstance(result.two_stage[0], StageLayout) and isinstance(result.two, StagingFlight)
    rows = staging_rows(result)
    assert [r[0] for r in rows] == ["three-stage", "two-stage"]
    assert rows[1][1] == "2×1/2A6-0 + 1/2A6-4" and rows[1][2] is result.two


def test_sweep(sample):
    data = sweep(sample, "cd", 0.0, 1.0, 3).to_json()
    assert list(data) == SWEEP and plain(data) == data
    motors = sweep(sample, "motor").to_json()
    assert list(motors) == [*SWEEP, "labels"] and plain(motors) == motors


def test_optimum_weight(sample):
    result = optimum_weight(sample)
    data = result.to_json()
    assert list(data) == OPTIMUM and plain(data) == data
    assert all(data[k] == getattr(result, k) for k in OPTIMUM)


def test_rank_motors(sample):
    result = rank_motors(sample)
    data = result.to_json()
    assert list(data) == RANKING and plain(data) == data
    assert all(list(m) == RANKED for m in data["motors"])
    assert [m["motor"] for m in data["motors"]] == [r.code for r in result.ranked]
    assert data["excluded"] and all(list(e) == EXCLUDED for e in data["excluded"])
    assert [(e["motor"], e["reason"]) for e in data["excluded"]] == list(result.excluded)


@pytest.mark.parametrize("command, study", [
    ("drag-free", lambda r: drag_comparison(r)),
    ("optimize-weight", optimum_weight),
    ("rank-motors", rank_motors),
])
def test_the_command_prints_the_results_to_json(capsys, sample, command, study):
    assert run_json(capsys, command, WORKSHEETS / "sample-problem.toml") == plain(
        study(sample).to_json())


def test_json_value_turns_numpy_and_nan_into_json():
    assert json_value(np.array([1.0, np.nan])) == [1.0, None]
    assert json_value(np.array([1, 2])) == [1, 2]
    assert json_value(np.float64(2.5)) == 2.5 and type(json_value(np.float64(2.5))) is float
    assert json_value(math.inf) is None
    assert json_value((StageLayout("A8-3", 1, 0.0),)) == [
        {"motor": "A8-3", "count": 1, "airframe_oz": 0.0}]
    case = SiteCase("x", 1.0, 2.0, 0.9, 3.0, 4.0)
    assert json_value(case) == {**dataclasses.asdict(case), "K": 0.9}  # its to_json: K, sigma
    numbers = FlightNumbers(1.0, 2.0, 3.0, 4.0, 5.0)
    assert json_fields(numbers, ["apogee_ft", ("t", "coast_time_s")]) == {"apogee_ft": 5.0,
                                                                            "t": 4.0}


def test_cells():
    assert cell(512.34, 0, "ft") == "512 ft"
    assert cell(0.6973, 3) == "0.697"
    assert cell(None, 2, "s") == "—" and cell(math.nan, 0, "ft") == "—"
    assert stages_text([StageLayout("A8-0", 1, 0.1), StageLayout("A8-5", 1, 0.0)]) == \
        "A8-0 + A8-5"
