"""The label placer (app/widgets/labels.py): no label over another or over a box kept clear, all
inside the view, leader lines only for labels that moved from their point."""
import math

from hypothesis import given, settings, strategies as st

from rayscope.app.widgets.labels import (Label, distance, inside, overlaps, place, place_legend, point_box,
                                         segment_crosses)

VIEW = (0.0, 0.0, 400.0, 300.0)


def test_a_lone_label_sits_beside_its_point_toward_its_preferred_side():
    (spot,) = place([Label(40, 16, (200, 150), prefer=(1, 0))], VIEW)
    x, y, w, h = spot.box
    assert x >= 200 and y <= 150 <= y + h                # to the right, level with the point
    assert distance(spot.box, (200, 150)) < 6 and spot.leader is None


def test_labels_at_one_point_go_around_it_without_overlapping():
    spots = place([Label(30, 14, (200, 150)) for _ in range(6)], VIEW)
    assert all(s is not None for s in spots)
    boxes = [s.box for s in spots]
    assert not any(overlaps(a, b) for k, a in enumerate(boxes) for b in boxes[k + 1:])


def test_a_label_at_the_views_edge_is_moved_inside():
    for anchor in ((399, 150), (0, 0), (200, 299), (400, 300)):
        (spot,) = place([Label(80, 16, anchor, prefer=(1, 1))], VIEW)
        assert inside(spot.box, VIEW)


def test_a_label_keeps_off_arrow_heads_and_gets_a_leader_line_when_pushed_away():
    heads = [point_box((200 + dx, 150 + dy), 30) for dx in (-60, 0, 60) for dy in (-60, 0, 60)]
    (spot,) = place([Label(40, 16, (200, 150))], VIEW, clear=heads)
    assert not any(overlaps(spot.box, h) for h in heads)
    assert spot.leader is not None and spot.leader[0] == (200, 150)


def test_a_label_avoids_crossing_a_line_when_it_can():
    lines = [((200, 150), (400, 150)), ((200, 150), (200, 0))]     # an arrow right, one up
    (spot,) = place([Label(30, 14, (200, 150), prefer=(1, -1))], VIEW, lines=lines)
    assert not any(segment_crosses(p, q, spot.box) for p, q in lines)


def test_a_label_with_no_room_is_left_out_not_drawn_over_another():
    full = [(0.0, 0.0, 400.0, 300.0)]
    assert place([Label(30, 14, (10, 10))], VIEW, clear=full) == [None]


def test_a_legend_takes_a_free_corner_and_keeps_off_what_is_drawn():
    lines = [((0, 300), (400, 0))]                       # a diagonal through bottom left and top right
    box = place_legend(100, 60, VIEW, clear=[(300, 240, 100, 60)], lines=lines)
    assert inside(box, VIEW) and not overlaps(box, (300, 240, 100, 60))
    assert not any(segment_crosses(p, q, box) for p, q in lines)


def test_segment_crossing():
    assert segment_crosses((0, 0), (10, 10), (4, 4, 2, 2))
    assert not segment_crosses((0, 0), (10, 0), (4, 4, 2, 2))
    assert segment_crosses((5, -5), (5, 5), (4, -1, 2, 2))


boxes = st.tuples(st.floats(-50, 450), st.floats(-50, 350), st.floats(4, 120), st.floats(4, 40))
labels = st.builds(Label, st.floats(6, 140), st.floats(10, 30), st.tuples(st.floats(-20, 420), st.floats(-20, 320)),
                   st.one_of(st.none(), st.tuples(st.floats(-1, 1), st.floats(-1, 1)).filter(
                       lambda u: math.hypot(*u) > 0.1)), st.floats(0, 12))


@settings(max_examples=60, deadline=None)
@given(st.lists(labels, min_size=1, max_size=14), st.lists(boxes, max_size=8),
       st.lists(st.tuples(st.tuples(st.floats(0, 400), st.floats(0, 300)),
                          st.tuples(st.floats(0, 400), st.floats(0, 300))), max_size=6))
def test_random_labels_never_overlap_each_other_or_what_stays_clear_and_stay_inside(labels, clear, lines):
    spots = place(labels, VIEW, clear=clear, lines=lines)
    assert len(spots) == len(labels)
    placed = [s.box for s in spots if s is not None]
    for k, a in enumerate(placed):
        assert inside(a, VIEW)
        assert not any(overlaps(a, b) for b in placed[k + 1:])
        assert not any(overlaps(a, c) for c in clear)
    for label, s in zip(labels, spots):
        if s is not None and s.leader is not None:
            assert s.leader[0] == tuple(label.anchor)


@settings(max_examples=60, deadline=None)
@given(st.lists(labels, min_size=1, max_size=10), st.lists(boxes, max_size=6))
def test_labels_that_fit_are_all_placed(labels, clear):
    """In a view with room to spare (few labels, small boxes kept clear) every label is placed."""
    clear = [(x, y, w / 4, h / 4) for x, y, w, h in clear]
    small = [Label(min(lb.width, 60), lb.height, lb.anchor, lb.prefer, lb.gap) for lb in labels]
    assert all(s is not None for s in place(small, VIEW, clear=clear))


def _some_free_spot(w, h, clear, step=4):
    y = 2.0
    while y + h <= VIEW[3] - 2:
        x = 2.0
        while x + w <= VIEW[2] - 2:
            if not any(overlaps((x, y, w, h), c) for c in clear):
                return True
            x += step
        y += step
    return False


@settings(max_examples=40, deadline=None)
@given(st.floats(20, 200), st.floats(10, 120), st.lists(boxes, max_size=5))
def test_a_legend_is_inside_and_covers_no_box_when_the_view_has_a_free_spot(w, h, clear):
    box = place_legend(w, h, VIEW, clear=clear)
    assert box is not None and inside(box, VIEW)
    if not any(overlaps(box, c) for c in clear):
        return
    # it covers a box: then no spot of the view was free for it (on the placer's grid or finer)
    assert not _some_free_spot(w, h, clear, step=max(12.0, min(w, h) / 3))


def test_a_legend_goes_beside_the_image_where_the_view_has_room():
    from rayscope.app.widgets.labels import overlaps, place_legend
    image = (100, 0, 400, 400)                             # a view wider than its image: bands left and right
    box = place_legend(80, 60, (0, 0, 600, 400), image=image, largest=0.1 * 400 * 400)
    assert box is not None and not overlaps(box, image)


def test_over_the_image_a_legend_covers_a_tenth_at_most_and_never_the_vectors():
    from rayscope.app.widgets.labels import overlaps, place_legend, segment_crosses
    image = (0, 0, 400, 400)                               # the image fills its view
    largest = 0.1 * 400 * 400
    assert place_legend(300, 200, image, image=image, largest=largest) is None       # 15 %: left out
    arrows = [((20, 380), (200, 200)), ((200, 200), (380, 390))]   # from the clicked point to both bottom corners
    point = (195, 195, 10, 10)
    box = place_legend(120, 60, image, clear=[point], lines=arrows, image=image, largest=largest)
    assert box is not None and box[2] * box[3] <= largest
    assert not overlaps(box, point) and not any(segment_crosses(p, q, box) for p, q in arrows)
    crowded = [((x, 0), (x, 400)) for x in range(10, 400, 40)]     # lines everywhere: no place at all
    assert place_legend(120, 60, image, lines=crowded, image=image, largest=largest) is None
