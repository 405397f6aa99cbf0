"""The layers of the pipeline (pyproject's import-linter contracts): app over lab over explain
over render over scene, kernels that import only numpy and numba, and a core without Qt."""
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).parent.parent


def test_import_contracts_are_kept():
    lint = pathlib.Path(sys.executable).with_name("lint-imports")
    out = subprocess.run([str(lint)], cwd=ROOT, capture_output=True, text=True)
    assert "3 kept, 0 broken" in out.stdout, out.stdout[-2000:]
    assert out.returncode == 0


def test_a_lower_layer_importing_a_higher_one_breaks_the_contract(tmp_path):
    """The check can fail: a scene module that imports the renderer is caught."""
    bad = ROOT / "core" / "scene" / "_layer_probe.py"
    bad.write_text("from rayscope.core.render import pack\n")
    try:
        lint = pathlib.Path(sys.executable).with_name("lint-imports")
        out = subprocess.run([str(lint), "--no-cache"], cwd=ROOT, capture_output=True, text=True)
    finally:
        bad.unlink()
    assert out.returncode != 0
    assert "rayscope.core.scene._layer_probe" in out.stdout


def test_no_file_outside_the_kernels_writes_a_column_number():
    """Columns of the packed arrays are named in layout.py; elsewhere a literal like
    spheres[:, 3] or sp[:, 0:3] would silently break when the layout changes."""
    import re
    literal = re.compile(r"\b(spheres|sph|sp|lights|S|L|terms|geometry)\[[^\]]*,\s*-?\d+\s*(:\s*\d+\s*)?\]")
    files = [p for p in (ROOT / "core").rglob("*.py") if "kernels" not in p.parts] + list((ROOT / "app").rglob("*.py"))
    offenders = [f"{p.relative_to(ROOT)}:{n}" for p in files
                 for n, line in enumerate(p.read_text().splitlines(), 1) if literal.search(line)]
    assert offenders == []
