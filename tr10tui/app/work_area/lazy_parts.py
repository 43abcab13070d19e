"""Component classes styled when they are first drawn, not when the widget is styled.

Textual styles each of a widget's component classes (an Input's cursor, placeholder,
selection and suggestion) as a node of its own every time it styles the widget: when it is
mounted, when it gains or loses focus, at a theme change.  The work area has thirteen entry
fields, so that is 52 extra nodes styled before the first frame, about a tenth of the start,
for parts most fields never show: only an empty field draws its placeholder, only the
focused one its cursor, and no field at start a selection or a suggestion.

:class:`LazyParts` makes a subclass whose parts are styled by the same stylesheet, in the
same way, but only when the widget asks for them (``get_component_styles``, which Input's
``render_line`` calls), and again after the widget is styled again.
"""

from textual.dom import DOMNode


class LazyParts:
    """A widget (a mixin, before the widget class) whose component classes are styled when
    first drawn.

    The subclass declares no component classes to Textual's stylesheet, so mounting and
    restyling it style none.  It keeps the names its bases declare (``PARTS``) and styles
    one on the first ``get_component_styles`` that names it, as Textual's stylesheet would
    have, with the same rules.
    """

    PARTS: frozenset[str] = frozenset()

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        cls.PARTS = cls.PARTS | cls._get_component_classes()
        # What ``inherit_component_classes=False`` is documented to do: Widget's
        # __init_subclass__ (Textual 8) does not pass that flag on to DOMNode's, which has
        # just set the attribute, so it is set here, after it.
        cls.COMPONENT_CLASSES = set()
        cls._inherit_component_classes = False
        cls._get_component_classes.cache_clear()

    def get_component_styles(self, *names: str):
        styles = self._component_styles
        for name in names:
            if name not in styles and name in self.PARTS and self.is_attached:
                # As Textual's Stylesheet._process_component_classes styles a part.
                node = DOMNode(classes=name)
                node._attach(self)
                self.app.stylesheet.apply(node, animate=False)
                styles[name] = node.styles
        return super().get_component_styles(*names)

    def notify_style_update(self) -> None:
        # Textual calls this each time it styles the widget (its classes, its focus, a
        # theme: every node is styled again at a change of theme), where it would style
        # the parts too.  They are styled again when next drawn.
        self._component_styles.clear()
        super().notify_style_update()
