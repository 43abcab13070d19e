"""The start-up's pause of the garbage collector (tr10tui.app.startup): paused and resumed
only by the workbook, never left paused, and a collector paused by someone else left so."""

import gc

import pytest

from tr10tui.app import startup


@pytest.fixture
def collector():
    was = gc.isenabled()
    gc.enable()
    yield
    startup.resume_collection()
    (gc.enable if was else gc.disable)()


def test_pause_and_resume(collector):
    startup.pause_collection()
    assert not gc.isenabled()
    startup.pause_collection()  # twice: still one pause
    startup.resume_collection()
    assert gc.isenabled()
    startup.resume_collection()  # nothing paused: nothing to do
    assert gc.isenabled()


def test_the_block_resumes_even_when_it_fails(collector):
    with pytest.raises(ValueError), startup.paused_collection():
        assert not gc.isenabled()
        raise ValueError
    assert gc.isenabled()
    # Inside a pause of the app's own, the block leaves it paused for the app to resume.
    startup.pause_collection()
    with startup.paused_collection():
        pass
    assert not gc.isenabled()
    startup.resume_collection()
    assert gc.isenabled()


def test_a_collector_paused_by_someone_else_stays_paused(collector):
    gc.disable()
    startup.pause_collection()
    startup.resume_collection()
    with startup.paused_collection():
        pass
    assert not gc.isenabled()
