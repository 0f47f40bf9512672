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
