"""Where the labels of a drawing go: one placer for every view (the image's overlay, the side
view, the derivation, the pixel grid, the stepper's overlay), pure geometry with no Qt, so that it
can be tested on its own.

Rectangles are tuples (x, y, w, h), y downward as on screen. A label is a box of a given size that
belongs near its anchor point (an arrow's head, a point). `place` puts each label, in the order
given, at the first free spot of rings around its anchor: touching the anchor first (toward its
preferred side), then farther out. A spot is free when the box is inside the view and covers no
label placed before it and no box that must stay clear (arrow heads, points, fixed text). Among
the free spots of one ring the one nearest its preferred side wins, a drawn line crossed counting
as CROSSING steps around. A label that found its
spot only away from its point gets a thin leader line. When no ring has room, the whole view is
scanned; a label that fits nowhere is left out (returned as None) rather than drawn over another.

`place_legend` puts a legend's box where it covers nothing that must stay clear and crosses the
fewest lines: the view's corners first, then anywhere.
"""
import math
from dataclasses import dataclass
from typing import Optional

GAP = 3                 # a label's box starts this far from its anchor
LEADER_AFTER = 10       # a label farther than this from its anchor gets a leader line
CROSSING = 2            # a line crossed costs as much as this many steps around from the preferred side
EDGE = 2                # boxes stay this far inside the view


@dataclass(frozen=True)
class Label:
    width: float
    height: float
    anchor: tuple                       # (x, y)
    prefer: Optional[tuple] = None      # a direction (dx, dy) to try first, e.g. along its arrow
    gap: float = GAP                    # the first ring's distance (an arrow head's size)


@dataclass(frozen=True)
class Placed:
    box: tuple                          # (x, y, w, h)
    leader: Optional[tuple]             # ((x0, y0), (x1, y1)) from the anchor to the box, or None


def overlaps(a, b):
    """Whether two boxes share some area (touching edges do not count)."""
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


def inside(box, view, edge=0.0):
    return (box[0] >= view[0] + edge - 1e-9 and box[1] >= view[1] + edge - 1e-9
            and box[0] + box[2] <= view[0] + view[2] - edge + 1e-9
            and box[1] + box[3] <= view[1] + view[3] - edge + 1e-9)


def grow(box, d):
    return (box[0] - d, box[1] - d, box[2] + 2 * d, box[3] + 2 * d)


def point_box(point, radius):
    """The box around a point (a dot, an arrow's head) that labels keep clear of."""
    return (point[0] - radius, point[1] - radius, 2 * radius, 2 * radius)


def segment_crosses(p, q, box):
    """Whether the segment p-q passes through the box (Liang-Barsky)."""
    x0, y0, w, h = box
    t0, t1 = 0.0, 1.0
    dx, dy = q[0] - p[0], q[1] - p[1]
    for den, num in ((-dx, p[0] - x0), (dx, x0 + w - p[0]), (-dy, p[1] - y0), (dy, y0 + h - p[1])):
        if abs(den) < 1e-12:
            if num < 0:
                return False
            continue
        t = num / den
        if den < 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return False
    return True


def clamp(box, view, edge=EDGE):
    """The box moved (not resized) to lie inside the view, as far as it fits."""
    x = min(max(box[0], view[0] + edge), view[0] + view[2] - edge - box[2])
    y = min(max(box[1], view[1] + edge), view[1] + view[3] - edge - box[3])
    return (x, y, box[2], box[3])


def nearest_point(box, point):
    """The point of the box nearest to `point`."""
    return (min(max(point[0], box[0]), box[0] + box[2]), min(max(point[1], box[1]), box[1] + box[3]))


def distance(box, point):
    x, y = nearest_point(box, point)
    return math.hypot(x - point[0], y - point[1])


def _directions(n, prefer):
    """n unit directions around the circle, the preferred one first, then by angle from it."""
    start = math.atan2(prefer[1], prefer[0]) if prefer else -math.pi / 4     # default: up and right
    out = []
    for k in range(n):
        step = (k + 1) // 2 * (1 if k % 2 else -1)        # 0, +1, -1, +2, -2, ...
        angle = start + step * 2 * math.pi / n
        out.append((math.cos(angle), math.sin(angle)))
    return out


def _beside(label, u, r):
    """The box just outside the square of half-side r around the anchor, in direction u (the
    unit circle stretched onto the square, so that no direction covers the anchor)."""
    ax, ay = label.anchor
    w, h = label.width, label.height
    s = 1.0 / max(abs(u[0]), abs(u[1]))
    cx = ax + u[0] * s * (r + w / 2)
    cy = ay + u[1] * s * (r + h / 2)
    return (cx - w / 2, cy - h / 2, w, h)


def _free(box, view, hard):
    return inside(box, view, EDGE) and not any(overlaps(box, other) for other in hard)


def _crossings(box, lines):
    return sum(1 for p, q in lines if segment_crosses(p, q, box))


def _spot(label, view, hard, lines):
    """The label's box: the first ring around its anchor with a free spot, or a scan of the view."""
    reach = math.hypot(view[2], view[3])
    r, ring = label.gap, 0
    while r < reach:
        best = None
        for k, u in enumerate(_directions(8 if ring == 0 else 16, label.prefer)):
            box = clamp(_beside(label, u, r), view)
            if not _free(box, view, hard):
                continue
            cost = CROSSING * _crossings(box, lines) + k
            if best is None or cost < best[0]:
                best = (cost, box)
        if best is not None:
            return best[1]
        ring += 1
        r += max(label.height * 0.6, 6)
    return _scan(label, view, hard, lines)


def _scan(label, view, hard, lines, step=None):
    """Every spot of the view on a grid (half a label's height), the fewest lines crossed and
    then the nearest to the anchor first."""
    step = step or max(label.height / 2, 2)
    best = None
    y = view[1] + EDGE
    while y + label.height <= view[1] + view[3] - EDGE + 1e-9:
        x = view[0] + EDGE
        while x + label.width <= view[0] + view[2] - EDGE + 1e-9:
            box = (x, y, label.width, label.height)
            if _free(box, view, hard):
                cost = (_crossings(box, lines), distance(box, label.anchor))
                if best is None or cost < best[0]:
                    best = (cost, box)
            x += step
        y += step
    return None if best is None else best[1]


def place(labels, view, clear=(), lines=()):
    """[Placed or None] for each label, in order: boxes inside `view` that overlap neither each
    other nor any box of `clear`; `lines` ((p, q) segments drawn) are crossed as little as the
    rings allow. None: no room anywhere in the view for that label."""
    hard = list(clear)
    out = []
    for label in labels:
        box = _spot(label, view, hard, lines)
        if box is None:
            out.append(None)
            continue
        hard.append(box)
        leader = None
        if distance(box, label.anchor) > label.gap + LEADER_AFTER:
            leader = (tuple(label.anchor), nearest_point(box, label.anchor))
        out.append(Placed(box, leader))
    return out


def place_legend(width, height, view, clear=(), lines=(), margin=8, image=None, largest=None):
    """The legend's box, or None where it has no place: beside `image` (a box of the view) where the
    view has room there; else inside it, no larger than `largest` (an area), over no box of `clear`
    and across no line of `lines` (the arrows): a bottom corner first, then the free spot nearest
    to one. Without `image` the whole view is its room."""
    if width + 2 * EDGE > view[2] or height + 2 * EDGE > view[3]:
        return None
    if image is not None:
        ix, iy, iw, ih = image
        vx, vy, vw, vh = view                    # the view's bands around the image: below, left, right, above
        for room in ((vx, iy + ih, vw, vy + vh - iy - ih), (vx, vy, ix - vx, vh), (ix + iw, vy, vx + vw - ix - iw, vh),
                     (vx, vy, vw, iy - vy)):
            if room[2] >= width + 2 * EDGE and room[3] >= height + 2 * EDGE:
                box = (room[0] + EDGE, room[1] + room[3] - EDGE - height, width, height)   # its bottom left
                if _free(box, view, clear):
                    return box
        if largest is not None and width * height > largest:
            return None
        view = image
    x0, y0 = view[0] + margin, view[1] + margin
    x1, y1 = view[0] + view[2] - margin - width, view[1] + view[3] - margin - height
    corners = [clamp((x, y, width, height), view) for x, y in ((x0, y1), (x1, y1), (x0, y0), (x1, y0))]
    for box in corners:
        if _free(box, view, clear) and _crossings(box, lines) == 0:
            return box
    scanned = _scan(Label(width, height, (x0, y1)), view, list(clear), lines, step=max(12.0, min(width, height) / 3))
    if scanned is not None and (image is None or _crossings(scanned, lines) == 0):
        return scanned
    if image is not None:                # over the image: never across what it explains
        return None
    free = [(_crossings(box, lines), k, box) for k, box in enumerate(corners) if _free(box, view, clear)]
    if free:
        return min(free)[2]
    return min(corners, key=lambda box: sum(1 for other in clear if overlaps(box, other)))