"""The two back ends agree over the whole sample library: every `samples/**/*.fx`, rendered with
its defaults, and with every parameter at its minimum and then at its maximum (Colors keep their
defaults), on float32 test pictures through the GLSL back end (llvmpipe, RGBA32F target) and
through the float64 reference, gives the same picture within 1/255 per channel once both are
clamped to 0..1 as an RGBA8 target would (NaN as 0).

Float inputs on both sides (llvmpipe filters 8-bit textures in 8-bit fixed point, the reference
exactly); a second test feeds 8-bit pictures to both, the reference filtering them in llvmpipe's
fixed point (`unorm8_filtering`). A few samples are allowed a small, explained fraction of pixels beyond 1/255: where a
hard threshold (a step, a posterize level, an escape-time iteration) sits exactly on a value that
float32 and float64 round to different sides of. TOLERANCE below lists them; docs/accuracy.md
has the measurements.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from accuracy_helpers import build, gpu, input_pictures, reference
from shazzam.runtime.oracle import render_reference

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = sorted((ROOT / "samples").rglob("*.fx"))
# A power-of-two size: every pixel centre's uv, (x + 0.5) / 2^k, is exact in float32, so where a
# shader cuts a lattice through pixel centres (floor(uv * N) landing on a whole number), both back
# ends see the same whole number. At 48 rows uv is rounded, float32 rounds uv * N onto the whole
# number while float64 stays a hair below it, and the pixel falls into the neighbouring cell: a
# rounding tie, not a semantic difference (docs/accuracy.md measures it).
SIZE = (64, 32)
STEP = 1.0 / 255.0

# sample -> (largest fraction of pixels allowed beyond 1/255, why)
_ESCAPE = (
    "escape-time fractal: up to 160 iterations of z*z + c amplify float32 rounding near the set's "
    "boundary, so a pixel there escapes at a different iteration (or not at all) in float32 and float64"
)
TOLERANCE: dict[str, tuple[float, str]] = {
    "generative/Julia.fx": (0.005, _ESCAPE),
    "generative/Mandelbrot.fx": (0.005, _ESCAPE),
}

# With 8-bit inputs, in addition to TOLERANCE:
TOLERANCE_8BIT: dict[str, tuple[float, str]] = {
    "stylize/Toon.fx": (
        0.002,
        "posterize levels: with 8-bit inputs the luminance of some texels lands exactly on a level "
        "boundary, where float32 and float64 round to different sides (2 of 2048 pixels)",
    ),
}


def _id(path: Path) -> str:
    return path.relative_to(ROOT / "samples").as_posix()


def clamped(raw: np.ndarray) -> np.ndarray:
    return np.clip(np.nan_to_num(raw, nan=0.0), 0.0, 1.0)


@pytest.fixture(scope="module")
def pictures() -> dict[int, np.ndarray]:
    return input_pictures(*SIZE)


def test_the_tolerance_tables_name_only_existing_samples():
    assert set(TOLERANCE) | set(TOLERANCE_8BIT) <= {_id(p) for p in SAMPLES}


def settings(metadata, setting: str) -> dict[str, object]:
    """Parameter values: {} for the defaults, else every non-Color parameter at its minimum or maximum."""
    if setting == "defaults":
        return {}
    values = {}
    for c in metadata.constants:
        bound = getattr(c, setting)
        if c.dotnet_type != "Color" and bound is not None:
            values[c.name] = bound[0] if len(bound) == 1 else tuple(bound)
    return values


@pytest.mark.parametrize("setting", ["defaults", "minimum", "maximum"])
@pytest.mark.parametrize("path", SAMPLES, ids=_id)
def test_sample_renders_the_same_through_both_back_ends(path: Path, setting: str, renderer, pictures):
    text = path.read_text(encoding="utf-8")
    b = build(text, "ps_2_0", path.name)  # the default; a ps_3_0 sample's <profile> tag overrides it
    inputs = {s.register: pictures[s.register] for s in b.metadata.samplers}
    values = settings(b.metadata, setting)
    out = clamped(gpu(renderer, b, SIZE, inputs=inputs, values=values))
    ref = clamped(reference(b, SIZE, inputs=inputs, values=values))
    check(out, ref, *TOLERANCE.get(_id(path), (0.0, "")))


@pytest.mark.parametrize("path", SAMPLES, ids=_id)
def test_sample_renders_the_same_from_8bit_inputs(path: Path, renderer, pictures):
    text = path.read_text(encoding="utf-8")
    b = build(text, "ps_2_0", path.name)  # the default; a ps_3_0 sample's <profile> tag overrides it
    inputs = {s.register: (pictures[s.register] * 255 + 0.5).astype(np.uint8) for s in b.metadata.samplers}
    out = clamped(gpu(renderer, b, SIZE, inputs=inputs))
    ref = render_reference(
        b.compilation.module, b.metadata, SIZE, inputs=inputs, mipmapped=b.glsl.mipmapped_samplers, unorm8_filtering=True
    )
    allowed, why = max(TOLERANCE.get(_id(path), (0.0, "")), TOLERANCE_8BIT.get(_id(path), (0.0, "")))
    check(out, clamped(ref), allowed, why)


def check(out: np.ndarray, ref: np.ndarray, allowed: float, why: str) -> None:
    """At most a fraction `allowed` of the pixels differ by more than 1/255 in any channel."""
    worst = np.abs(out - ref).max(axis=-1)
    # A hair of slack over 1/255 for float32 against float64 rounding of a value that is 1/255 apart.
    off = worst > STEP + 1e-6
    where = np.argwhere(off)[:5].tolist()
    assert off.mean() <= allowed, (
        f"{off.sum()} of {off.size} pixels differ by more than 1/255 (worst {worst.max() * 255:.1f}/255), "
        f"first at (y, x) {where}; allowed {allowed:.2%}{' (' + why + ')' if why else ''}"
    )
