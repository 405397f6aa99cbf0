"""How the window's code is put together: no object reads another's underscore attributes, no
helper or panel is handed the window, and the panels' table is the one list of panels."""
import ast
import pathlib

APP = pathlib.Path(__file__).resolve().parent.parent / "app"
ASSEMBLERS = {"window.py", "main.py"}         # the window itself, and the program that makes it
MEASURING = APP / "lab"                       # the tools that measure the window drive it whole


def _sources():
    for path in sorted(APP.rglob("*.py")):
        yield path, ast.parse(path.read_text(encoding="utf-8"), str(path))


def test_no_object_reads_another_objects_underscore_attributes():
    reach_ins = []
    for path, tree in _sources():
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__")):
                continue
            owner = node.value
            if isinstance(owner, ast.Name) and owner.id in ("self", "cls"):
                continue
            if isinstance(owner, ast.Call) and isinstance(owner.func, ast.Name) and owner.func.id == "super":
                continue
            reach_ins.append(f"{path.relative_to(APP.parent)}:{node.lineno}: {ast.unparse(node)}")
    assert reach_ins == []


def test_no_helper_or_panel_is_handed_the_window():
    handed = []
    for path, tree in _sources():
        if path.name in ASSEMBLERS or MEASURING in path.parents:
            continue
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.Lambda)):
                names = [a.arg for a in node.args.args + node.args.kwonlyargs]
                if "window" in names:
                    handed.append(f"{path.relative_to(APP.parent)}:{node.lineno}")
            if isinstance(node, ast.Assign) and any(isinstance(t, ast.Attribute) and t.attr == "window"
                                                    for t in node.targets):
                handed.append(f"{path.relative_to(APP.parent)}:{node.lineno}: keeps a window")
    assert handed == []


def test_the_view_choices_are_the_tables_panels():
    from rayscope.app.main import VIEWS
    from rayscope.app.panels import PANELS
    assert VIEWS == tuple(p.name for p in PANELS if p.view)
    assert len({p.name for p in PANELS}) == len(PANELS)

