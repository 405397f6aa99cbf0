"""The core knows nothing of Qt: no module under core/ imports PySide6 (STYLE: the model never
imports the GUI toolkit). Checked on the source, so a lazy import inside a function counts too."""
import ast
import pathlib

CORE = pathlib.Path(__file__).parent.parent / "core"


def imported_modules(path):
    tree = ast.parse(path.read_text(), str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            yield node.module


def test_no_core_module_imports_qt():
    files = sorted(CORE.rglob("*.py"))
    assert len(files) > 20
    offenders = {str(p.relative_to(CORE)): m for p in files for m in imported_modules(p)
                 if m.split(".")[0] in ("PySide6", "shiboken6", "app")}
    assert offenders == {}
