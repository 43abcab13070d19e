"""Text from files, made safe to show: control characters visible, long text cut, escaped.

A worksheet's title, a motor file's designation, a log's notes or a path as a
user wrote it may hold anything: a newline (which would split a one-line error
in two), an escape sequence (which a terminal would obey: colours, a cleared
screen, a changed window title), a right-to-left override (which reverses what
follows), or twenty megabytes.  Everything shown from such text goes through
:func:`visible` first, or through :func:`markdown_escape` / :func:`html_escape`
for those formats.

What :func:`visible` changes (and nothing else):

* the C0 controls, DEL and the C1 controls (U+0000-U+001F, U+007F-U+009F):
  ``\\n``, ``\\r``, ``\\t`` as those two-character escapes, the others as
  ``\\xNN`` (ESC is ``\\x1b``);
* the line and paragraph separators U+2028, U+2029, the bidirectional controls
  (U+061C, U+200E, U+200F, U+202A-U+202E, U+2066-U+2069), the byte-order mark
  / zero-width no-break space U+FEFF, and lone surrogates (as left by
  ``surrogateescape`` decoding): as ``\\uNNNN``;
* text longer than ``limit`` characters: cut, with ``…`` and the whole
  length in words, ``"… (20,000,000 characters)"``.

A backslash is left as it is (a Windows path stays legible), so the result is
for reading, not for turning back into the original.  The work done is bounded
by ``limit``, never by the length of ``text``.

Standard library only: the bottom layer of the package, importable from
anywhere.
"""

from __future__ import annotations

__all__ = ["DEFAULT_LIMIT", "html_escape", "is_control", "markdown_escape", "visible"]

#: Most characters :func:`visible` keeps by default [characters].
DEFAULT_LIMIT = 200

_NAMED = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}
_FORMAT_CONTROLS = frozenset(
    [0x061C, 0x200E, 0x200F, 0x2028, 0x2029, 0xFEFF, *range(0x202A, 0x202F),
     *range(0x2066, 0x206A)]
)
# Every ASCII punctuation character CommonMark lets a backslash escape.
_MARKDOWN_SPECIAL = frozenset("\\`*_{}[]<>()#+-.!|~&\"'$%,/:;=?@^")


def is_control(ch: str) -> bool:
    """True for a C0 control, DEL or a C1 control (U+0000-U+001F, U+007F-U+009F)."""
    code = ord(ch)
    return code < 0x20 or 0x7F <= code <= 0x9F


def _shown(ch: str) -> str:
    """One character as :func:`visible` shows it."""
    code = ord(ch)
    if is_control(ch):
        return _NAMED.get(ch) or f"\\x{code:02x}"
    if code in _FORMAT_CONTROLS or 0xD800 <= code <= 0xDFFF:
        return f"\\u{code:04x}"
    return ch


def visible(text, limit: int | None = DEFAULT_LIMIT) -> str:
    """``text`` with its control characters made visible, and cut to ``limit`` characters.

    Parameters
    ----------
    text : str
        Any text (anything else is shown by its ``str()``).
    limit : int or None
        Most characters of the result before the ``…`` and the length; None
        for no cut (only for text already known to be short).

    Returns
    -------
    str
        One line: no newline, no escape character, no control character.

    Examples
    --------
    >>> visible("Alpha\\x1b[2J\\nIII")
    'Alpha\\\\x1b[2J\\\\nIII'
    >>> visible("x" * 1000, limit=5)
    'xxxxx… (1,000 characters)'
    """
    if not isinstance(text, str):
        text = str(text)
    head = text if limit is None else text[: max(0, limit)]
    cut = len(head) < len(text)
    pieces = []
    used = 0
    for ch in head:
        shown = _shown(ch)
        if limit is not None and used + len(shown) > limit:
            cut = True
            break
        pieces.append(shown)
        used += len(shown)
    out = "".join(pieces)
    return f"{out}… ({len(text):,} characters)" if cut else out


def markdown_escape(text, limit: int | None = DEFAULT_LIMIT) -> str:
    """:func:`visible` text, with every Markdown-special character backslash-escaped.

    The result shows as the text itself in any CommonMark renderer: no
    emphasis, link, heading, list, table cell break (``|``), HTML tag or
    entity can come out of it, nor an indented code block: the leading spaces, which a
    paragraph would trim anyway, are left out (four of them start a code block).
    """
    shown = visible(text, limit).lstrip(" ")
    return "".join(f"\\{ch}" if ch in _MARKDOWN_SPECIAL else ch for ch in shown)


def html_escape(text, limit: int | None = DEFAULT_LIMIT) -> str:
    """:func:`visible` text, escaped for HTML (``& < > " '``): safe in an element or attribute."""
    import html  # here, not at the top: the workbook's start has no HTML to write

    return html.escape(visible(text, limit), quote=True)
