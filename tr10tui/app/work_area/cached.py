"""A Static that costs nothing when what it shows is unchanged, and no layout when its size
stays; and :class:`StyledWhenMounted`, for widgets that get classes before they are mounted."""

from textual.content import Content
from textual.widgets import Static


class StyledWhenMounted:
    """A widget not restyled for a class it gets before it is in the DOM (a mixin).

    Textual styles a node and all its parts again at each class it gains or loses, even
    while the node is not mounted yet: an Input made ``compact`` loses, then gains,
    ``-textual-compact``, then gains ``-valid`` at its first validation (five nodes styled
    three times), and a field marked ``-unused`` before it is shown is styled for nothing.
    A node is styled with the classes it has when it is mounted, so until then a class
    change asks for nothing.
    """

    def update_node_styles(self, animate: bool = True) -> None:
        if self._parent is not None:  # in the DOM (mounting or mounted)
            super().update_node_styles(animate)  # type: ignore[misc]


class CachedStatic(StyledWhenMounted, Static):
    """A Static that skips updates that change nothing, and layout when its size stays.

    Every keystroke updates a dozen of these; a layout pass of the whole work
    area costs far more than painting, so it is asked for only when the number
    of lines changes or a line may no longer fit (and so wrap differently).
    Empty, it takes no room (``hide_empty``) or one blank line.
    """

    def __init__(self, content: Content | str = "", *args, hide_empty: bool = True, **kwargs):
        super().__init__(content, *args, **kwargs)
        # What it was made with counts as shown: showing it again costs nothing.
        self._shown = _key(content)
        self._shape: int | None = None
        self._hide_empty = hide_empty
        if hide_empty and not (content.plain if isinstance(content, Content) else content):
            self.display = False

    def show(self, content: Content | str) -> None:
        plain = content.plain if isinstance(content, Content) else content
        key = _key(content)
        if key == self._shown:
            return
        self._shown = key
        # The width the last layout gave (no look-up in the screen's map, which costs a
        # rebuild of the whole map for a widget below the fold).
        width = self.outer_size.width - self.styles.gutter.width
        # The height the text takes, wrapped as the Static will wrap it.
        if not plain and not self._hide_empty:
            height = 1
        else:
            height = len(Content(plain).wrap(width)) if width > 0 and plain else None
        same_size = height is not None and height == self._shape and self.display
        self._shape = height
        self.update(content, layout=not same_size)
        if self._hide_empty:
            self.display = bool(plain)


def _key(content: Content | str) -> str:
    """What tells two contents apart: the text, and for a Content its styles too."""
    return content.plain + repr(content.spans) if isinstance(content, Content) else content
