"""Support polygons, the buffered polygon and the thesis's balance correction (figure 7).

All positions are on the ground plane (world x, y), metres. The correction shifts the body
(in y only as the thesis did, or in x and y, its suggested improvement): when the centre of
pressure is inside the support polygon it is moved gradually toward the inside (diagonal) line
of the buffered polygon, when it is outside it is moved there at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robot.geometry import LEGS

DIAGONAL_PARTNER = {"FL": "HR", "FR": "HL", "HL": "FR", "HR": "FL"}
"""The foot diagonally across from each foot."""


def polygon_margin(vertices: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Signed distance (m) of ``point`` (..., 2) from the edges of the convex polygon
    ``vertices`` (..., K, 2) in counter-clockwise order: positive inside, negative outside."""
    v = np.asarray(vertices, dtype=float)
    e = np.roll(v, -1, axis=-2) - v
    n = np.stack([-e[..., 1], e[..., 0]], axis=-1)  # inward normal for CCW
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    d = np.sum((np.asarray(point)[..., None, :] - v) * n, axis=-1)
    return d.min(axis=-1)


def ccw(vertices: np.ndarray) -> np.ndarray:
    """The triangles (..., 3, 2) reordered counter-clockwise."""
    v = np.asarray(vertices, dtype=float)
    a, b, c = v[..., 0, :], v[..., 1, :], v[..., 2, :]
    cross = (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (
        c[..., 0] - a[..., 0]
    )
    return np.where((cross < 0)[..., None, None], v[..., [0, 2, 1], :], v)


def buffered_triangle(triangle: np.ndarray, fraction: float) -> np.ndarray:
    """The support triangle shrunk by ``fraction`` of itself about its incentre (every edge
    moves inward by ``fraction`` times the inradius)."""
    t = np.asarray(triangle, dtype=float)
    a = np.linalg.norm(t[..., 1, :] - t[..., 2, :], axis=-1)
    b = np.linalg.norm(t[..., 2, :] - t[..., 0, :], axis=-1)
    c = np.linalg.norm(t[..., 0, :] - t[..., 1, :], axis=-1)
    w = np.stack([a, b, c], axis=-1)
    incentre = np.sum(w[..., None] * t, axis=-2) / w.sum(axis=-1)[..., None]
    return incentre[..., None, :] + (1.0 - fraction) * (t - incentre[..., None, :])


@dataclass(frozen=True)
class SupportGeometry:
    """The support triangles of a crawl and their buffered inside lines, per sample."""

    triangle: np.ndarray
    """(N, 3, 2) stance feet (counter-clockwise), m."""
    buffered: np.ndarray
    """(N, 3, 2) the buffered (shrunken) triangle, m."""
    line_point: np.ndarray
    """(N, 2) a point on the buffered polygon's inside (diagonal) line, m."""
    line_normal: np.ndarray
    """(N, 2) unit normal of that line pointing into the polygon."""


def support_geometry(
    p_world_feet: np.ndarray, swing_leg: np.ndarray, fraction: float
) -> SupportGeometry:
    """Support triangles of the three stance feet (feet (N, 4, 3), swing leg indices (N,))
    and the inside line of each buffered triangle: its edge across the body, opposite the
    stance foot diagonal to the swing leg."""
    N = len(swing_leg)
    stance = np.array([[j for j in range(4) if j != s] for s in range(4)])[swing_leg]
    tri = np.take_along_axis(p_world_feet[..., :2], stance[..., None], axis=1)
    tri = ccw(tri)
    buf = buffered_triangle(tri, fraction)
    partner = np.array([LEGS.index(DIAGONAL_PARTNER[leg]) for leg in LEGS])[swing_leg]
    apex = p_world_feet[np.arange(N), partner, :2]
    # the edge of the buffered triangle opposite the apex (the foot diagonal to the swing leg)
    tri_apex = np.argmin(np.linalg.norm(tri - apex[:, None, :], axis=-1), axis=1)
    i1, i2 = (tri_apex + 1) % 3, (tri_apex + 2) % 3
    b1 = buf[np.arange(N), i1]
    b2 = buf[np.arange(N), i2]
    e = b2 - b1
    n = np.stack([-e[:, 1], e[:, 0]], axis=1)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    # orient toward the apex
    n *= np.sign(np.sum((apex - b1) * n, axis=1))[:, None]
    return SupportGeometry(triangle=tri, buffered=buf, line_point=b1, line_normal=n)


@dataclass(frozen=True)
class BalanceSettings:
    """How the balance correction moves the body."""

    method: str = "thesis"
    """"thesis": the reactive correction toward the buffered diagonal line (figure 7);
    "zmp": a planned sway whose zero-moment point (cart-table model) stays in the buffered
    polygons (the better balance of chapter 6; pair it with the full centre-of-pressure
    model)."""
    axes: str = "y"
    """"y": the thesis's lateral shift only; "xy": shift along the line's normal."""
    time_constant_s: float = 0.1
    """Time constant of the gradual approach to the inside line while inside, s."""
    max_shift_m: float = 0.12
    """Largest body shift the correction may command (the legs' reach bounds it), m."""
    follow_time_s: float = 0.05
    """With the full centre-of-pressure model the body follows the commanded shift as a
    critically damped system of this time constant (it cannot jump), s."""

    def __post_init__(self) -> None:
        if self.method not in ("thesis", "zmp"):
            raise ValueError(f"balance method must be 'thesis' or 'zmp', got {self.method!r}")
        if self.axes not in ("y", "xy"):
            raise ValueError(f"balance axes must be 'y' or 'xy', got {self.axes!r}")
        if not (self.time_constant_s > 0 and np.isfinite(self.time_constant_s)):
            raise ValueError("balance time_constant_s must be a positive number of seconds")


def _triangle_margin(tri: np.ndarray, x: float, y: float) -> float:
    """polygon_margin for one counter-clockwise triangle, in plain floats (a hot loop)."""
    m = np.inf
    for i in range(3):
        ax, ay = tri[i]
        bx, by = tri[(i + 1) % 3]
        ex, ey = bx - ax, by - ay
        m = min(m, ((x - ax) * -ey + (y - ay) * ex) / np.hypot(ex, ey))
    return float(m)


def balance_step(
    shift: np.ndarray,
    cop: np.ndarray,
    sensitivity: np.ndarray,
    triangle: np.ndarray,
    line_point: np.ndarray,
    line_normal: np.ndarray,
    dt: float,
    settings: BalanceSettings,
) -> np.ndarray:
    """One step of the correction: the new body shift (2,) in the world's x, y, m.

    ``cop`` is the centre of pressure with the current ``shift``; ``sensitivity`` (2,) how
    much the centre of pressure moves per metre of body shift in x and y (less than 1: the
    feet stay put). Inside the support triangle the shift moves a fraction ``dt / time
    constant`` of the way that puts the centre of pressure on the inside line; outside, all
    the way at once.
    """
    nx, ny = float(line_normal[0]), float(line_normal[1])
    cx, cy = float(cop[0]), float(cop[1])
    d = (cx - line_point[0]) * nx + (cy - line_point[1]) * ny  # > 0: inner side of the line
    if settings.axes == "y":
        ux, uy = 0.0, (1.0 if ny >= 0 else -1.0)
    else:
        ux, uy = nx, ny
    gain = sensitivity[0] * ux * nx + sensitivity[1] * uy * ny
    if abs(gain) < 1e-6:
        return np.asarray(shift, dtype=float)
    step = -d / gain
    inside = _triangle_margin(triangle, cx, cy) >= 0
    frac = min(dt / settings.time_constant_s, 1.0) if inside else 1.0
    lim = settings.max_shift_m
    return np.array([
        min(max(shift[0] + frac * step * ux, -lim), lim),
        min(max(shift[1] + frac * step * uy, -lim), lim),
    ])


def closest_point_in_triangle(tri: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(N, 2) the point of each counter-clockwise triangle (N, 3, 2) closest to ``p`` (N, 2):
    ``p`` itself when inside."""
    tri, p = np.asarray(tri, dtype=float), np.asarray(p, dtype=float)
    inside = polygon_margin(tri, p) >= 0
    best = p.copy()
    dist = np.full(len(p), np.inf)
    for i in range(3):
        a, b = tri[:, i], tri[:, (i + 1) % 3]
        e = b - a
        t = np.clip(np.sum((p - a) * e, axis=1) / np.sum(e * e, axis=1), 0.0, 1.0)
        q = a + t[:, None] * e
        d = np.linalg.norm(p - q, axis=1)
        closer = (d < dist) & ~inside
        best[closer] = q[closer]
        dist = np.minimum(dist, d)
    return best


def y_interval(tri: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi) of each triangle's cross-section at x (N,); at an x outside the triangle, the
    cross-section at its nearest x."""
    tri = np.asarray(tri, dtype=float)
    x = np.clip(x, tri[..., 0].min(axis=1), tri[..., 0].max(axis=1))
    lo = np.full(len(x), np.inf)
    hi = np.full(len(x), -np.inf)
    for i in range(3):
        a, b = tri[:, i], tri[:, (i + 1) % 3]
        dx = b[:, 0] - a[:, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (x - a[:, 0]) / dx
        hit = (t >= -1e-12) & (t <= 1 + 1e-12) & (np.abs(dx) > 1e-12)
        y = a[:, 1] + np.clip(t, 0, 1) * (b[:, 1] - a[:, 1])
        lo = np.where(hit, np.minimum(lo, y), lo)
        hi = np.where(hit, np.maximum(hi, y), hi)
    return lo, hi


def plan_zmp_shift(
    zmp0: np.ndarray,
    sensitivity: np.ndarray,
    com_height: float,
    buffered: np.ndarray,
    dt: float,
    axes: str = "y",
) -> np.ndarray:
    """(N, 2) body shift whose zero-moment point stays in the buffered triangles.

    ``zmp0`` (N, 2) is the zero-moment point without a shift and ``sensitivity`` (N, 2) how
    much the centre of mass moves per metre of shift. Cart-table model: a shift d moves the
    zero-moment point by ``k d - (h / g) d''``. The target is the point of each buffered
    triangle nearest ``zmp0`` (along y only for ``axes="y"``), so no sway is planned where none
    is needed; the shift solving ``k d - (h/g) d'' = target - zmp0`` with d'' = 0 at both ends
    is a tridiagonal system (the two-point boundary problem keeps the pendulum's unstable mode
    away).
    """
    from scipy.linalg import solve_banded

    zmp0 = np.asarray(zmp0, dtype=float)
    if axes == "y":
        lo, hi = y_interval(buffered, zmp0[:, 0])
        target = np.stack([zmp0[:, 0], np.clip(zmp0[:, 1], lo, hi)], axis=1)
    else:
        target = closest_point_in_triangle(buffered, zmp0)
    err = target - zmp0
    n = len(err)
    c = com_height / 9.81 / dt**2
    shift = np.zeros((n, 2))
    for axis in range(2):
        if axes == "y" and axis == 0:
            continue
        k = np.asarray(sensitivity, dtype=float)[:, axis]
        ab = np.zeros((3, n))
        ab[0, 1:] = -c
        ab[1, :] = k + 2 * c
        ab[2, :-1] = -c
        # natural ends: the shift's acceleration is zero on the first and last sample
        ab[1, 0], ab[0, 1] = k[0], 0.0
        ab[1, -1], ab[2, -2] = k[-1], 0.0
        shift[:, axis] = solve_banded((1, 1), ab, err[:, axis])
    return shift
