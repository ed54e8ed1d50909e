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
    """Support triangles of the three stance feet (N, 4, 3 feet; N swing indices) and the
    inside line of each buffered triangle: the edge across the body, between the two stance
    feet that are not diagonal to ... each other's absent partner, i.e. the edge opposite the
    foot diagonal to the swing leg."""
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
