"""The kernels' shape (issue 34): every function in core/render/kernels/ short enough to read
whole and with few enough arguments to call without counting them (the scene travels as one
record, records.PackedScene), and the specular power written in one place: light_term (phong.py),
which every kernel that shades calls, beside at most its bound. Read from the source with ast:
no kernel is compiled."""
import ast
from pathlib import Path

import pytest

KERNELS = Path(__file__).resolve().parents[1] / "core" / "render" / "kernels"
MAX_LINES = 80
MAX_ARGS = 12
MAX_POW_FUNCTIONS = 2            # the term and its bound


def functions():
    """(file name, function node) for every function of every kernel file, nested ones too."""
    for path in sorted(KERNELS.glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                yield path.name, node


def arguments(node):
    a = node.args
    return len(a.posonlyargs) + len(a.args) + len(a.kwonlyargs) + (a.vararg is not None) + (a.kwarg is not None)


def constant(node):
    """A literal number, signed or not (2.0 ** -54 is a constant, not a power to compute)."""
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        node = node.operand
    return isinstance(node, ast.Constant) and isinstance(node.value, (int, float))


def powers(node):
    """The places in a function that raise to a computed exponent: x ** n, x **= n, pow(), math.pow(), np.power()."""
    found = []
    for sub in ast.walk(node):
        if isinstance(sub, ast.BinOp) and isinstance(sub.op, ast.Pow) and not constant(sub.right):
            found.append(sub)
        elif isinstance(sub, ast.AugAssign) and isinstance(sub.op, ast.Pow) and not constant(sub.value):
            found.append(sub)
        elif isinstance(sub, ast.Call):
            f = sub.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None
            if name in ("pow", "power", "float_power"):
                found.append(sub)
    return found


def test_the_kernel_files_are_found():
    names = {name for name, _ in functions()}
    assert {"trace.py", "shading.py", "phong.py", "render.py", "relight.py"} <= names


@pytest.mark.parametrize("name,node", [pytest.param(n, f, id=f"{n}:{f.name}") for n, f in functions()])
def test_no_function_is_too_long_or_takes_too_many_arguments(name, node):
    lines = node.end_lineno - node.lineno + 1           # from `def` to its last line, decorators left out
    assert lines <= MAX_LINES, f"{name}:{node.lineno} {node.name} has {lines} lines (at most {MAX_LINES})"
    assert arguments(node) <= MAX_ARGS, \
        f"{name}:{node.lineno} {node.name} takes {arguments(node)} arguments (at most {MAX_ARGS})"


def test_the_specular_power_is_written_once():
    where = [(name, node.name) for name, node in functions() if powers(node)]
    assert ("phong.py", "light_term") in where
    assert len(where) <= MAX_POW_FUNCTIONS, f"a power computed in {where}: only light_term and its bound may"


def test_the_checks_see_what_they_look_for():
    """The rules themselves: a long function, a long argument list and a computed power are found."""
    source = "def f(" + ", ".join(f"a{i}" for i in range(13)) + "):\n" + "    x = 1\n" * 80 + "    return a0 ** a1\n"
    node = ast.parse(source).body[0]
    assert arguments(node) == 13 and node.end_lineno - node.lineno + 1 == 82
    assert len(powers(node)) == 1
    assert not powers(ast.parse("def g(x):\n    return x * 2.0 ** -54 + x ** 2\n").body[0])
    assert len(powers(ast.parse("def h(x, n):\n    return math.pow(x, n) + pow(x, n)\n").body[0])) == 2
