"""Shared helpers of the accuracy tests: compile real HLSL and run it through either back end."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from shazzam.compiler.back.reference import TraceEntry, trace_pixel
from shazzam.compiler.back.reference_sampling import SampledImage
from shazzam.compiler.pipeline import Build, BuildOptions, build_effect
from shazzam.runtime.effect import Renderer
from shazzam.runtime.oracle import reference_registers, render_reference


def build(source: str, profile: str = "ps_2_0", filename: str = "Effect.fx") -> Build:
    """Compile HLSL; the test fails with the diagnostics if it does not compile."""
    result = build_effect(source, filename, BuildOptions(profile=profile, languages=()))
    messages = "\n".join(f"{d.code}: {d.message} ({d.span})" for d in result.diagnostics)
    assert result.ok and result.metadata is not None and result.glsl is not None, messages
    return result


def reference(
    b: Build,
    size: tuple[int, int] = (4, 4),
    *,
    values: Mapping[str, object] | None = None,
    inputs: Mapping[int, np.ndarray] | None = None,
    dtype: type = np.float64,
    **sampler_state,
) -> np.ndarray:
    """The float64 reference's raw output (h, w, 4)."""
    return render_reference(
        b.compilation.module, b.metadata, size, values=values, inputs=inputs,
        mipmapped=b.glsl.mipmapped_samplers, dtype=dtype, **sampler_state,
    )  # fmt: skip


def gpu(
    renderer: Renderer,
    b: Build,
    size: tuple[int, int] = (4, 4),
    *,
    values: Mapping[str, object] | None = None,
    inputs: Mapping[int, np.ndarray] | None = None,
) -> np.ndarray:
    """The GLSL back end's raw output on llvmpipe (h, w, 4), from an RGBA32F target."""
    effect = renderer.effect(b.glsl, b.metadata)
    for name, value in (values or {}).items():
        effect.set(name, value)
    for reg, image in (inputs or {}).items():
        effect.set_input(reg, np.ascontiguousarray(image))
    return effect.render(size, float_output=True).astype(np.float64)


def trace(
    b: Build,
    size: tuple[int, int],
    pixel: tuple[int, int],
    *,
    values: Mapping[str, object] | None = None,
    inputs: Mapping[int, np.ndarray] | None = None,
) -> tuple[np.ndarray, list[TraceEntry]]:
    """trace_pixel with the oracle's register file and sampler defaults."""
    samplers = {reg: SampledImage(np.asarray(img, np.float64)) for reg, img in (inputs or {}).items()}
    return trace_pixel(b.compilation.module, size, pixel, reference_registers(b.metadata, values), samplers)


def pixel_shader(body: str, header: str = "") -> str:
    """A whole effect around a main body that sees `uv` (TEXCOORD) and returns a float4."""
    return f"{header}\nfloat4 main(float2 uv : TEXCOORD) : COLOR\n{{\n{body}\n}}\n"


# --------------------------------------------------------------------------- float test pictures
def _grid(w: int, h: int) -> tuple[np.ndarray, np.ndarray]:
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    return (x + 0.5) / w, (y + 0.5) / h


def _premultiplied(rgb: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    rgba = np.concatenate([np.clip(rgb, 0, 1) * alpha[..., None], alpha[..., None]], axis=-1)
    return rgba.astype(np.float32)


def photo(w: int, h: int) -> np.ndarray:
    """For s0: every hue left to right, dark to light downwards, a bright disc, a hard-edged dark
    block, fine stripes, a transparent corner and a band of partial transparency."""
    u, v = _grid(w, h)
    hue = np.clip(np.abs(((u[..., None] + np.array([0.0, 2 / 3, 1 / 3])) % 1.0) * 6.0 - 3.0) - 1.0, 0, 1)
    value = 0.15 + 0.8 * v
    rgb = hue * value[..., None] * 0.85 + (0.1 * value)[..., None]
    sun = np.clip(1.0 - np.hypot((u - 0.75) * 4 / 3, v - 0.3) / 0.12, 0, 1) ** 0.5
    rgb = rgb * (1 - sun[..., None]) + sun[..., None] * np.array([1.0, 0.97, 0.85])
    rgb[(np.abs(u - 0.25) < 0.1) & (np.abs(v - 0.65) < 0.12)] = (0.08, 0.1, 0.16)
    stripes = (np.abs(v - 0.12) < 0.06) & (u > 0.3)
    rgb[stripes] *= (0.6 + 0.4 * (np.sin(u * w * 1.7) > 0))[stripes][..., None]
    alpha = np.ones_like(u)
    alpha[(u < 0.12) & (v < 0.16)] = 0.0
    alpha[v > 0.9] = np.clip(u * 1.2, 0, 1)[v > 0.9]
    return _premultiplied(rgb, alpha)


def waves(w: int, h: int) -> np.ndarray:
    """For s1: smooth opaque concentric waves (a second photo, a displacement or normal map)."""
    u, v = _grid(w, h)
    wave = 0.5 + 0.5 * np.cos(np.hypot(u - 0.4, v - 0.55) * 28.0)
    return _premultiplied(np.stack([0.2 + 0.7 * wave, 0.3 + 0.5 * u, 0.9 - 0.6 * wave * v], -1), np.ones_like(u))


def checks(w: int, h: int) -> np.ndarray:
    """For s2 and s3: a soft checkerboard whose alpha falls off towards the right."""
    u, v = _grid(w, h)
    c = (np.floor(u * 8) + np.floor(v * 6)) % 2
    return _premultiplied(np.stack([0.2 + 0.6 * c, 0.7 - 0.4 * c, 0.35 + 0.3 * v], -1), 1.0 - 0.7 * u)


def input_pictures(w: int, h: int) -> dict[int, np.ndarray]:
    """Float32 premultiplied inputs for samplers s0..s7 (register n reads picture n % 4)."""
    pictures = [photo(w, h), waves(w, h), checks(w, h), np.ascontiguousarray(checks(w, h)[:, ::-1])]
    return {n: pictures[n % 4] for n in range(8)}
