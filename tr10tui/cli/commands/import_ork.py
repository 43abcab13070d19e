"""``tr10tui import-ork DESIGN.ork [-o FILE.toml|FOLDER] [--config N|NAME] [--json]``.

Turns an OpenRocket design's motor configurations into worksheets (see
:mod:`tr10tui.openrocket`).  ``-o`` names a file when one configuration is
written and a folder otherwise (the current folder by default; a missing folder
is made).  Every worksheet is checked to load with
:func:`tr10tui.worksheet.loads` before anything is written; a configuration
that cannot be a worksheet refuses the whole import, and nothing is written.
The design file itself is never written to.

The worksheet loader refuses tables it does not know, so the stored OpenRocket
results (the proposed ``[openrocket]`` table and ``[site] rod_length_ft``)
are written as a comment block after the worksheet, and returned by
``--json``.
"""

import os
from pathlib import Path

from tr10tui.cli.commands import BY_NAME
from tr10tui.cli.commands._common import print_json
from tr10tui.errors import InputError, WorksheetFileError
from tr10tui.files import write_text_atomic
from tr10tui.openrocket import design_to_worksheets, read_ork
from tr10tui.openrocket.as_worksheet import refusal, worksheet_name, worksheet_text
from tr10tui.openrocket.as_worksheet import safe as _safe
from tr10tui.openrocket.as_worksheet import wrap as _wrap

NAME = "import-ork"
HELP = BY_NAME[NAME].help


def add_arguments(parser) -> None:
    parser.add_argument("design", help="an OpenRocket design file (.ork)")
    parser.add_argument(
        "-o", "--output", metavar="FILE.toml|FOLDER",
        help="where to write: a .toml file when one configuration is written, else a folder "
             "(default: the current folder)")
    parser.add_argument(
        "--config", metavar="N|NAME",
        help="only this motor configuration: its number (1 = the first) or its name, "
             "e.g. C6-5 or '[C6-5]'")
    parser.add_argument("--json", action="store_true",
                        help="print a JSON list, one object per worksheet written")


def _targets(output: str | None, design, imported) -> list[Path]:
    """The file each worksheet goes to."""
    if output is not None and output.lower().endswith(".toml"):
        if len(imported) != 1:
            raise InputError(f"-o {output}: names one file, but {len(imported)} configurations are "
                             "imported: give a folder, or choose one with --config", "output")
        return [Path(output)]
    folder = Path(output) if output is not None else Path(".")
    names, out = set(), []
    for w in imported:
        name = worksheet_name(design, w).removesuffix(".toml")
        if name.lower() in names:
            name = f"{name}-{w.index}"
        names.add(name.lower())
        out.append(folder / f"{name}.toml")
    return out


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return a.resolve() == b.resolve()


def _check_target(target: Path, design_path: Path) -> None:
    if _same_file(target, design_path):
        raise InputError(f"{target}: is the OpenRocket design itself: refused, nothing written",
                         "output")
    if target.exists() and not target.is_file():
        raise InputError(f"{target}: exists and is not a regular file: refused, nothing written",
                         "output")
    folder = target.parent
    if folder.exists() and not folder.is_dir():
        raise InputError(f"{folder}: is not a folder: nothing written", "output")
    if not folder.exists() and not folder.parent.is_dir():
        raise InputError(f"{folder}: neither it nor its parent folder exists: nothing written",
                         "output")


def _write(target: Path, text: str) -> None:
    """Write atomically into ``target``'s folder (made if missing): a failure leaves no half file."""
    try:
        target.parent.mkdir(exist_ok=True)
    except OSError as err:
        raise WorksheetFileError(f"{target}: cannot write: {err.strerror or err}") from None
    write_text_atomic(target, text)


def summary(imported, target: Path) -> dict:
    """The ``--json`` object of one worksheet."""
    rocket = imported.data.get("rocket", {})
    stages = [{k: s[k] for k in ("motor", "count", "airframe_oz") if k in s}
              for s in imported.data.get("stage", [])]
    return {
        "config": imported.config_name,
        "config_index": imported.index,
        "config_id": imported.config_id,
        "worksheet": str(target),
        "title": imported.data.get("title"),
        "diameter_in": rocket.get("diameter_in"),
        "empty_weight_oz": rocket.get("empty_weight_oz"),
        "cd": rocket.get("cd"),
        "stages": stages,
        "site": dict(imported.data.get("site", {})),
        "simulation": imported.simulation,
        "notes": list(imported.notes),
        "openrocket": imported.openrocket,
    }


def run(args) -> int:
    design_path = Path(args.design)
    design = read_ork(design_path)
    imported = design_to_worksheets(design, args.config)
    refused = refusal(design_path, imported)
    if refused:
        raise InputError(f"{refused}; nothing written", "config")
    texts = [worksheet_text(w, design) for w in imported]
    targets = _targets(args.output, design, imported)
    for target in targets:
        _check_target(target, design_path)
    for target, text in zip(targets, texts, strict=True):
        _write(target, text)
    if args.json:
        print_json([summary(w, t) for w, t in zip(imported, targets, strict=True)], readable=True)
        return 0
    for w, target in zip(imported, targets, strict=True):
        rocket = w.data["rocket"]
        results = w.openrocket
        print(f"wrote {target}: {_safe(w.data['title'])}")
        line = (f"  diameter {rocket['diameter_in']:g} in, empty weight {rocket['empty_weight_oz']:g} "
                f"oz, C_D {rocket['cd']:g}; stages (first to fire first): "
                + ", ".join(f"{s['count']} × {s['motor']}" if s["count"] > 1 else s["motor"]
                            for s in w.data["stage"]))
        print(line)
        if "max_altitude_ft" in results:
            words = f"  OpenRocket ({_safe(results.get('simulation', ''))}): apogee " \
                    f"{results['max_altitude_ft']:g} ft"
            if "time_to_apogee_s" in results:
                words += f" at {results['time_to_apogee_s']:g} s"
            if "optimum_delay_s" in results:
                words += f", optimum delay {results['optimum_delay_s']:g} s"
            print(words)
        for note in w.notes:
            print("\n".join(_wrap(note, "  - ", "    ")))
    return 0
