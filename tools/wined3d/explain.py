"""Which of a sample's differing pixels sit on a discontinuity of the effect itself.

A pixel where wined3d and our preview disagree by more than 1/255 is *at a discontinuity* when the
project's float64 numpy reference (compiler/back/reference.py) moves it by more than 1/255 under
a perturbation no renderer is held to (both compared as the RGBA8 bytes a target stores):

- the same program computed in float32;
- TEXCOORD0 moved a few float32 steps (1 and 16 steps, about 1e-6 near uv = 1, along each axis,
  1 step along each diagonal): a GPU interpolates uv only to within about a step;
- one input's sampled colour moved 1 or 16 float32 steps (a relative 1e-6), its rgb and its alpha
  separately: the bytes are the same in both renderers, but a `c.rgb / c.a`, a `pow` (exp2 of
  log2 on a GPU) or a sum of two inputs is computed to within a few steps, not exactly, so a
  value that lands exactly on a `step`/`floor` edge (75/120 = 0.625, 60/120 = 0.5) may fall
  either side of it.

Where a `floor`, a posterize level or a threshold lands exactly on such an edge either side is
right. A differing pixel that no perturbation moves is a real mismatch. The reference is the
judge; its unperturbed inputs are the 8-bit pictures both renderers get, filtered as an RGBA8
texture is (`unorm8_filtering`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from shazzam.compiler import ir
from shazzam.compiler.metadata import EffectMetadata
from shazzam.runtime.oracle import quantize, render_reference

# TEXCOORD0 nudges in float32 steps of (u, v): one step each way on each axis and diagonal, and
# 16 steps on each axis (16 ulps of a uv in 0.5..1 is about 1e-6).
UV_STEPS = (
    (1, 0), (-1, 0), (0, 1), (0, -1),
    (1, 1), (-1, -1), (1, -1), (-1, 1),
    (16, 0), (-16, 0), (0, 16), (0, -16),
)  # fmt: skip
INPUT_STEPS = (1, -1, 16, -16)  # float32 steps of one input's rgb, or of its alpha


@dataclass(frozen=True)
class Split:
    differing: int  # pixels beyond 1/255 between the two renders
    at_discontinuities: int  # of those, pixels the reference itself moves beyond 1/255
    real: tuple[tuple[int, int], ...]  # (x, y) of the others: real mismatches
    got_right: int = 0  # real mismatches where the first render is within 1/255 of the reference
    want_right: int = 0  # ... and where the second one is (the other render is the one off)

    @property
    def only_discontinuities(self) -> bool:
        return self.differing > 0 and not self.real


def differing_pixels(got: np.ndarray, want: np.ndarray) -> np.ndarray:
    """(h, w) pixels of two RGBA8 renders more than 1/255 apart in some channel."""
    return (np.abs(got.astype(int) - want.astype(int)) > 1).any(axis=-1)


def split(differing: np.ndarray, discontinuous: np.ndarray, got_right: np.ndarray | None = None,
          want_right: np.ndarray | None = None) -> Split:
    """Split the `differing` mask by the reference's `discontinuous` mask; `got_right` and
    `want_right` (masks: that render within 1/255 of the reference) say who is off at the rest."""
    real = differing & ~discontinuous
    ys, xs = np.nonzero(real)
    return Split(int(differing.sum()), int((differing & discontinuous).sum()),
                 tuple(zip(xs.tolist(), ys.tolist(), strict=True)),
                 0 if got_right is None else int((real & got_right).sum()),
                 0 if want_right is None else int((real & want_right).sum()))


def discontinuities(module: ir.Module, metadata: EffectMetadata, size: tuple[int, int],
                    inputs: Mapping[int, np.ndarray], values: Mapping[str, object] | None = None) -> np.ndarray:
    """(h, w) pixels whose reference output moves beyond 1/255 under float32 or a nudge."""
    return _reference(module, metadata, size, inputs, values)[1]


def _reference(module: ir.Module, metadata: EffectMetadata, size: tuple[int, int],
               inputs: Mapping[int, np.ndarray], values: Mapping[str, object] | None) -> tuple[np.ndarray, np.ndarray]:
    """The exact reference output (raw, h x w x 4) and its discontinuous pixels."""
    def reference(**kwargs) -> np.ndarray:
        kwargs.setdefault("inputs", inputs)
        return render_reference(module, metadata, size, values=values, unorm8_filtering=True, **kwargs)

    exact = reference()
    perturbed = [reference(dtype=np.float32)] + [reference(uv_ulps=step) for step in UV_STEPS]
    for register in inputs:
        for channels in (slice(0, 3), slice(3, 4)):
            for steps in INPUT_STEPS:
                moved = dict(inputs)
                moved[register] = nudged(inputs[register], channels, steps)
                perturbed.append(reference(inputs=moved))
    # Judged in bytes, as the renders are: a raw jump of exactly 1/255 from 89.5 to 88.5 is
    # 90 against 88 once stored (FrostedGlass at 41x29 has one such pixel).
    stored = quantize(exact)
    mask = np.zeros(stored.shape[:2], bool)
    for other in perturbed:
        mask |= differing_pixels(quantize(other), stored)
    return exact, mask


def nudged(image: np.ndarray, channels: slice, steps: int) -> np.ndarray:
    """An RGBA8 picture as float32 0..1 with `channels` moved `steps` float32 steps (down if < 0)."""
    out = (image.astype(np.float64) / 255.0).astype(np.float32)
    toward = np.float32(np.inf if steps > 0 else -np.inf)
    for _ in range(abs(steps)):
        out[..., channels] = np.nextafter(out[..., channels], toward)
    return out


def explain(got: np.ndarray, want: np.ndarray, module: ir.Module, metadata: EffectMetadata,
            inputs: Mapping[int, np.ndarray], values: Mapping[str, object] | None = None) -> Split:
    """The split of two RGBA8 renders' differing pixels (h, w, 4 each) for this effect."""
    differing = differing_pixels(got, want)
    if not differing.any():
        return Split(0, 0, ())
    size = (got.shape[1], got.shape[0])
    exact, discontinuous = _reference(module, metadata, size, inputs, values)
    reference = quantize(exact)
    return split(differing, discontinuous, ~differing_pixels(got, reference), ~differing_pixels(want, reference))
