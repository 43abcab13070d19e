"""The bundled examples: found at run time, shipped as package data identical to worksheets/."""


from tests.helpers.paths import ROOT
from tr10tui import examples
from tr10tui.worksheet import load

REPO = ROOT


def test_the_package_copies_are_identical_to_worksheets():
    source = {p.name: p.read_bytes() for p in (REPO / "worksheets").glob("*.toml")}
    shipped = {p.name: p.read_bytes() for p in examples.package_folder().glob("*.toml")}
    assert source, "no worksheets/ in the source tree"
    assert sorted(shipped) == sorted(source), "copy worksheets/*.toml to tr10tui/examples/"
    for name, data in source.items():
        assert shipped[name] == data, f"tr10tui/examples/{name} differs from worksheets/{name}"


def test_examples_are_found_in_a_source_tree_and_all_load():
    assert examples.source_folder() == REPO / "worksheets"
    assert examples.folder() == REPO / "worksheets"
    found = examples.examples()
    assert found[0].name == "sample-problem.toml" and found[0].title == "Sample problem"
    assert examples.sample_path() == REPO / "worksheets" / "sample-problem.toml"
    for example in found:
        assert load(example.path).title == example.title


def test_without_a_source_tree_the_package_copies_are_used(monkeypatch):
    monkeypatch.setattr(examples, "source_folder", lambda: None)
    assert examples.folder() == examples.package_folder()
    names = [e.name for e in examples.examples()]
    assert names[0] == "sample-problem.toml" and "astron-alpha.toml" in names
    assert examples.sample_path().parent == examples.package_folder()


def test_a_new_worksheet_is_the_bundled_sample_file_exactly():
    """The start does not parse the sample file (tr10tui.app.session.new_worksheet): this is
    what keeps the sample problem in memory and the file saying the same thing."""
    import tomllib

    from tr10tui.app.session import new_worksheet

    ws, origin = new_worksheet()
    path = examples.sample_path()
    assert origin == path.name == "sample-problem.toml"
    loaded = load(path)
    assert ws == loaded  # every input and every reading, as the file reader gives them
    assert ws.diameter_in is None and loaded.diameter_in is None  # the tube's diameter
    assert ws.source_text == loaded.source_text == path.read_text(encoding="utf-8")
    # And against the file's own TOML, read here.
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    assert (ws.title, ws.motor_data) == (data["title"], data["motor_data"])
    assert {k: getattr(ws, k) for k in data["rocket"]} == data["rocket"]
    assert [(s.motor, s.count) for s in ws.stages] == [(s["motor"], s["count"]) for s in data["stage"]]
    assert ws.report == data["report"]


def test_a_sample_file_edited_to_say_something_else_is_not_saved_from(tmp_path, monkeypatch):
    """A new worksheet keeps the sample file's text unread; its first save reads it, and if
    the file says something else than the sample problem, the save does not start from it."""
    from tr10tui.app.session import Session
    from tr10tui.worksheet import sample_problem

    edited = tmp_path / "sample-problem.toml"
    text = examples.sample_path().read_text(encoding="utf-8")
    edited.write_text(text.replace("empty_weight_oz = 0.43", "empty_weight_oz = 0.5")
                      + "# a note the edit added\n", encoding="utf-8")
    monkeypatch.setattr(examples, "sample_path", lambda: edited)
    session = Session.new()
    assert session.worksheet == sample_problem() and session.unread_text
    session.write(tmp_path / "mine.toml")
    saved = (tmp_path / "mine.toml").read_text(encoding="utf-8")
    assert "a note the edit added" not in saved  # written afresh, not from the edited text
    assert load(tmp_path / "mine.toml") == sample_problem()

    # The bundled file, unedited: the save starts from its text, its comment kept.
    monkeypatch.undo()
    session = Session.new()
    session.write(tmp_path / "again.toml")
    assert "# the report's 1970s motor figures" in (tmp_path / "again.toml").read_text()
