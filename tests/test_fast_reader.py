"""Large scenes are read by fast_reader.py: the same Scene and spans as reader.py's, and for a bad
input the same error (the fast path declines it and reader.py reads the text)."""
import random

import numpy as np
import pytest

from rayscope.core.errors import SceneError
from rayscope.core.render.pack import pack
from rayscope.core.scene import fast_reader, fast_scan, reader
from rayscope.core.scene.examples import SCENES
from rayscope.core.scene.fast_reader import read_fast
from rayscope.core.scene.lexer import Source

NAMES = sorted(p.name for p in SCENES.glob("*.pov"))


def slow(text, name="f.pov"):
    return reader._Reader(Source(text, name)).scene()


@pytest.mark.parametrize("name", NAMES)
def test_every_example_scene_reads_as_reader_py_reads_it(name):
    text = (SCENES / name).read_text()
    fast, expected = read_fast(Source(text, name)), slow(text, name)
    assert fast is not None
    assert fast.scene == expected.scene
    assert dict(fast.spans) == expected.spans and len(fast.spans) == len(expected.spans)
    assert (pack(fast.scene).spheres == pack(expected.scene).spheres).all()


NUMBERS = ("sphere { <1e-5, 123456789012345678901234, .5>, 5. color rgb <0.1, 2.5e+1, 0> finish { index 1.000000000000000111 "
           "ambient 0.30000000000000004 } }\nsphere { <9999999999999999999, -0.9999999999999999999, 23.583727377308563>, "
           "0.12345678901234567 finish { reflection 2.2250738585072014e-308 transparent 1e-400 } }")


def test_numbers_beyond_the_exact_fast_path_read_as_python_reads_them():
    text = NUMBERS + "\n" + " " * reader.FAST_FROM
    parsed = reader.read_scene(text)
    assert parsed.scene == slow(text).scene
    assert parsed.scene.spheres[0].center == (1e-5, 123456789012345678901234.0, 0.5)
    assert parsed.scene.spheres[0].finish.ka == 0.30000000000000004
    assert parsed.scene.spheres[1].center == (1e19, -1.0, 23.583727377308563)     # 19 digits: no overflow


def test_reprs_17_digits_are_parsed_in_compiled_code_as_python_parses_them():
    rng = random.Random(5)
    numbers = [repr(rng.uniform(-200, 200) * 10.0 ** rng.randint(-2, 2)) for _ in range(20000)]   # as a scene's
    buf = np.frombuffer(" ".join(numbers).encode(), np.uint8)
    count, _, _, _, _, values, flags, bad = fast_scan.scan(buf, fast_reader._TABLE, fast_reader._LENGTHS)
    assert bad == -1 and count == len(numbers)
    assert not flags[:count].any()                   # none left to float(): the neighbours of the quotient are checked
    assert values[:count].tolist() == [float(n) for n in numbers]


BAD = ["sphere { <0, 0, 0>, -1 }", "sphere { <0, 0, 0>, 1 finish { ambient 1 ambient 2 } }",
       "sphere { <0, 0, 1e400>, 1 }", "sphere { <0, 0, 0> 1 color rgb <1, -1, 0> }", "camera { density 0 }",
       "sphere { <0, 0, 0>, 1 } /* open", "sphere { <0, 0, 0>, 1 } @", "camera { } camera { }",
       "sphere { <0, 0, 0>, 1 finish { phong_sise 3 } }", "sphere { <0, 0, 0>, 1"]


@pytest.mark.parametrize("bad", BAD)
def test_a_bad_large_scene_gets_reader_pys_error(bad):
    good = (SCENES / "cover_500.pov").read_text()
    text = good + bad + "\n" + good.split("\n", 6)[-1] * (1 + reader.FAST_FROM // len(good))
    assert len(text) >= reader.FAST_FROM
    with pytest.raises(SceneError) as fast:
        reader.read_scene(text, "big.pov")
    with pytest.raises(SceneError) as expected:
        slow(text, "big.pov")
    assert str(fast.value) == str(expected.value) and fast.value.line > 2000


def test_a_slider_edit_of_a_large_scene_rereads_as_the_whole_text_reads():
    """reread() on a large scene's arrays: the same Scene and spans as reading the edited text whole."""
    from rayscope.core.scene.edit import set_value
    text = (SCENES / "cover_500.pov").read_text()
    text = text + text.split("\n", 6)[-1] * (1 + reader.FAST_FROM // len(text))
    parsed = reader.read_scene(text, "big.pov")
    for path, value in (("sphere[7].center", (1.5, -2.25, 3.0)), ("sphere[3].finish.ambient", 0.125),
                        ("camera.location[2]", 50.0), ("sphere[900].radius", 2.5)):
        edited = set_value(parsed, path, value)
        again = reader.reread(parsed, edited, path.split(".")[0], "big.pov")
        whole = slow(edited, "big.pov")
        assert again is not None and again.scene == whole.scene and dict(again.spans) == whole.spans
        assert (pack(again.scene).spheres == pack(whole.scene).spheres).all()
        parsed = again


def test_the_packed_layout_is_the_kernels():
    from rayscope.core.render.kernels import layout
    from rayscope.core.scene import fast_reader
    assert fast_reader.SPHERE_W == layout.SPHERE_W and (layout.CX, layout.RADIUS, layout.OR, layout.KA, layout.KR) == (0, 3, 4, 7, 13)
