"""The vectors at a clicked pixel, drawn over the image: N, V, and for each light L and R, the
shadow rays (solid when they reach the light, dashed and crossed when blocked), the refracted,
totally reflected and mirror rays to their hits; with a legend. Geometry comes from core's ray
tree; the arrows are the scene's vectors projected through the eye onto the canvas (projection).

Every arrow is fitted to the view: one that would leave it is drawn shorter, its direction kept,
so that its head and its label are inside. The labels are placed by the view's LabelLayer
(label_paint.py): none over another or over an arrow's head.
"""
import math

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QFont, QPainterPath, QPen

from rayscope.app.widgets.arrows import draw_arrow, fit
from rayscope.core.explain.pixel_tree import LightStatus, RayKind
from rayscope.core.explain.projection import sphere_outline, to_pixel

COLORS = {"N": QColor(80, 160, 255), "V": QColor(255, 255, 255), "L": QColor(255, 220, 0),
          "R": QColor(255, 90, 200), "shadow": QColor(255, 220, 0), "refracted": QColor(0, 230, 230),
          "tir": QColor(170, 140, 255), "mirror": QColor(255, 150, 40), "blocked": QColor(255, 70, 70),
          "Q": QColor(255, 255, 255)}
LEGEND = [("N", "normal N"), ("V", "V (toward the eye)"), ("L", "L (toward the light)"),
          ("R", "R (reflected L)"), ("shadow", "shadow ray that reaches its light"),
          ("blocked", "blocked shadow ray"), ("refracted", "refracted ray"),
          ("tir", "totally reflected ray (total internal reflection)"), ("mirror", "mirror ray")]
MARGIN = 4                 # arrows and labels stay this far inside the view
ARROW_FRACTION = 0.18      # an arrow is this fraction of the canvas side long in the scene
MIN_SHOWN = 8              # an arrow with less room than this (px) in the view is not drawn
SPACING = 0.45             # whole tree: an arrow reaches at most this share of the way to the next hit,
MIN_ARROW = 0.06           # but is never capped below this share of the image's side


def ray_key(kind):
    """The legend's key (and color) of a secondary ray."""
    return {RayKind.MIRROR: "mirror", RayKind.TOTAL_INTERNAL_REFLECTION: "tir"}.get(kind, "refracted")


def light_of_view(name):
    """The light a "light k alone" view shows (its overlay draws only that light's L, R and shadow
    ray), or None for every other view."""
    parts = (name or "").split()
    return int(parts[1]) if len(parts) == 3 and parts[0] == "light" and parts[2] == "alone" and parts[1].isdigit() else None


def hit_rays(ray, whole):
    """The rays whose hits get vectors: the primary ray, or with `whole` every ray of the tree."""
    return [r for r in (ray.walk() if whole else [ray]) if r.hit is not None]


def hit_points(scene, tree, whole):
    """[(number, pixel of Q or None, ray)] of the hits that get vectors, numbered in the tree's
    order (parents first): Q1 the primary ray's hit, then Q2, Q3, ..."""
    return [(k, to_pixel(scene.camera, ray.hit.Q), ray) for k, ray in enumerate(hit_rays(tree.ray, whole), 1)]


def arrows(scene, tree, whole=False, light=None):
    """The arrows at the primary hit (with `whole`, at every hit of the tree, each name followed by
    its hit's number, 'N·2' at Q2, and each no longer than SPACING of the way to the nearest other
    hit on screen, so that its head and label stay by its own point): [(name, start, end)] in pixel
    coordinates (floats). With `light` (a light's index) only that light's L and R besides N and V."""
    cam = scene.camera
    length = ARROW_FRACTION * cam.screen_size
    hits = hit_points(scene, tree, whole)
    out = []
    for number, start, ray in hits:
        if start is None:
            continue
        hit = ray.hit
        Q = hit.Q
        suffix = f"·{number}" if whole else ""
        others = [math.dist(start, at) for n, at, _ in hits if n != number and at is not None]
        floor = MIN_ARROW * cam.density          # hits on one spot of the screen cannot be kept apart
        cap = max(SPACING * min(others), floor) if others else math.inf

        def add(name, v):
            end = to_pixel(cam, [Q[k] + length * v[k] for k in range(3)])
            if end is None:
                return
            n = math.dist(start, end)
            if n > cap:
                end = (start[0] + (end[0] - start[0]) * cap / n, start[1] + (end[1] - start[1]) * cap / n)
            out.append((name + suffix, start, end))
        add("N", hit.N)
        add("V", hit.V)
        for lt in ray.lights:
            if lt.status in (LightStatus.LIGHT_AT_Q, LightStatus.NOT_NEEDED):     # no L, or no shadow ray
                continue
            if light is not None and lt.light != light:
                continue
            add(f"L{lt.light}", lt.L)
            if lt.NdotL > 0:
                add(f"R{lt.light}", lt.R)
    return out


def toward(cam, Q, X):
    """The pixel of X, or, when X is behind the eye, of the farthest point toward it that is not."""
    t = 1.0
    while t > 1e-3:
        end = to_pixel(cam, [Q[k] + t * (X[k] - Q[k]) for k in range(3)])
        if end is not None:
            return end
        t /= 2
    return None


def label_font(p, view, bigger=0):
    """The labels' type: the window's size (presentation mode is larger), bold, never under 12 pt."""
    font = QFont(p.font())
    font.setPointSize(max(12, view.window().font().pointSize()) + bigger)
    font.setBold(True)
    return font


def scale(view):
    """Line widths and heads grow with the type (presentation mode)."""
    return max(1.0, view.window().font().pointSize() / 12)


def draw_end_on(p, layer, at, color, name, font, k):
    """A vector seen end-on (it points at the eye, or away from it): a ring with a dot."""
    p.setPen(QPen(color, 2 * k))
    p.drawEllipse(at, 7 * k, 7 * k)
    p.drawPoint(at)
    layer.avoid_point(at, 8 * k)
    layer.text(name, at, color, font, prefer=QPointF(1, -1), gap=8 * k)


def draw_vector(p, layer, view, a, b, color, name, font, width):
    """A vector a→b over the image: the arrow (arrows.py) fitted into the view (shortened, direction
    kept); seen end-on (shorter than MIN_SHOWN) a ring. "out" when the view leaves it no room, else
    "drawn"."""
    k = width / 3
    if math.hypot(b.x() - a.x(), b.y() - a.y()) < MIN_SHOWN:
        draw_end_on(p, layer, a, color, name, font, k)
        return "drawn"
    room = QRectF(view.rect()).adjusted(MARGIN + 2 * k, MARGIN + 2 * k, -MARGIN - 2 * k, -MARGIN - 2 * k)
    drawn = draw_arrow(p, layer, a, b, color, width, name, font, room=room, shortest=MIN_SHOWN)
    return "out" if drawn is None else "drawn"


def draw_shadow(p, layer, view, scene, Q, light, font, pen=1.0):
    """A shadow ray that reaches: thin, solid, toward the light (up to the view's border when the
    light is behind the eye). A blocked one in its own style: red, dashed, from Q to the point where
    it meets the blocker, marked with a cross, the blocker outlined. Returns its legend key."""
    cam = scene.camera
    if light.status not in (LightStatus.REACHES, LightStatus.BLOCKED):
        return None
    a = to_pixel(cam, Q)
    blocked = not light.reaches and light.blocked_at is not None
    b = toward(cam, Q, light.blocked_at if blocked else light.P)
    if a is None or b is None:
        return None
    a, b = view.to_widget(*a), view.to_widget(*b)
    room = QRectF(view.rect()).adjusted(MARGIN, MARGIN, -MARGIN, -MARGIN)
    if not blocked:
        end = fit(a, b, room)
        p.setPen(QPen(COLORS["shadow"], 1.5 * pen))
        p.drawLine(a, end)
        layer.line(a, end)
        return "shadow"
    p.setPen(QPen(COLORS["blocked"], 2.5 * pen, Qt.DashLine))
    p.drawLine(a, b)
    layer.line(a, b)
    p.setPen(QPen(COLORS["blocked"], 3 * pen))
    c = 7 * pen
    for dx, dy in ((c, c), (c, -c)):
        p.drawLine(b + QPointF(-dx, -dy), b + QPointF(dx, dy))
    layer.avoid_point(b, c + 2)
    outline = sphere_outline(cam, scene.spheres[light.blocked_by])
    if outline:
        path = QPainterPath(view.to_widget(*outline[0]))
        for x, y in outline[1:]:
            path.lineTo(view.to_widget(x, y))
        p.setPen(QPen(COLORS["blocked"], 2, Qt.DotLine))
        p.drawPath(path)
    layer.text(f"light {light.light} blocked by sphere {light.blocked_by}", b, COLORS["blocked"],
               font, prefer=QPointF(1, -1), gap=c + 3)
    return "blocked"


def draw_point(p, layer, view, at, name, font, color=COLORS["Q"]):
    """A dot at a hit point with its name (Q, Q1, Q2, ...)."""
    p.setPen(QPen(QColor(0, 0, 0), 1.5))
    p.setBrush(color)
    p.drawEllipse(at, 5, 5)
    p.setBrush(Qt.NoBrush)
    layer.avoid_point(at, 7)
    layer.text(name, at, color, font, prefer=QPointF(-1, 1), gap=7)


def legend(layer, keys, font, out=(), whole=False):
    """The legend of what was drawn, in LEGEND's order; `out`: vectors pointing out of the view."""
    rows = [(COLORS[key], text, COLORS[key]) for key, text in LEGEND if key in keys]
    if whole:
        rows.append((None, "Q1, Q2, ...: the hits in the tree's order; N·2 is N at Q2", COLORS["Q"]))
    rows += [(None, f"{name}: points out of the view", COLORS[name[0]]) for name in out]
    if rows:
        layer.legend(rows, font)


class Overlay:
    def __init__(self, scene, tree, whole=False, light=None):
        self.scene, self.tree, self.whole, self.light = scene, tree, whole, light
        self.keys = set()             # the legend's keys of what the last paint drew

    def paint(self, p, view):
        layer = view.labels
        ray = self.tree.ray
        font = label_font(p, view)
        k = scale(view)
        i, j = self.tree.pixel
        box = QRectF(view.to_widget(i, j), view.to_widget(i + 1, j + 1))
        p.setPen(QPen(QColor(255, 255, 255), 1))
        p.setBrush(Qt.NoBrush)
        p.drawRect(box)
        layer.avoid(box.adjusted(-3, -3, 3, 3))
        keys, out = set(), []
        if ray.hit is None:
            layer.text("miss: the background", box.bottomRight(), QColor(255, 255, 255), font, prefer=QPointF(1, 1))
            self.keys = keys
            return
        for light in ray.lights:
            if self.light is None or light.light == self.light:
                keys.add(draw_shadow(p, layer, view, self.scene, ray.hit.Q, light, font, k))
        for name, a, b in arrows(self.scene, self.tree, self.whole, self.light):
            color = COLORS[name[0]]
            if draw_vector(p, layer, view, view.to_widget(*a), view.to_widget(*b), color, name, font, 3 * k) == "drawn":
                keys.add(name[0])
            else:
                out.append(name)
        keys |= self._secondary(p, view, ray, layer, 2 * k)
        if self.whole:
            for number, at, _ in hit_points(self.scene, self.tree, True):
                if at is not None:
                    draw_point(p, layer, view, view.to_widget(*at), f"Q{number}", font)
        keys.discard(None)
        self.keys = keys
        legend(layer, keys, label_font(p, view, -1), out, self.whole)

    def _secondary(self, p, view, ray, layer, width):
        """The secondary rays, over the arrows (each a line from its origin to its hit, a dot there)."""
        cam = self.scene.camera
        keys = set()
        for child in ray.children:
            key = ray_key(child.kind)
            color = COLORS[key]
            O, d = child.origin, child.direction
            end = child.hit.Q if child.hit else [O[k] + cam.screen_size * d[k] for k in range(3)]
            a, b = to_pixel(cam, O), to_pixel(cam, end)
            if a is not None and b is not None:
                a, b = view.to_widget(*a), view.to_widget(*b)
                p.setPen(QPen(color, width, Qt.SolidLine if child.hit else Qt.DashDotLine))
                p.drawLine(a, b)
                layer.line(a, b)
                p.setBrush(color)
                p.drawEllipse(b, 3, 3)
                p.setBrush(Qt.NoBrush)
                if math.hypot(b.x() - a.x(), b.y() - a.y()) >= MIN_SHOWN:     # not seen end-on: in the legend
                    keys.add(key)
            keys |= self._secondary(p, view, child, layer, width)
        return keys
