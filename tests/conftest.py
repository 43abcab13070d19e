"""Shared fixtures and markers of the test suite.

Paths come from :mod:`tests.helpers.paths`; the helpers under ``tests/helpers``
are imported as ``tests.helpers.<name>``.  Every test under ``tests/app/`` is
marked ``tui`` (it starts a Textual app), so ``pytest -m "not tui"`` runs the
headless suite alone.
"""

import sys
from pathlib import Path

import pytest

from tests.helpers.paths import DATA, SAMPLE, WORKSHEETS

# pytest rewrites each test module's asserts as it imports it (about 3 s of CPU per worker
# for this suite) and keeps the result in __pycache__, as Python keeps any module's
# bytecode; with PYTHONDONTWRITEBYTECODE set (some machines set it) it would redo that at
# every run.  So the test run writes bytecode whatever that says, for every module it
# imports from here on (the tests, tr10tui, its libraries where their folders are
# writable), as Python does by default.  A first run in a clone still compiles once.
sys.dont_write_bytecode = False

_APP_TESTS = Path(__file__).resolve().parent / "app"


def pytest_collection_modifyitems(items):
    for item in items:
        if _APP_TESTS in Path(str(item.fspath)).resolve().parents:
            item.add_marker(pytest.mark.tui)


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
