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



# What a widget shows is never read back to learn the window's state: the choices and toggles
# hold their state (Antialiasing.value, ImageDisplay.name, Methods' actions, Messages.text), and
# a sentence is never parsed for what it says.
READ_BACK = {"currentText", "currentMessage", "itemText", "iconText", "windowTitle", "toolTip", "statusTip"}
TEXT_OF_WIDGET = {"text", "toPlainText", "toHtml", "placeholderText"}
PARSING = {"int", "float", "match", "search", "findall", "fullmatch", "sub", "split", "startswith", "endswith",
           "partition", "index", "find"}


def _text_read(node):
    """node is a call of a widget's text getter: x.text(), x.toPlainText(), ..."""
    return isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr in TEXT_OF_WIDGET \
        and not node.args


def read_backs(tree):
    """The nodes of `tree` that read a widget's text back: a read-back getter, or a widget's text
    parsed (int(), a regular expression, startswith, a subscript, a comparison)."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr in READ_BACK:
            yield node
        elif isinstance(node, ast.Call):
            name = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", "")
            receiver = node.func.value if isinstance(node.func, ast.Attribute) else None
            if name in PARSING and (any(_text_read(a) for a in node.args) or _text_read(receiver)):
                yield node
        elif isinstance(node, ast.Subscript) and _text_read(node.value):
            yield node
        elif isinstance(node, ast.Compare) and any(_text_read(n) for n in [node.left, *node.comparators]):
            yield node


def test_no_widget_text_is_read_back_as_state():
    found = [f"{path.relative_to(APP.parent)}:{node.lineno}: {ast.unparse(node)}"
             for path, tree in _sources() if MEASURING not in path.parents for node in read_backs(tree)]
    assert found == []


def test_the_read_back_rule_sees_what_it_forbids():
    """The rule catches the forms it names (so that an empty list above means something)."""
    for sample in ["level = int(self.combo.currentText()[0])", "if label.text().startswith('Renderer'):\n    pass",
                   "n = float(self.field.text())", "x = self.edit.text()[0]", "ok = bar.currentMessage() == ''",
                   "m = re.search('= (.*)', self.board.toPlainText())", "same = self.label.text() == 'off'"]:
        assert list(read_backs(ast.parse(sample))), sample
    assert not list(read_backs(ast.parse("self.label.setText(text)\npath = self.edit.text().strip()")))
