"""The vectors at a clicked pixel, drawn over the image: N, V, and for each light L and R, the
shadow rays (solid when they reach the light, dashed and crossed when blocked), the refracted
and mirror rays to their hits; with a legend. Geometry comes from core's ray tree; the arrows
are the scene's vectors projected through the eye onto the canvas (app.projection)."""
from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QFont, QPainterPath, QPen, QPolygonF

from rayscope.core.explain.pixel_tree import LightStatus, RayKind
from rayscope.core.explain.projection import sphere_outline, to_pixel

COLORS = {"N": QColor(80, 160, 255), "V": QColor(255, 255, 255), "L": QColor(255, 220, 0),
          "R": QColor(255, 90, 200), "shadow": QColor(255, 220, 0), "refracted": QColor(0, 230, 230),
          "mirror": QColor(255, 150, 40), "blocked": QColor(255, 70, 70)}
LEGEND = [("N", "normal N"), ("V", "V (toward the eye)"), ("L", "L (toward the light)"),
          ("R", "R (reflected L)"), ("blocked", "blocked shadow ray"), ("refracted", "refracted ray"),
          ("mirror", "mirror ray")]
MARGIN = 4                 # arrows and labels stay this far inside the view
ARROW_FRACTION = 0.18      # an arrow is this fraction of the canvas side long in the scene


def hit_rays(ray, whole):
    """The rays whose hits get vectors: the primary ray, or with `whole` every ray of the tree."""
    return [r for r in (ray.walk() if whole else [ray]) if r.hit is not None]


def arrows(scene, tree, whole=False):
    """The arrows at the primary hit (with `whole`, at every hit of the tree, each name followed by
    its ray's depth: 'N·2'): [(name, start, end)] in pixel coordinates (floats)."""
    cam = scene.camera
    length = ARROW_FRACTION * cam.screen_size
    out = []
    for ray in hit_rays(tree.ray, whole):
        hit = ray.hit
        Q = hit.Q
        start = to_pixel(cam, Q)
        if start is None:
            continue
        depth = f"·{ray.depth}" if whole else ""

        def add(name, v):
            end = to_pixel(cam, [Q[k] + length * v[k] for k in range(3)])
            if end is not None:
                out.append((name + depth, start, end))
        add("N", hit.N)
        add("V", hit.V)
        for light in ray.lights:
            if light.status in (LightStatus.LIGHT_AT_Q, LightStatus.NOT_NEEDED):     # no L, or no shadow ray
                continue
            add(f"L{light.light}", light.L)
            if light.NdotL > 0:
                add(f"R{light.light}", light.R)
    return out


def _toward(cam, Q, X):
    """The pixel of X, or, when X is behind the eye, of the farthest point toward it that is not."""
    t = 1.0
    while t > 1e-3:
        end = to_pixel(cam, [Q[k] + t * (X[k] - Q[k]) for k in range(3)])
        if end is not None:
            return end
        t /= 2
    return None


def _inside(a, b, rect):
    """b, or the point where the segment a→b leaves rect (shrunk by MARGIN); a is inside."""
    r = QRectF(rect).adjusted(MARGIN, MARGIN, -MARGIN, -MARGIN)
    t = 1.0
    for lo, hi, start, delta in ((r.left(), r.right(), a.x(), b.x() - a.x()), (r.top(), r.bottom(), a.y(), b.y() - a.y())):
        if start + t * delta > hi and delta > 0:
            t = max(0.0, (hi - start) / delta)
        if start + t * delta < lo and delta < 0:
            t = max(0.0, (lo - start) / delta)
    return a + (b - a) * t


class Overlay:
    def __init__(self, scene, tree, whole=False):
        self.scene, self.tree, self.whole = scene, tree, whole

    def paint(self, p, view):
        ray = self.tree.ray
        font = QFont(p.font())
        points = view.window().font().pointSize()     # the window's: presentation mode is larger
        font.setPointSize(max(12, points))
        font.setBold(True)
        p.setFont(font)
        self.pen = 3 * max(1.0, points / 12)
        i, j = self.tree.pixel
        p.setPen(QPen(QColor(255, 255, 255), 1))
        p.setBrush(Qt.NoBrush)
        p.drawRect(QRectF(view.to_widget(i, j), view.to_widget(i + 1, j + 1)))
        if ray.hit is None:
            at = view.to_widget(i + 1, j + 1) + QPointF(6, 18)
            if at.x() > view.image_rect().center().x():      # keep the label inside the image
                at -= QPointF(p.fontMetrics().horizontalAdvance("miss: the background") + 18, 0)
            if at.y() > view.image_rect().center().y():
                at -= QPointF(0, 30)
            self._label(p, at, "miss: the background", QColor(255, 255, 255), view)
            self._legend(p, view)
            return
        self._secondary(p, view, ray)
        Q = ray.hit.Q
        for light in ray.lights:
            if light.reaches:
                self._shadow(p, view, Q, light)
        for name, a, b in arrows(self.scene, self.tree, self.whole):
            color = COLORS[name[0]]
            if name.startswith("V") and abs(a[0] - b[0]) + abs(a[1] - b[1]) < 2:
                c = view.to_widget(*a)          # V points at the eye: seen end-on
                p.setPen(QPen(color, 2))
                p.drawEllipse(c, 7, 7)
                p.drawPoint(c)
                self._label(p, c + QPointF(9, -9), name, color, view)
                continue
            self._arrow(p, view.to_widget(*a), view.to_widget(*b), color, name, view)
        for light in ray.lights:              # over the L arrow it shares a direction with
            if not light.reaches:
                self._shadow(p, view, Q, light)
        self._legend(p, view)

    def _shadow(self, p, view, Q, light):
        """A shadow ray that reaches: thin, solid, toward the light (up to the view's border when
        the light is behind the eye). A blocked one in its own style: red, dashed, from Q to the
        point where it meets the blocker, marked with a cross, the blocker outlined."""
        cam = self.scene.camera
        if light.status not in (LightStatus.REACHES, LightStatus.BLOCKED):
            return
        a = to_pixel(cam, Q)
        blocked = not light.reaches and light.blocked_at is not None
        end = light.blocked_at if blocked else light.P
        b = _toward(cam, Q, end)
        if a is None or b is None:
            return
        a, b = view.to_widget(*a), view.to_widget(*b)
        if not blocked:
            p.setPen(QPen(COLORS["shadow"], 1.5))
            p.drawLine(a, _inside(a, b, view.rect()))
            return
        p.setPen(QPen(COLORS["blocked"], 3, Qt.DashLine))
        p.drawLine(a, b)
        p.setPen(QPen(COLORS["blocked"], 3))
        for dx, dy in ((7, 7), (7, -7)):
            p.drawLine(b + QPointF(-dx, -dy), b + QPointF(dx, dy))
        outline = sphere_outline(cam, self.scene.spheres[light.blocked_by])
        if outline:
            path = QPainterPath(view.to_widget(*outline[0]))
            for x, y in outline[1:]:
                path.lineTo(view.to_widget(x, y))
            p.setPen(QPen(COLORS["blocked"], 2, Qt.DotLine))
            p.drawPath(path)
        self._label(p, b + QPointF(10, -10), f"shadow ray to light {light.light} blocked by sphere {light.blocked_by}",
                    COLORS["blocked"], view)

    def _secondary(self, p, view, ray):
        cam = self.scene.camera
        for child in ray.children:
            color = COLORS["mirror" if child.kind is RayKind.MIRROR else "refracted"]
            O, d = child.origin, child.direction
            end = child.hit.Q if child.hit else [O[k] + cam.screen_size * d[k] for k in range(3)]
            a, b = to_pixel(cam, O), to_pixel(cam, end)
            if a is not None and b is not None:
                p.setPen(QPen(color, 2, Qt.SolidLine if child.hit else Qt.DashDotLine))
                p.drawLine(view.to_widget(*a), view.to_widget(*b))
                p.setBrush(color)
                p.drawEllipse(view.to_widget(*b), 3, 3)
                p.setBrush(Qt.NoBrush)
            self._secondary(p, view, child)

    def _arrow(self, p, a, b, color, name, view):
        b = _inside(a, b, QRectF(view.rect()).adjusted(14, 14, -14, -14))   # room for the label
        p.setPen(QPen(color, self.pen))
        p.drawLine(a, b)
        v = b - a
        n = (v.x() ** 2 + v.y() ** 2) ** 0.5
        if n < 1:
            return
        u = v / n
        w = QPointF(-u.y(), u.x())
        k = self.pen / 3
        head = QPolygonF([b, b - u * 12 * k + w * 5 * k, b - u * 12 * k - w * 5 * k])
        p.setBrush(color)
        p.drawPolygon(head)
        p.setBrush(Qt.NoBrush)
        self._label(p, b + u * 8, name, color, view)

    def _label(self, p, at, text, color, view=None):
        rect = p.fontMetrics().boundingRect(text)
        box = QRectF(at.x() - 2, at.y() - rect.height() + 2, rect.width() + 6, rect.height() + 2)
        if view is not None:                 # keep the whole label in the view
            r = QRectF(view.rect()).adjusted(MARGIN, MARGIN, -MARGIN, -MARGIN)
            dx = max(0.0, r.left() - box.left()) - max(0.0, box.right() - r.right())
            dy = max(0.0, r.top() - box.top()) - max(0.0, box.bottom() - r.bottom())
            box.translate(dx, dy)
            at = QPointF(at.x() + dx, at.y() + dy)
        p.fillRect(box, QColor(0, 0, 0, 150))
        p.setPen(color)
        p.drawText(QPointF(at.x() + 1, at.y()), text)

    def _drawn(self):
        """The legend's keys of what this overlay draws."""
        ray = self.tree.ray
        if ray.hit is None:
            return []
        keys = {"N", "V"} | {name[0] for name, _, _ in arrows(self.scene, self.tree)}
        keys |= {"blocked" for light in ray.lights if not light.reaches and light.blocked_at is not None}
        keys |= {"mirror" if r.kind is RayKind.MIRROR else "refracted" for r in ray.walk() if r is not ray}
        return [key for key, _ in LEGEND if key in keys]

    def _legend(self, p, view):
        shown = self._drawn()
        if not shown:
            return
        font = QFont(p.font())
        font.setPointSize(max(10, view.window().font().pointSize() - 2))
        p.setFont(font)
        r = view.image_rect()
        step = p.fontMetrics().height() + 2
        y = r.bottom() - 8 - step * (len(shown) - 1)
        for key, text in (entry for entry in LEGEND if entry[0] in shown):
            self._label(p, QPointF(r.left() + 8, y), "■ " + text, COLORS[key])
            y += step
