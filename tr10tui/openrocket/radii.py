"""The outer chain of a design and its automatic ("auto") radii.

The outer chain is the rocket's axial line of nose cones, transitions and body
tubes, across stages, front to back; the reference diameter for C_D and the
body tubes' diameters come from it.

Automatic ("auto") radii
------------------------
OpenRocket lets a body tube take its radius from its neighbours
(``<radius>auto</radius>``; version 1.10 also writes the value it had when
saved, ``auto 0.0125``).  OpenRocket's ``BodyTube.getAutoOuterRadius`` looks
first at the previous component of the rocket's outer chain (nose cones,
transitions and body tubes, across stages, front to back), using the radius of
its aft end; a body tube that is itself automatic passes the search on to its
own previous component.  If nothing ahead gives a radius it looks behind, at
the fore end of the next components in the same way.  This reader does the
same along the chain it read; a transition or nose cone whose end is itself
automatic stops the search in that direction.  When neither direction gives a
radius, the value saved after ``auto`` is used (and said in a note); without
one the tube's diameter is unknown (``None``, with a note).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

from tr10tui.openrocket.design import OrkBodyTube
from tr10tui.openrocket.elements import Context, clean, is_true, text_of
from tr10tui.records import record

__all__ = ["OUTER_CHAIN", "OuterPart", "read_outer_part", "resolve_chain"]

#: Components of the outer (axial) chain, whose radii "auto" values inherit.
OUTER_CHAIN = ("nosecone", "transition", "bodytube")


@record
class OuterPart:
    """An outer-chain component while radii are being resolved."""

    kind: str
    name: str
    fore: float | None
    aft: float | None
    fore_auto: bool
    aft_auto: bool
    saved: float | None
    length: float | None
    stage: int


def _auto_value(ctx: Context, elem: ET.Element | None, where: str, *,
                required: bool = False) -> tuple[float | None, bool, float | None]:
    """(value, auto, saved): a radius element that may read "auto" or "auto 0.0125".

    An element left empty (``<radius></radius>``) or absent is no radius: None,
    refused ("is missing") when ``required`` (a body tube's one radius).
    """
    if elem is None or elem.text is None or not elem.text.strip():
        if required:
            ctx.fail(where, "is missing (empty): give the radius in metres, or auto")
        return None, False, None
    text = elem.text.strip()
    if text.lower().startswith("auto"):
        rest = text[4:].strip()
        saved = None
        if rest:
            try:
                saved = float(rest)
            except ValueError:
                ctx.fail(where, "reads 'auto' followed by something that is not a number")
            if not math.isfinite(saved) or saved < 0:
                ctx.fail(where, "reads 'auto' with a value that is not a finite length")
        return None, True, saved
    return ctx.number(elem, where, non_negative=True), False, None


def read_outer_part(ctx: Context, elem: ET.Element, where: str, stage: int) -> OuterPart:
    """A nose cone, transition or body tube: its name, length [m] and end radii [m] as written."""
    kind = elem.tag
    name = clean(text_of(elem.find("name")), kind)
    length = ctx.number(elem.find("length"), f"{where} <length>")
    if kind == "bodytube":
        r, auto, saved = _auto_value(ctx, elem.find("radius"), f"{where} <radius>",
                                     required=True)
        return OuterPart(kind, name, r, r, auto, auto, saved, length, stage)
    fore, fore_auto, fore_saved = (None, False, None)
    if kind == "transition":
        fore, fore_auto, fore_saved = _auto_value(ctx, elem.find("foreradius"), f"{where} <foreradius>")
    aft, aft_auto, aft_saved = _auto_value(ctx, elem.find("aftradius"), f"{where} <aftradius>")
    if kind == "nosecone":
        fore, fore_auto = 0.0, False
        if is_true(text_of(elem.find("isflipped"))):  # a tail cone: its base faces forward
            fore, fore_auto, aft, aft_auto = aft, aft_auto, 0.0, False
    return OuterPart(kind, name, fore, aft, fore_auto, aft_auto, fore_saved or aft_saved, length, stage)


def resolve_chain(chain: list[OuterPart], notes: list[str]):
    """Body tubes with their diameters, and every chain member's (fore, aft) radius [m].

    Body tubes first (see the module docstring); then a transition's or nose
    cone's automatic end takes the radius of the neighbour it faces (ahead for
    the fore end, behind for the aft end), or the value OpenRocket saved.
    """
    tubes = {}
    for i, sym in enumerate(chain):
        if sym.kind != "bodytube":
            continue
        if not sym.fore_auto:
            tubes[i] = OrkBodyTube(sym.name, 2 * sym.fore, False, "given", sym.length)
            continue
        radius = _look(chain, i, -1)
        if radius is None:
            radius = _look(chain, i, +1)
        if radius is not None:
            if sym.saved is not None and abs(sym.saved - radius) > 1e-9 * max(1.0, radius):
                notes.append(f"body tube '{sym.name}': its automatic radius inherits "
                             f"{radius * 1000:.3f} mm from its neighbours, while the file saved "
                             f"{sym.saved * 1000:.3f} mm; the inherited value is used, as OpenRocket does")
            tubes[i] = OrkBodyTube(sym.name, 2 * radius, True, "inherited", sym.length)
        elif sym.saved is not None:
            notes.append(f"body tube '{sym.name}': automatic radius with no neighbour to inherit "
                         f"from; the {sym.saved * 1000:.3f} mm OpenRocket saved is used")
            tubes[i] = OrkBodyTube(sym.name, 2 * sym.saved, True, "saved", sym.length)
        else:
            notes.append(f"body tube '{sym.name}': automatic radius with no neighbour to inherit "
                         "from and no saved value: its diameter is unknown")
            tubes[i] = OrkBodyTube(sym.name, None, True, "unknown", sym.length)

    def end_of(j: int, side: str) -> float | None:
        if not 0 <= j < len(chain):
            return None
        if j in tubes:
            d = tubes[j].outer_diameter_m
            return None if d is None else d / 2
        other = chain[j]
        auto = other.aft_auto if side == "aft" else other.fore_auto
        return None if auto else (other.aft if side == "aft" else other.fore)

    ends = []
    for i, sym in enumerate(chain):
        if i in tubes:
            r = end_of(i, "fore")
            ends.append((r, r))
            continue
        fore = end_of(i - 1, "aft") if sym.fore_auto else sym.fore
        aft = end_of(i + 1, "fore") if sym.aft_auto else sym.aft
        if sym.fore_auto and fore is None:
            fore = sym.saved
        if sym.aft_auto and aft is None:
            aft = sym.saved
        ends.append((fore, aft))
    return tubes, ends


def _look(chain: list[OuterPart], i: int, step: int) -> float | None:
    """The radius the neighbours give, looking ahead (step -1) or behind (+1); bounded by the chain."""
    j = i + step
    while 0 <= j < len(chain):
        other = chain[j]
        if other.kind == "bodytube":
            if not other.fore_auto:
                return other.fore
        elif step < 0:
            return None if other.aft_auto else other.aft
        else:
            return None if other.fore_auto else other.fore
        j += step
    return None
