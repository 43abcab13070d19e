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
    startup.thaw()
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


def test_the_start_is_frozen_when_the_collector_resumes_and_thawed_at_the_end(collector):
    startup.pause_collection()
    before = gc.get_freeze_count()
    made = [[n] for n in range(1000)]  # objects the collector tracks, made during the start
    probe = made[0]

    def looked_at() -> bool:  # among the objects the collector's generations hold
        return any(o is probe for o in gc.get_objects())

    assert looked_at()
    startup.resume_collection(freeze=True)
    assert gc.isenabled() and gc.get_freeze_count() >= before + len(made)
    assert not looked_at()  # frozen: no collection looks at it
    startup.thaw()
    assert gc.get_freeze_count() == 0 and looked_at()
    startup.thaw()  # nothing frozen: nothing to do
    assert gc.get_freeze_count() == 0


async def test_the_workbook_thaws_what_it_froze_when_it_ends():
    from tests.helpers.app import running, settle
    from tr10tui.app import make_app

    app = make_app()
    async with running(app, (100, 30)) as pilot:
        await settle(pilot)  # the whole work area is up: the start is frozen
        assert gc.isenabled() and gc.get_freeze_count() > 0
    assert gc.get_freeze_count() == 0


def test_objects_someone_else_froze_stay_frozen(collector):
    gc.freeze()  # as a host program might have done
    try:
        count = gc.get_freeze_count()
        startup.pause_collection()
        startup.resume_collection(freeze=True)
        startup.thaw()
        assert gc.isenabled() and gc.get_freeze_count() == count
    finally:
        gc.unfreeze()
