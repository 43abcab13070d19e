"""A quicker constructor for the solver's frozen dataclasses.

The ``__init__`` :mod:`dataclasses` writes for a frozen class sets each field
through ``object.__setattr__`` (a call per field, to step around the class's own
``__setattr__``, which refuses).  The solver builds some hundred such fields per
keystroke (the flier's checks, each stage's results, the results), and those
calls were a tenth of a solve.  :func:`direct_init` gives the class an
``__init__`` with the same signature and defaults that fills the new instance's
``__dict__`` in one update; everything else (frozen, ``__eq__``, ``__hash__``,
``__repr__``, :func:`dataclasses.replace`) is the dataclass's own.
"""

from __future__ import annotations

from dataclasses import MISSING, fields, is_dataclass

from tr10tui.worksheet.deferred import DeferredWords

__all__ = ["direct_init"]


def direct_init(cls):
    """Give frozen dataclass ``cls`` an ``__init__`` that fills ``__dict__`` at once.

    For classes whose fields are plain values or :class:`DeferredWords` (the
    field's value goes where the descriptor keeps it): no ``default_factory``,
    no ``__post_init__``, no ``InitVar``, no slots.

    Raises
    ------
    TypeError
        For a class outside those (checked when the class is defined).
    """
    if (not is_dataclass(cls) or hasattr(cls, "__post_init__") or "__slots__" in cls.__dict__
            or not cls.__dataclass_params__.frozen):
        raise TypeError(f"direct_init: {cls.__name__} is not a plain frozen dataclass")
    params, items, defaults = [], [], {}
    for f in fields(cls):
        if f.default_factory is not MISSING or not f.init or f.kw_only is True:
            raise TypeError(f"direct_init: {cls.__name__}.{f.name} is not a plain field")
        if f.default is MISSING:
            params.append(f.name)
        else:
            defaults[f"_default_{f.name}"] = f.default
            params.append(f"{f.name}=_default_{f.name}")
        slot = cls.__dict__.get(f.name)
        key = slot.slot if isinstance(slot, DeferredWords) else f.name
        items.append(f"{key!r}: {f.name}")
    source = (f"def __init__(self, {', '.join(params)}):\n"
              f"    self.__dict__.update({{{', '.join(items)}}})\n")
    namespace = dict(defaults)
    exec(source, namespace)  # noqa: S102  (built from the class's own field names only)
    init = namespace["__init__"]
    init.__qualname__ = f"{cls.__qualname__}.__init__"
    init.__doc__ = cls.__init__.__doc__
    init.__annotations__ = dict(cls.__init__.__annotations__)  # inspect.signature shows them
    cls.__init__ = init
    return cls
