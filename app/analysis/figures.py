"""Dependency-free figures: a tiny PNG writer (numpy + zlib) and SVG builders.

The PNGs carry their numbers and labels in a built-in 3x5 pixel font; the SVGs have real text
and are meant to be embedded in HTML (they carry no XML namespace, so they are not standalone).
"""

from __future__ import annotations

import struct
import zlib
from html import escape
from pathlib import Path

import numpy as np
import pandas as pd

_FONT = {  # 3 x 5 bitmaps, rows top to bottom
    "0": ("111", "101", "101", "101", "111"),
    "1": ("010", "110", "010", "010", "111"),
    "2": ("111", "001", "111", "100", "111"),
    "3": ("111", "001", "111", "001", "111"),
    "4": ("101", "101", "111", "001", "001"),
    "5": ("111", "100", "111", "001", "111"),
    "6": ("111", "100", "111", "101", "111"),
    "7": ("111", "001", "010", "010", "010"),
    "8": ("111", "101", "111", "101", "111"),
    "9": ("111", "101", "111", "001", "111"),
    "A": ("010", "101", "111", "101", "101"),
    "F": ("111", "100", "110", "100", "100"),
    "H": ("101", "101", "111", "101", "101"),
    "L": ("100", "100", "100", "100", "111"),
    "N": ("110", "101", "101", "101", "101"),
    "S": ("011", "100", "010", "001", "110"),
    "%": ("101", "001", "010", "100", "101"),
    "-": ("000", "000", "111", "000", "000"),
    " ": ("000", "000", "000", "000", "000"),
}

WHITE = (255, 255, 255)
BLACK = (20, 20, 20)
GREY = (170, 170, 170)
BLUE = (33, 102, 172)


def png_bytes(image: np.ndarray) -> bytes:
    """Encode an (height, width, 3) uint8 RGB array as a PNG file."""
    image = np.ascontiguousarray(image, dtype=np.uint8)
    if image.ndim != 3 or image.shape[2] != 3:
        raise ValueError(f"expected an (h, w, 3) RGB array, got shape {image.shape}")
    h, w, _ = image.shape
    raw = np.concatenate([np.zeros((h, 1), np.uint8), image.reshape(h, w * 3)], axis=1)

    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(raw.tobytes(), 9))
        + chunk(b"IEND", b"")
    )


def write_png(path: str | Path, image: np.ndarray) -> Path:
    """Write an RGB array as a PNG file."""
    path = Path(path)
    path.write_bytes(png_bytes(image))
    return path


def draw_text(image: np.ndarray, text: str, x: int, y: int, scale: int = 3, color=BLACK) -> None:
    """Stamp text (digits, %, -, and A F H L N S) at pixel (x, y), top left, in place."""
    for i, char in enumerate(text.upper()):
        glyph = _FONT.get(char, _FONT[" "])
        for row, bits in enumerate(glyph):
            for col, bit in enumerate(bits):
                if bit == "1":
                    top, left = y + row * scale, x + (4 * i + col) * scale
                    image[top : top + scale, left : left + scale] = color


def text_width(text: str, scale: int = 3) -> int:
    """Pixel width of ``draw_text`` output."""
    return (4 * len(text) - 1) * scale


def _half_up(value: float) -> int:
    return int(np.floor(value + 0.5 + 1e-9))


def _shade(fraction: float) -> tuple[int, int, int]:
    f = 0.0 if np.isnan(fraction) else float(np.clip(fraction, 0, 1))
    return tuple(int(round(w + (b - w) * f)) for w, b in zip(WHITE, BLUE, strict=True))


def heatmap_png(percent: pd.DataFrame, cell: int = 64) -> np.ndarray:
    """A recognition matrix as an RGB image: rows emitted, columns perceived, shade = row %."""
    labels_r = [str(i)[0] for i in percent.index]
    labels_c = [str(c)[0] for c in percent.columns]
    r, c = percent.shape
    margin = 40
    image = np.full((margin + r * cell + 8, margin + c * cell + 8, 3), 255, np.uint8)
    values = percent.to_numpy(dtype=float)
    for i in range(r):
        for j in range(c):
            top, left = margin + i * cell, margin + j * cell
            image[top : top + cell, left : left + cell] = _shade(values[i, j] / 100)
            if not np.isnan(values[i, j]):
                text = str(_half_up(values[i, j]))
                ink = WHITE if values[i, j] > 55 else BLACK
                draw_text(
                    image,
                    text,
                    left + (cell - text_width(text)) // 2,
                    top + cell // 2 - 7,
                    color=ink,
                )
    for k in range(r + 1):
        image[margin + k * cell, margin : margin + c * cell + 1] = GREY
    for k in range(c + 1):
        image[margin : margin + r * cell + 1, margin + k * cell] = GREY
    for i, name in enumerate(labels_r):
        draw_text(image, name, 14, margin + i * cell + cell // 2 - 7)
    for j, name in enumerate(labels_c):
        draw_text(image, name, margin + j * cell + cell // 2 - 4, 12)
    return image


def hit_rate_png(rates: pd.DataFrame, chance: float | None = None) -> np.ndarray:
    """Bars of hit rate with Wilson interval whiskers (columns rate, wilson_low, wilson_high)."""
    names = [str(i)[0] if str(i) != "Overall" else "ALL" for i in rates.index]
    width, bar, gap, height, margin = 0, 36, 28, 240, 36
    width = margin + len(names) * (bar + gap) + gap
    image = np.full((height + 2 * margin, width, 3), 255, np.uint8)
    base = margin + height

    def y_of(v: float) -> int:
        return int(round(base - height * float(np.clip(v, 0, 1))))

    image[margin : base + 1, margin - 2] = GREY
    image[base, margin - 2 : width - gap // 2] = GREY
    for tick in (0.0, 0.5, 1.0):
        image[y_of(tick), margin - 8 : margin - 2] = GREY
        label = f"{tick:.0%}"[:-1]
        draw_text(image, label, margin - 10 - text_width(label, 2), y_of(tick) - 5, scale=2)
    for k, (name, row) in enumerate(zip(names, rates.itertuples(), strict=True)):
        left = margin + gap + k * (bar + gap)
        if not np.isnan(row.rate):
            image[y_of(row.rate) : base, left : left + bar] = BLUE
            lo, hi = y_of(row.wilson_high), y_of(row.wilson_low)
            mid = left + bar // 2
            image[lo : hi + 1, mid - 1 : mid + 2] = BLACK
            image[lo : lo + 2, mid - 8 : mid + 9] = BLACK
            image[hi - 1 : hi + 1, mid - 8 : mid + 9] = BLACK
            text = str(_half_up(100 * row.rate))
            draw_text(image, text, left + (bar - text_width(text, 2)) // 2, lo - 14, scale=2)
        draw_text(image, name, left + (bar - text_width(name)) // 2, base + 10)
    if chance is not None:
        y = y_of(chance)
        for x0 in range(margin, width - gap // 2, 10):
            image[y, x0 : x0 + 5] = (200, 40, 40)
    return image


def heatmap_svg(percent: pd.DataFrame, counts: pd.DataFrame, title: str, cell: int = 64) -> str:
    """A recognition matrix as an SVG heat map with row % and counts in the cells."""
    r, c = percent.shape
    left, top = 90, 70
    w, h = left + c * cell + 20, top + r * cell + 20
    out = [
        f'<svg width="{w}" height="{h}" '
        f'viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">',
        f'<text x="{left}" y="18" font-size="14" font-weight="bold">{escape(title)}</text>',
        f'<text x="{left + c * cell / 2}" y="38" text-anchor="middle">perceived</text>',
        f'<text x="16" y="{top + r * cell / 2}" text-anchor="middle" '
        f'transform="rotate(-90 16 {top + r * cell / 2})">emitted</text>',
    ]
    for j, name in enumerate(percent.columns):
        x = left + j * cell + cell / 2
        out.append(f'<text x="{x}" y="{top - 8}" text-anchor="middle">{escape(str(name))}</text>')
    for i, name in enumerate(percent.index):
        y = top + i * cell + cell / 2 + 4
        out.append(f'<text x="{left - 6}" y="{y}" text-anchor="end">{escape(str(name))}</text>')
        for j in range(c):
            value = float(percent.iat[i, j])
            fill = "#{:02x}{:02x}{:02x}".format(*_shade(value / 100))
            x0, y0 = left + j * cell, top + i * cell
            out.append(
                f'<rect x="{x0}" y="{y0}" width="{cell}" height="{cell}" fill="{fill}" '
                f'stroke="#aaa"/>'
            )
            if not np.isnan(value):
                ink = "#fff" if value > 55 else "#111"
                out.append(
                    f'<text x="{x0 + cell / 2}" y="{y0 + cell / 2}" text-anchor="middle" '
                    f'fill="{ink}">{_half_up(value)}%</text>'
                    f'<text x="{x0 + cell / 2}" y="{y0 + cell / 2 + 15}" text-anchor="middle" '
                    f'fill="{ink}" font-size="10">n={int(counts.iat[i, j])}</text>'
                )
    out.append("</svg>")
    return "\n".join(out)


def hit_rate_svg(rates: pd.DataFrame, chance: float | None, title: str) -> str:
    """Hit rates as bars with Wilson interval whiskers and a dashed chance line."""
    bar, gap, height, left, top = 44, 26, 220, 50, 40
    n = len(rates)
    w, h = left + n * (bar + gap) + gap, top + height + 50

    def y_of(v: float) -> float:
        return top + height * (1 - float(np.clip(v, 0, 1)))

    out = [
        f'<svg width="{w}" height="{h}" '
        f'viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">',
        f'<text x="{left}" y="18" font-size="14" font-weight="bold">{escape(title)}</text>',
        f'<line x1="{left}" y1="{top}" x2="{left}" y2="{top + height}" stroke="#888"/>',
        f'<line x1="{left}" y1="{top + height}" x2="{w - 8}" y2="{top + height}" stroke="#888"/>',
    ]
    for tick in (0, 0.25, 0.5, 0.75, 1):
        y = y_of(tick)
        out.append(
            f'<line x1="{left - 4}" y1="{y}" x2="{left}" y2="{y}" stroke="#888"/>'
            f'<text x="{left - 6}" y="{y + 4}" text-anchor="end">{tick:.0%}</text>'
        )
    for k, (name, row) in enumerate(zip(rates.index, rates.itertuples(), strict=True)):
        x0 = left + gap + k * (bar + gap)
        mid = x0 + bar / 2
        if not np.isnan(row.rate):
            y, lo, hi = y_of(row.rate), y_of(row.wilson_high), y_of(row.wilson_low)
            out.append(
                f'<rect x="{x0}" y="{y}" width="{bar}" height="{top + height - y}" '
                f'fill="#2166ac"/>'
                f'<line x1="{mid}" y1="{lo}" x2="{mid}" y2="{hi}" stroke="#111" '
                f'stroke-width="2"/>'
                f'<line x1="{mid - 8}" y1="{lo}" x2="{mid + 8}" y2="{lo}" stroke="#111"/>'
                f'<line x1="{mid - 8}" y1="{hi}" x2="{mid + 8}" y2="{hi}" stroke="#111"/>'
                f'<text x="{mid}" y="{lo - 5}" text-anchor="middle">'
                f"{_half_up(100 * row.rate)}%</text>"
            )
        out.append(
            f'<text x="{mid}" y="{top + height + 16}" text-anchor="middle">'
            f"{escape(str(name))}</text>"
        )
    if chance is not None:
        y = y_of(chance)
        out.append(
            f'<line x1="{left}" y1="{y}" x2="{w - 8}" y2="{y}" stroke="#c82828" '
            f'stroke-dasharray="6 4"/>'
            f'<text x="{w - 8}" y="{y - 4}" text-anchor="end" fill="#c82828">chance</text>'
        )
    out.append("</svg>")
    return "\n".join(out)
