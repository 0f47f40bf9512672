"""The speed-against-error plot, drawn with QPainter on an offscreen QImage (no extra dependency)."""

from __future__ import annotations

import math
import os
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from PySide6.QtCore import QPointF, QRectF, Qt  # noqa: E402
from PySide6.QtGui import QColor, QFont, QGuiApplication, QImage, QPainter, QPen  # noqa: E402

_COLOURS = {"fp32": "#1f77b4", "fp24": "#ff7f0e", "fp16": "#d62728"}
_MARKERS = {"rgba8": "o", "rgba16f": "s", "rgba32f": "^"}


def speed_vs_error(points: list[dict], path: Path, width: int = 900, height: int = 560) -> None:
    """x: median frame time (ms, log); y: max error in 1/255 steps (log); one point per mode/target."""
    _app = QGuiApplication.instance() or QGuiApplication([])
    image = QImage(width, height, QImage.Format.Format_ARGB32)
    image.fill(QColor("white"))
    p = QPainter(image)
    p.setRenderHint(QPainter.RenderHint.Antialiasing)
    left, top, right, bottom = 80, 40, width - 200, height - 60
    p.setFont(QFont("DejaVu Sans", 10))
    p.drawText(QRectF(0, 5, width, 25), Qt.AlignmentFlag.AlignCenter, "Speed against error (sample library)")
    if points:
        xs = [max(pt["median_ms"], 1e-3) for pt in points]
        ys = [max(pt["max_error"] * 255, 1e-3) for pt in points]
        x0, x1 = math.log10(min(xs)) - 0.1, math.log10(max(xs)) + 0.1
        y0, y1 = math.log10(min(ys)) - 0.2, math.log10(max(ys)) + 0.2

        def at(x: float, y: float) -> QPointF:
            fx = (math.log10(x) - x0) / max(x1 - x0, 1e-9)
            fy = (math.log10(y) - y0) / max(y1 - y0, 1e-9)
            return QPointF(left + fx * (right - left), bottom - fy * (bottom - top))

        p.setPen(QPen(QColor("#888888"), 1, Qt.PenStyle.DashLine))
        one = at(min(xs), 1.0)
        if top <= one.y() <= bottom:
            p.drawLine(QPointF(left, one.y()), QPointF(right, one.y()))
            p.drawText(QPointF(right - 60, one.y() - 4), "1/255")
        for pt, x, y in zip(points, xs, ys, strict=True):
            c = at(x, y)
            p.setPen(QPen(QColor(_COLOURS.get(pt["precision"], "black")), 2))
            p.setBrush(QColor(_COLOURS.get(pt["precision"], "black")))
            marker = _MARKERS.get(pt["target"], "o")
            if marker == "o":
                p.drawEllipse(c, 5, 5)
            elif marker == "s":
                p.drawRect(QRectF(c.x() - 5, c.y() - 5, 10, 10))
            else:
                p.drawPolygon([QPointF(c.x(), c.y() - 6), QPointF(c.x() - 6, c.y() + 5), QPointF(c.x() + 6, c.y() + 5)])
        p.setPen(QPen(QColor("black"), 1))
        p.drawText(QPointF(left, bottom + 20), f"{10 ** x0:.2f} ms")
        p.drawText(QPointF(right - 60, bottom + 20), f"{10 ** x1:.2f} ms")
        p.drawText(QPointF(5, bottom), f"{10 ** y0:.3f}")
        p.drawText(QPointF(5, top + 10), f"{10 ** y1:.1f}")
        legend_y = top
        for name, colour in _COLOURS.items():
            p.setPen(QPen(QColor(colour), 2))
            p.drawText(QPointF(right + 20, legend_y + 12), f"● {name}")
            legend_y += 18
        p.setPen(QPen(QColor("black"), 1))
        for target, marker in _MARKERS.items():
            p.drawText(QPointF(right + 20, legend_y + 12), f"{ {'o': '●', 's': '■', '^': '▲'}[marker]} {target}")
            legend_y += 18
    p.setPen(QPen(QColor("black"), 1))
    p.setBrush(Qt.BrushStyle.NoBrush)
    p.drawRect(QRectF(left, top, right - left, bottom - top))
    p.drawText(QRectF(left, height - 30, right - left, 20), Qt.AlignmentFlag.AlignCenter, "median frame time (ms, log)")
    p.save()
    p.translate(20, (top + bottom) / 2)
    p.rotate(-90)
    p.drawText(QRectF(-150, -10, 300, 20), Qt.AlignmentFlag.AlignCenter, "max error (1/255 steps, log)")
    p.restore()
    p.end()
    if not image.save(str(path)):
        raise OSError(f"cannot write {path}")
