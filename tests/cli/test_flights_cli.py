"""``tr10tui flights FILE``: list the worksheet's flights, add a log or a tracking reduction.

The log is a synthetic one (``tests/helpers/flight_traces.py``: an independent
integration, noise and rounding), so its true apogee is known; tracking
altitudes are worked out here from the geometry (h = d·tan E; the law of sines).
"""

import math
import os

import numpy as np
import pytest

from tests.helpers.cli import run_error, run_json
from tests.helpers.flight_traces import Trajectory, write_log
from tests.helpers.paths import DATA
from tests.helpers.study import write_worksheet
from tr10tui.catalog.library import find_library_motor
from tr10tui.cli import main
from tr10tui.studies.flights import FLIGHT_FIELDS, flights_from_table
from tr10tui.studies.rocket import study_rocket
from tr10tui.worksheet import load, solve

HIGH_POWER = DATA / "flight-logs" / "perfectflite-sl100-2022-10-29.csv"


@pytest.fixture(scope="module")
def b6_flight(tmp_path_factory):
    """A B6-4 on a 1 oz BT-20 rocket, C_D 0.75 (the worksheet below), flown once."""
    folder = tmp_path_factory.mktemp("b6")
    rocket = study_rocket(load(worksheet(folder)))
    curve = find_library_motor("B6-4").curve()
    return Trajectory(np.array(curve.times_s), np.array(curve.thrusts_oz),
                      rocket.lift_off_weight_oz, rocket.stages[0].propellant_oz,
                      0.75 * rocket.area_in2, curve.burn_s + 4.0)


def worksheet(tmp_path):
    return write_worksheet(tmp_path, tube="BT-20", empty=1.0, stages=(("B6-4", 1, None),))


def test_a_log_added_is_in_the_file_and_the_worksheet_still_solves(tmp_path, capsys, b6_flight):
    path = worksheet(tmp_path)
    (tmp_path / "logs").mkdir()
    write_log(tmp_path / "logs" / "first.csv", b6_flight, seed=3)
    assert main(["flights", str(path), "--add", str(tmp_path / "logs" / "first.csv"),
                 "--note", "calm morning", "--temperature", "70"]) == 0
    out = capsys.readouterr().out
    assert "flight 1 added from log logs/first.csv" in out
    ws = load(path)
    (flight,) = flights_from_table(ws.extra["flights"])
    apogee, apogee_time = b6_flight.apogee()
    assert flight.log == "logs/first.csv" and flight.note == "calm morning"
    assert flight.temperature_f == 70.0
    assert flight.apogee_ft == pytest.approx(apogee, abs=3.0)  # noise 1.5 ft, 20 Hz
    assert flight.time_s == pytest.approx(apogee_time, abs=0.5)  # the log's own lift-off
    assert solve(ws, base_dir=tmp_path).ok
    # Experiments 2 and 4 read it, and measure-cd fits the recorded log's trace.
    assert run_json(capsys, "measure-cd", path)["flights"] == 1
    assert run_json(capsys, "temperature", path)["flights"][0]["apogee_ft"] == flight.apogee_ft
    fitted = run_json(capsys, "measure-cd", path, "--recorded-logs")
    assert fitted["cd_per_flight"] == pytest.approx([0.75 * 529.67 / 518.67], rel=0.03)
    # ... at the flight's own 70 °F: the density there is 518.67/529.67 of 59 °F's, so the
    # C_D that gives the same drag is larger by the inverse.


def test_listing_the_flights(tmp_path, capsys, b6_flight):
    path = worksheet(tmp_path)
    assert main(["flights", str(path)]) == 0
    assert "no flights recorded" in capsys.readouterr().out
    write_log(tmp_path / "f.csv", b6_flight)
    assert main(["flights", str(path), "--add", str(tmp_path / "f.csv")]) == 0
    assert main(["flights", str(path), "--add-tracking", "single", "--distance", "500",
                 "--elevation", "45"]) == 0
    capsys.readouterr()
    assert main(["flights", str(path)]) == 0
    out = capsys.readouterr().out
    assert "2 flight(s)" in out and "log f.csv" in out and "tracking (single)" in out
    logged, tracked = run_json(capsys, "flights", path)["flights"]
    assert logged["log"] == "f.csv" and {"apogee_ft", "time_s"} <= set(logged)
    assert tracked == {"apogee_ft": pytest.approx(500.0, abs=0.05), "tracking": "single",
                       "distance_ft": 500.0, "elevation_deg": 45.0}
    assert set(logged) | set(tracked) <= set(FLIGHT_FIELDS)


def test_the_same_log_twice_is_refused(tmp_path, capsys, b6_flight):
    path = worksheet(tmp_path)
    write_log(tmp_path / "f.csv", b6_flight)
    assert main(["flights", str(path), "--add", str(tmp_path / "f.csv")]) == 0
    capsys.readouterr()
    before = path.read_bytes()
    assert "already recorded" in run_error(capsys, "flights", path, "--add", tmp_path / "f.csv")
    assert path.read_bytes() == before


# --------------------------------------------------------------------------- reach


def test_a_log_outside_the_folder_is_refused_unopened(tmp_path, capsys):
    path = worksheet(tmp_path)
    before = path.read_bytes()
    err = run_error(capsys, "flights", path, "--add", HIGH_POWER)
    assert "outside the worksheet's folder" in err
    assert path.read_bytes() == before


def test_a_link_pointing_out_of_the_folder_is_refused(tmp_path, capsys):
    path = worksheet(tmp_path)
    os.symlink(HIGH_POWER, tmp_path / "link.csv")
    before = path.read_bytes()
    err = run_error(capsys, "flights", path, "--add", tmp_path / "link.csv")
    assert "outside the worksheet's folder" in err
    assert path.read_bytes() == before


@pytest.mark.parametrize("log", ["../elsewhere.csv", "/etc/passwd", "logs/../../up.csv",
                                 "C:\\\\logs\\\\f.csv"])
def test_a_recorded_path_reaching_out_is_refused_on_loading(tmp_path, capsys, log):
    path = write_worksheet(tmp_path, tube="BT-20", empty=1.0, stages=(("B6-4", 1, None),),
                           extra=f'\n[[flights]]\napogee_ft = 300.0\nlog = "{log}"\n')
    for command in (["measure-cd", path], ["flights", path], ["measure-cd", path,
                                                              "--recorded-logs"]):
        err = run_error(capsys, *command)
        assert "flights[1].log" in err and "outside the worksheet's folder" in err


def test_a_recorded_link_pointing_out_is_refused_before_reading(tmp_path, capsys):
    os.symlink(HIGH_POWER, tmp_path / "link.csv")
    path = write_worksheet(tmp_path, tube="BT-20", empty=1.0, stages=(("B6-4", 1, None),),
                           extra='\n[[flights]]\napogee_ft = 300.0\nlog = "link.csv"\n')
    err = run_error(capsys, "measure-cd", path, "--recorded-logs")
    assert "flights[1].log" in err and "symbolic link" in err


def test_a_log_that_is_not_a_regular_file_is_refused(tmp_path, capsys):
    path = worksheet(tmp_path)
    os.mkfifo(tmp_path / "pipe.csv")
    err = run_error(capsys, "flights", path, "--add", tmp_path / "pipe.csv")
    assert "pipe.csv" in err and "regular file" in err


def test_a_bad_log_names_its_line_and_writes_nothing(tmp_path, capsys):
    path = worksheet(tmp_path)
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,altitude_ft\n0.0,0\n0.05,x\n", encoding="utf-8")
    before = path.read_bytes()
    assert "line 3" in run_error(capsys, "flights", path, "--add", bad)
    assert path.read_bytes() == before


# --------------------------------------------------------------------------- tracking


def test_single_station_tracking(tmp_path, capsys):
    path = worksheet(tmp_path)
    data = run_json(capsys, "flights", path, "--add-tracking", "single", "--distance", "400",
                    "--elevation", "58", "--time", "5.2", "--temperature", "65")
    expected = 400.0 * math.tan(math.radians(58.0))
    assert data["added"]["apogee_ft"] == pytest.approx(expected, abs=0.05)
    (flight,) = flights_from_table(load(path).extra["flights"])
    assert flight.tracking.method == "single" and flight.time_s == 5.2
    assert flight.tracking.readings == (("distance_ft", 400.0), ("elevation_deg", 58.0))


def test_two_station_azimuth_tracking(tmp_path, capsys):
    path = worksheet(tmp_path)
    # Law of sines on the ground triangle: d1 = b·sin A2 / sin(180° − A1 − A2).
    b, e1, a1, e2, a2 = 300.0, 55.0, 60.0, 57.0, 62.0
    s = math.sin(math.radians(180.0 - a1 - a2))
    h1 = b * math.sin(math.radians(a2)) / s * math.tan(math.radians(e1))
    h2 = b * math.sin(math.radians(a1)) / s * math.tan(math.radians(e2))
    data = run_json(capsys, "flights", path, "--add-tracking", "azimuth", "--baseline", b,
                    "--elevation1", e1, "--azimuth1", a1, "--elevation2", e2, "--azimuth2", a2)
    assert data["added"]["apogee_ft"] == pytest.approx((h1 + h2) / 2, abs=0.05)


def test_an_open_track_is_refused_unless_kept(tmp_path, capsys):
    path = worksheet(tmp_path)
    readings = ["--add-tracking", "azimuth", "--baseline", "300", "--elevation1", "40",
                "--azimuth1", "60", "--elevation2", "70", "--azimuth2", "62"]
    assert "not closed" in run_error(capsys, "flights", path, *readings)
    assert "flights" not in load(path).extra
    assert run_json(capsys, "flights", path, *readings, "--keep-open-track")["flights"] == 1


def test_in_line_tracking_needs_the_side(tmp_path, capsys):
    path = worksheet(tmp_path)
    readings = ["--add-tracking", "in-line", "--baseline", "400", "--elevation1", "60",
                "--elevation2", "50"]
    assert "--same-side or --between" in run_error(capsys, "flights", path, *readings)
    t1, t2 = math.tan(math.radians(60.0)), math.tan(math.radians(50.0))
    data = run_json(capsys, "flights", path, *readings, "--between")
    assert data["added"]["apogee_ft"] == pytest.approx(400 * t1 * t2 / (t1 + t2), abs=0.05)
    assert data["added"]["same_side"] is False


@pytest.mark.parametrize("args, words", [
    (["--add-tracking", "single", "--distance", "400"], "needs --distance, --elevation"),
    (["--add-tracking", "single", "--distance", "400", "--elevation", "95"], "less than 90"),
    (["--add-tracking", "single", "--distance", "400", "--elevation", "40", "--baseline", "3"],
     "--baseline is not a reading of single tracking"),
    (["--elevation", "40"], "goes with --add-tracking"),
    (["--note", "x"], "goes with --add"),
])
def test_bad_tracking_requests_write_nothing(tmp_path, capsys, args, words):
    path = worksheet(tmp_path)
    before = path.read_bytes()
    assert words in run_error(capsys, "flights", path, *args)
    assert path.read_bytes() == before


def test_a_tracked_apogee_that_disagrees_with_its_angles_is_refused(tmp_path, capsys):
    path = write_worksheet(tmp_path, extra='\n[[flights]]\napogee_ft = 700.0\ntracking = "single"'
                                           '\ndistance_ft = 400.0\nelevation_deg = 58.0\n')
    err = run_error(capsys, "flights", path)
    assert "flights[1].apogee_ft" in err and "640.1 ft" in err  # 400·tan 58° = 640.14


# --------------------------------------------------------------------------- the delay check
#
# The logs are constructed (tests/helpers/marked_logs.py): a drag-free coast whose apogee
# time is known exactly, the ejection marked in a PerfectFlite header.  The log's apogee
# time is found to within 0.1 s (tests/studies/test_measured.py); near is ±0.5 s.


def test_the_listing_checks_the_delay_against_each_measurement(tmp_path, capsys):
    from tests.helpers.marked_logs import write_marked_log

    path = worksheet(tmp_path)
    top, t_top = write_marked_log(tmp_path / "late.csv", 1.5)
    gap = round(t_top + 1.5, 2) - t_top
    assert main(["flights", str(path), "--add", str(tmp_path / "late.csv")]) == 0
    added = capsys.readouterr().out
    assert "  flight 1: ejection 1." in added and "s after the measured apogee" in added
    path.write_text(path.read_text(encoding="utf-8") + "\n[[flights]]\napogee_ft = 500.0\n"
                    "time_s = 5.0\nejection_time_s = 4.2\n", encoding="utf-8")
    assert main(["flights", str(path), "--add-tracking", "single", "--distance", "500",
                 "--elevation", "45"]) == 0
    capsys.readouterr()
    assert main(["flights", str(path)]) == 0
    out = capsys.readouterr().out
    assert "the delay against the measurement (near: within 0.5 s of the measured apogee)" in out
    assert f"(the log's apogee {top:.0f} ft at " in out
    assert "  flight 2: ejection 0.80 s before the measured apogee (the recorded apogee 500 ft " \
           "at 5.00 s)" in out
    assert "  flight 3: no ejection time (none recorded)" in out
    data = run_json(capsys, "flights", path)
    checks = data["ejection_checks"]
    assert [c["flight"] for c in checks] == [1, 2, 3]
    assert [c["verdict"] for c in checks] == ["after", "before", None]
    assert checks[0]["ejection_after_apogee_s"] == pytest.approx(gap, abs=0.1)
    assert checks[1]["ejection_after_apogee_s"] == pytest.approx(-0.8, abs=1e-9)
    assert [c["ejection_source"] for c in checks] == ["log", "recorded", None]
    assert len(data["flights"]) == 3  # the flights themselves as before


def test_the_listing_says_when_a_log_cannot_be_read(tmp_path, capsys, b6_flight):
    path = write_worksheet(tmp_path, tube="BT-20", empty=1.0, stages=(("B6-4", 1, None),),
                           extra='\n[[flights]]\napogee_ft = 300.0\nlog = "gone.csv"\n'
                                 '\n[[flights]]\napogee_ft = 300.0\nlog = "plain.csv"\n')
    write_log(tmp_path / "f.csv", b6_flight)
    text = (tmp_path / "f.csv").read_text(encoding="utf-8").split("\n", 1)[1]
    (tmp_path / "plain.csv").write_text("time,altitude\n" + text, encoding="utf-8")  # no unit
    assert main(["flights", str(path)]) == 0
    out = capsys.readouterr().out
    assert "2 flight(s)" in out
    assert "flight 1: its log cannot be read (" in out and "gone.csv: no such file" in out
    assert "flight 2: its log cannot be read (" in out and "give the units" in out
    # --units says what a log without one is in: the listing reads it then.
    checks = run_json(capsys, "flights", path, "--units", "ft")["ejection_checks"]
    assert "cannot be read" not in checks[1]["words"]
    assert checks[1]["apogee_ft"] == pytest.approx(b6_flight.apogee()[0], abs=3.0)


# --------------------------------------------------------------------------- notes and names


def test_a_note_longer_than_the_file_holds_is_refused_and_writes_nothing(tmp_path, capsys):
    """The file's schema reads a flight's note of at most 2,000 characters: a longer one is
    refused when it is added, not saved for the next read to refuse."""
    path = worksheet(tmp_path)
    before = path.read_bytes()
    err = run_error(capsys, "flights", path, "--add-tracking", "single", "--distance", "500",
                    "--elevation", "45", "--note", "n" * 2001)
    assert "note is longer than 2,000 characters (it has 2,001)" in err
    assert path.read_bytes() == before


def test_a_recorded_note_and_log_path_are_listed_with_their_controls_visible(tmp_path, capsys):
    note = "calm \x1b[31mred\x9b2J"
    path = write_worksheet(tmp_path, tube="BT-20", empty=1.0, stages=(("B6-4", 1, None),),
                           extra=f'\n[[flights]]\napogee_ft = 300.0\nnote = "{note}"\n'
                           .replace("\x1b", "\\u001b").replace("\x9b", "\\u009b"))
    assert main(["flights", str(path)]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out and "\x9b" not in out
    assert "calm \\x1b[31mred" in out


def test_a_log_path_with_a_c1_control_is_refused(tmp_path, capsys):
    path = write_worksheet(tmp_path, tube="BT-20", empty=1.0, stages=(("B6-4", 1, None),),
                           extra='\n[[flights]]\napogee_ft = 300.0\nlog = "a\\u009bb.csv"\n')
    err = run_error(capsys, "flights", path)
    assert "flights[1].log" in err and "no control characters" in err
