"""Shared fixtures and markers of the test suite.

Paths come from :mod:`tests.helpers.paths`; the helpers under ``tests/helpers``
are imported as ``tests.helpers.<name>``.  Every test under ``tests/app/`` is
marked ``tui`` (it starts a Textual app), so ``pytest -m "not tui"`` runs the
headless suite alone.
"""

import os
import sys
from pathlib import Path

import pytest
from hypothesis import settings

from tests.helpers.paths import DATA, SAMPLE, WORKSHEETS

# pytest rewrites each test module's asserts as it imports it (about 3 s of CPU per worker
# for this suite) and keeps the result in __pycache__, as Python keeps any module's
# bytecode; with PYTHONDONTWRITEBYTECODE set (some machines set it) it would redo that at
# every run.  So the test run writes bytecode whatever that says, for every module it
# imports from here on (the tests, tr10tui, its libraries where their folders are
# writable), as Python does by default.  A first run in a clone still compiles once.
sys.dont_write_bytecode = False

# The property tests draw the same examples at every run (a run that passes passes again,
# on any machine); HYPOTHESIS_PROFILE=explore draws fresh ones each run, to look further.
settings.register_profile("repeatable", derandomize=True, database=None)
settings.register_profile("explore")
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "repeatable"))

_APP_TESTS = Path(__file__).resolve().parent / "app"


def pytest_collection_modifyitems(items):
    modules: dict[Path, list] = {}
    for item in items:
        path = Path(str(item.fspath)).resolve()
        if _APP_TESTS in path.parents:
            item.add_marker(pytest.mark.tui)
        modules.setdefault(path, []).append(item)
    items[:] = _spread(modules)


def _spread(modules: dict) -> list:
    """The tests module by module, the app's modules (a second or more a test; the others a
    few milliseconds) spread evenly among the rest, each module's tests kept together (and
    in order, so a module's fixtures are made once).  pytest-xdist's work stealing starts
    each worker on half of this list: both halves then hold a share of the app's tests,
    where in path order the first half held them all and finished seconds after the other.
    """
    app = [tests for path, tests in modules.items() if _APP_TESTS in path.parents]
    rest = [tests for path, tests in modules.items() if _APP_TESTS not in path.parents]
    if not app or not rest:
        return [item for tests in modules.values() for item in tests]
    # Each module at the fraction of its list it starts at; the app's centred in their slots.
    keyed = [((k + 0.5) / len(app), tests) for k, tests in enumerate(app)]
    keyed += [(k / len(rest), tests) for k, tests in enumerate(rest)]
    keyed.sort(key=lambda pair: pair[0])
    return [item for _, tests in keyed for item in tests]


@pytest.fixture(scope="session")
def worksheets_dir() -> Path:
    """The report's worked examples (``worksheets/``)."""
    return WORKSHEETS


@pytest.fixture(scope="session")
def data_dir() -> Path:
    """Test fixtures (``tests/data/``)."""
    return DATA


@pytest.fixture(scope="session")
def sample_path() -> Path:
    """The report's sample problem as a file."""
    return SAMPLE


@pytest.fixture(scope="session")
def sample_solution():
    """The report's sample problem, loaded and solved once per session (do not mutate)."""
    from tr10tui.worksheet import load, solve

    return solve(load(SAMPLE))
