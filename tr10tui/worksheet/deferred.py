"""Words written when first read: a sentence field of a dataclass that may wait.

The solver re-solves on every keystroke, and most of its sentences (a verdict's
message, the flier's checks that passed) are never read before the next
keystroke replaces them.  A :class:`DeferredWords` field holds either the
sentence or a function of no arguments that writes it; the function is called
once, when the field is first read, and its sentence kept.  Reading the field
always gives the sentence: nothing outside the class can tell the difference.
"""

from __future__ import annotations

__all__ = ["DeferredWords"]


class DeferredWords:
    """A data descriptor for a ``str`` field of a (frozen or plain) dataclass.

    Assign (or pass to the constructor) a ``str``, or a callable of no arguments
    that returns one.  The field has no default: the dataclass treats it as a
    required field (``__get__`` on the class raises AttributeError, as
    :mod:`dataclasses` documents for descriptor fields).  A write keeps its
    value in the instance's ``__dict__`` under ``_`` + the field's name, so a
    frozen dataclass's constructor can set it once and nothing after.

    A copy shares the writer, which must therefore depend only on values that
    do not change (the solver's writers read numbers and frozen inputs).
    """

    def __set_name__(self, owner, name: str) -> None:
        self.name = name
        self.slot = "_" + name

    def __get__(self, obj, owner=None) -> str:
        if obj is None:
            raise AttributeError(self.name)
        value = obj.__dict__[self.slot]
        if callable(value):  # a str is not
            value = obj.__dict__[self.slot] = value()
        return value

    def __set__(self, obj, value) -> None:
        obj.__dict__[self.slot] = value
