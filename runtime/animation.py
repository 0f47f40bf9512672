"""Parameter animation, shared by the editor and `shazzam-render --frames`.

Shazzam's model: a numeric parameter ping-pongs between its minimum and its maximum, easing in
and out at both ends. One period (minimum → maximum → minimum) lasts ``duration`` seconds, so an
image sequence covering ``duration`` loops seamlessly. Booleans do not animate; Int32 values are
rounded to the nearest whole number.
"""

from __future__ import annotations

import math

from shazzam.compiler.metadata import ConstantInfo


def phase(t: float, duration: float) -> float:
    """0 at the start of a period, 1 half-way, back to 0 at its end; eased (cosine) in and out."""
    if not (duration > 0 and math.isfinite(duration)):
        raise ValueError(f"animation duration must be a positive number of seconds, got {duration}")
    if not math.isfinite(t):
        raise ValueError(f"animation time must be a finite number of seconds, got {t}")
    # fmod first: t / duration may overflow (1e308 / 1e-3), and cos(inf) raises
    return 0.5 - 0.5 * math.cos(2.0 * math.pi * (math.fmod(t, duration) / duration))


def animate(constant: ConstantInfo, t: float, duration: float) -> tuple[float, ...]:
    """The constant's value at time t (seconds), in shader units."""
    if constant.dotnet_type == "Boolean":
        return constant.default
    s = phase(t, duration)
    value = tuple(lo + (hi - lo) * s for lo, hi in zip(constant.minimum, constant.maximum, strict=True))
    if constant.dotnet_type == "Int32":
        return tuple(float(math.floor(v + 0.5)) for v in value)
    return value
