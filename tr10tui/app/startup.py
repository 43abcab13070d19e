"""The workbook's start-up: Python's cyclic garbage collector waits until the first frame.

Starting the workbook makes some 30,000 objects (modules, classes, widgets, styles), nearly
all of which live as long as the app.  While they are made, the collector runs again and
again (about 145 times before the first frame, one a full collection of every object),
looking for garbage that is not there: about 40 ms of CPU before the first frame against 12
for a bare Textual app (measured with ``gc.callbacks``; /work/shared/performance.md §3 and
tests/benchmarks/bench_app.py measure the start).  So the collector is paused while the app
is imported and made (:func:`paused_collection`, in :func:`tr10tui.app.make_app`) and from
the app's Load event until the whole work area is on screen, just after its first frame
(:func:`pause_collection`, :func:`resume_collection`, called by the
app and the work area; the app resumes it on unmounting too, should it quit before); it
runs as usual from then on.

When the work area is up, the objects the start made are frozen (:func:`gc.freeze`) as the
collector resumes: nearly all of them live as long as the app, so no later collection need
look at them again.  Otherwise the first full collection after the start looked through all
86,000 of them (~25 ms, delaying the first complete frame).  The cost: what the start made
and later drops (its garbage, some 2,600 objects, a few hundred kB; a stage editor removed
later, the first solution) is not collected until the app ends.  The app thaws them then
(:func:`thaw`), so a process that runs the workbook again (the tests) loses nothing.  If
someone else froze objects already, nothing is frozen here (and so nothing of theirs thawed).

A collector paused by someone else (``gc.isenabled()`` false) is left as it is.
"""

import gc
from contextlib import contextmanager

_paused = False
_frozen = False


def pause_collection() -> None:
    """Pause the cyclic garbage collector, if it runs, until :func:`resume_collection`."""
    global _paused
    if gc.isenabled():
        gc.disable()
        _paused = True


def resume_collection(*, freeze: bool = False) -> None:
    """Let the collector run again, if :func:`pause_collection` paused it (else nothing);
    ``freeze``: leave every object made so far out of all later collections."""
    global _paused, _frozen
    if _paused:
        _paused = False
        if freeze and gc.get_freeze_count() == 0:
            gc.freeze()
            _frozen = True
        gc.enable()


def thaw() -> None:
    """Let the collector look at the objects :func:`resume_collection` froze (else nothing)."""
    global _frozen
    if _frozen:
        _frozen = False
        gc.unfreeze()


@contextmanager
def paused_collection():
    """The collector paused inside the ``with`` block (as it was after it, whatever happens)."""
    was_paused = _paused
    pause_collection()
    try:
        yield
    finally:
        if not was_paused:
            resume_collection()
