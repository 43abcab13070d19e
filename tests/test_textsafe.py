"""tr10tui.textsafe: text from files made safe to show (visible, Markdown, HTML).

Expected strings are written out by hand from the module's stated rules; the
Markdown and HTML escapes are checked by rendering them with independent parsers
(markdown-it-py, which rich depends on, in CommonMark mode; the standard
library's html.parser).
"""

import html
import re
import time
from html.parser import HTMLParser

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from markdown_it import MarkdownIt

from tr10tui.textsafe import html_escape, markdown_escape, visible

CONTROL = re.compile("[\x00-\x1f\x7f-\x9f\u061c\u200e\u200f\u2028-\u202e\u2066-\u2069\ufeff"
                     "\ud800-\udfff]")
TEXT = st.text(alphabet=st.characters(codec=None), max_size=60)


@pytest.mark.parametrize("text, shown", [
    ("Alpha III", "Alpha III"),
    ("a\nb", "a\\nb"),
    ("a\r\nb\tc", "a\\r\\nb\\tc"),
    ("\x1b[2J", "\\x1b[2J"),
    ("\x00\x07\x7f", "\\x00\\x07\\x7f"),
    ("\x9b31m", "\\x9b31m"),  # the one-byte CSI of C1
    ("abc\u202edef", "abc\\u202edef"),  # right-to-left override
    ("line\u2028sep", "line\\u2028sep"),
    ("\ufeffBOM", "\\ufeffBOM"),
    ("x\udcff", "x\\udcff"),  # a lone surrogate (surrogateescape)
    ("é 火箭 🚀 C:\\rockets", "é 火箭 🚀 C:\\rockets"),  # printable text and backslashes stay
])
def test_visible_shows_control_characters_as_escapes(text, shown):
    assert visible(text) == shown


def test_long_text_is_cut_with_its_length_said():
    assert visible("x" * 1000, limit=5) == "xxxxx… (1,000 characters)"
    assert visible("\x1b" * 10, limit=9) == "\\x1b\\x1b… (10 characters)"  # no escape cut in two
    assert visible("short", limit=5) == "short"
    assert visible("x" * 300) == "x" * 200 + "… (300 characters)"  # the default limit
    assert visible("x" * 300, limit=None) == "x" * 300


def test_the_work_is_bounded_by_the_limit_not_the_text():
    title = "Alpha \x1b[2J\n" * 2_000_000  # 11 characters, 2 million times
    start = time.perf_counter()
    shown = visible(title, limit=80)
    assert time.perf_counter() - start < 0.05
    assert shown.endswith("… (22,000,000 characters)")


@settings(max_examples=200, deadline=None)
@given(TEXT, st.integers(min_value=0, max_value=50))
def test_visible_is_one_line_without_control_characters(text, limit):
    shown = visible(text, limit=limit)
    assert not CONTROL.search(shown)
    assert len(shown) <= limit + len(f"… ({len(text):,} characters)")
    if len(text) <= limit and not CONTROL.search(text):
        assert shown == text


def test_visible_shows_what_is_not_text():
    assert visible(12.5) == "12.5" and visible(None) == "None"


def test_markdown_escape_by_hand():
    assert markdown_escape("*a* _b_ `c`") == "\\*a\\* \\_b\\_ \\`c\\`"
    assert markdown_escape("[x](y) <b> | #") == "\\[x\\]\\(y\\) \\<b\\> \\| \\#"
    assert markdown_escape("a\nb") == "a\\\\nb"  # the newline's escape, its backslash escaped


class _Tags(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tags, self.data = [], []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)

    def handle_data(self, data):
        self.data.append(data)


def _rendered(markdown: str) -> _Tags:
    parser = _Tags()
    parser.feed(MarkdownIt("commonmark").render(markdown))
    return parser


@settings(max_examples=200, deadline=None)
@given(TEXT)
@example("    0")  # four spaces start an indented code block
def test_markdown_escape_renders_as_the_text_itself(text):
    shown = visible(text)
    parsed = _rendered(markdown_escape(text))
    assert set(parsed.tags) <= {"p"}  # no emphasis, link, heading, list, code, HTML
    rendered = html.unescape("".join(parsed.data)).strip()
    # a paragraph's outer blanks are trimmed (markdown-it trims Unicode ones too)
    assert rendered == shown.strip() or not shown.strip()


@settings(max_examples=200, deadline=None)
@given(TEXT)
def test_html_escape_is_data_only(text):
    escaped = html_escape(text)
    parser = _Tags()
    parser.feed(f"<p title=\"{escaped}\">{escaped}</p>")
    parser.close()
    assert parser.tags == ["p"]
    assert html.unescape(escaped) == visible(text)
    assert "".join(parser.data) == visible(text)
