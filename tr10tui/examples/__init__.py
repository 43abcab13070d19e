"""The report's worked examples as worksheet files, found at run time.

The ``worksheets/`` folder of the source tree is the master copy.  A source
checkout or an editable install reads it directly; an installed wheel has no
such folder, so this package ships identical copies of the ``.toml`` files as
package data (a test keeps them identical).  :func:`folder` picks the first of
the two that exists.  No textual and no rich here.
"""

import tomllib
from functools import cache
from pathlib import Path

from tr10tui.records import record

#: The worksheet a new workbook starts from: the report's sample problem.
SAMPLE = "sample-problem.toml"

_PACKAGE_FOLDER = Path(__file__).resolve().parent


def source_folder() -> Path | None:
    """The source tree's ``worksheets/`` folder beside the package, if there is one."""
    candidate = _PACKAGE_FOLDER.parent.parent / "worksheets"
    return candidate if (candidate / SAMPLE).is_file() else None


def package_folder() -> Path:
    """The copies shipped inside the package."""
    return _PACKAGE_FOLDER


def folder() -> Path:
    """Where the bundled examples are read from: the source tree's, else the package's."""
    return source_folder() or package_folder()


@record(frozen=True)
class Example:
    """A bundled worksheet: its file and the title it gives itself."""

    path: Path
    title: str

    @property
    def name(self) -> str:
        return self.path.name


def paths() -> list[Path]:
    """Every bundled worksheet file, sample problem first, then by name."""
    found = sorted(folder().glob("*.toml"))
    return sorted(found, key=lambda p: (p.name != SAMPLE, p.name))


@cache
def _title(path: Path) -> str:
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError, UnicodeDecodeError):
        return path.stem
    title = data.get("title")
    return title if isinstance(title, str) and title.strip() else path.stem


def examples() -> list[Example]:
    """The bundled worksheets with their titles."""
    return [Example(p, _title(p)) for p in paths()]


def sample_path() -> Path | None:
    """The sample problem's file, or None if it is missing from the installation."""
    path = folder() / SAMPLE
    return path if path.is_file() else None
