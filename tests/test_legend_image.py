"""`rayscope render --show VIEW --scale K --legend`: a view for a slide, enlarged by whole pixels,
its key under it with no entry over another and none past the edge."""
import numpy as np
import pytest
from PIL import Image, ImageDraw

from rayscope.core import commands as cli
from rayscope.core.explain import legend_image as LI
from rayscope.core.explain.difference import legend as difference_legend
from rayscope.core.explain.term_views import legend
from rayscope.core.render.typeface import font

SCENE = """\
camera { location <0, 0, 80>  screen_size 60  density 20 }
light_source { <-100, 125, 150>, rgb <1, 1, 1> }
sphere { <-10, 0, -20>, 12  color { rgb <0.8, 0.3, 0.2> } }
sphere { <14, 8, 5>, 5 }
"""


def boxes(entries, width):
    draw = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    f = font(LI.TYPE)
    places, _ = LI.entries_layout(draw, entries, width, f)
    return [(x, y, x + (LI.SWATCH + 6 if rgb is not None else 0) + draw.textlength(text, font=f), y + LI.TYPE)
            for (rgb, text), (x, y) in zip(entries, places)]


@pytest.mark.parametrize("entries", [difference_legend(), legend("shadow mask"), legend("normals N"),
                                     legend("depth reached", 9)])
def test_no_entry_over_another_nor_past_the_edge(entries):
    for width in (LI.MIN_WIDTH, 500, 1200):
        placed = boxes(entries, width)
        assert all(b[2] <= width - LI.GAP + 1 for b in placed if b[0] > LI.GAP)     # only a lone entry may be wider
        for k, a in enumerate(placed):
            for b in placed[k + 1:]:
                assert a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1], (a, b)


def test_the_title_wraps_within_the_width():
    draw = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    f = font(LI.TYPE)
    lines = LI.wrapped(draw, "naive float32 against float64 robust: 12 of 1600 pixels off by more than 1/255", 340, f)
    assert len(lines) >= 2 and all(draw.textlength(line, font=f) <= 340 for line in lines)


def test_a_scaled_view_is_each_pixel_a_block_with_its_key_under_it(tmp_path):
    (tmp_path / "s.pov").write_text(SCENE)
    plain, big = tmp_path / "plain.png", tmp_path / "big.png"
    assert cli.main(["render", str(tmp_path / "s.pov"), "--show", "shadows", "-o", str(plain)]) == 0
    assert cli.main(["render", str(tmp_path / "s.pov"), "--show", "shadows", "--scale", "8", "--legend",
                     "-o", str(big)]) == 0
    a, b = np.asarray(Image.open(plain)), np.asarray(Image.open(big))
    assert a.shape == (20, 20, 3) and b.shape[1] == LI.MIN_WIDTH and b.shape[0] > 160 + 3 * LI.TYPE
    left = (LI.MIN_WIDTH - 160) // 2
    assert np.array_equal(b[:160, left:left + 160], np.repeat(np.repeat(a, 8, axis=0), 8, axis=1))
    key = b[160:]
    assert (key == 255).mean() > 0.5 and (key < 100).any()        # white under the image, with words on it


@pytest.mark.parametrize("flags, message", [(["--scale", "0"], "--scale must be a whole number from 1 to"),
                                            (["--scale", "900"], "--scale must be a whole number from 1 to 819"),
                                            (["--legend"], "--legend needs --show VIEW"),
                                            (["--scale", "2"], "--scale needs --show VIEW")])
def test_bad_scale_or_legend_is_one_line(tmp_path, capsys, flags, message):
    (tmp_path / "s.pov").write_text(SCENE)
    assert cli.main(["render", str(tmp_path / "s.pov"), "-o", str(tmp_path / "x.png"), *flags]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and not (tmp_path / "x.png").exists()
