"""Table 3: speed against error for each precision mode and render target, over the library.

Error is measured against the float64 reference evaluation of the same effect, inputs and
parameters, after the target's own storage (RGBA8 quantises, float targets keep the value):
both sides are clamped to 0..1 first, as WPF's output is.
"""

from __future__ import annotations

import statistics

import numpy as np
from corpus import Shader
from render_bench import test_image
from shazzam.compiler.back.glsl import emit_glsl
from shazzam.compiler.pipeline import BuildOptions, build_effect
from shazzam.runtime.effect import Renderer
from shazzam.runtime.oracle import quantize, render_reference
from timing import median_time, table

PRECISIONS = ("fp32", "fp24", "fp16")
TARGETS = ("rgba8", "rgba16f", "rgba32f")


def _render(effect, size: tuple[int, int], target: str) -> np.ndarray:
    if target == "rgba8":
        return effect.render(size).astype(np.float64) / 255.0
    raw = effect.render(size, target=target).astype(np.float64)
    return np.clip(np.nan_to_num(raw, nan=0.0), 0.0, 1.0)


def run(renderer: Renderer, shaders: list[Shader], size: tuple[int, int], repeats: int) -> tuple[str, list[dict]]:
    points: list[dict] = []
    per_mode: dict[tuple[str, str], dict[str, list[float]]] = {}
    worst: dict[tuple[str, str], tuple[float, str]] = {}
    for shader in shaders:
        build = build_effect(shader.source, shader.name, BuildOptions(profile=shader.profile))
        # Float inputs: llvmpipe filters 8-bit textures in 8-bit fixed point (NOTES.md), which would
        # count the texture unit's rounding as the shader's error.
        images = {s.register: test_image(*size, seed=s.register).astype(np.float32) / 255 for s in build.metadata.samplers}
        reference = render_reference(
            build.compilation.module, build.metadata, size, inputs=images, mipmapped=build.glsl.mipmapped_samplers
        )
        exact = {
            "rgba8": quantize(reference).astype(np.float64) / 255.0,
            "rgba16f": np.clip(np.nan_to_num(reference, nan=0.0), 0.0, 1.0),
            "rgba32f": np.clip(np.nan_to_num(reference, nan=0.0), 0.0, 1.0),
        }
        for precision in PRECISIONS:
            try:
                shader_glsl = emit_glsl(build.compilation.module, precision=precision)
            except ValueError:
                continue  # this precision mode is not available in the GLSL back end
            effect = renderer.effect(shader_glsl, build.metadata)
            for reg, img in images.items():
                effect.set_input(reg, img)
            for target in TARGETS:
                got = _render(effect, size, target)
                err = np.abs(got - exact[target])
                seconds = median_time(lambda e=effect, t=target: _render(e, size, t), repeats, warmup=1)
                stats = per_mode.setdefault((precision, target), {"time": [], "max": [], "mean": [], "beyond": []})
                stats["time"].append(seconds)
                stats["max"].append(float(err.max()))
                stats["mean"].append(float(err.mean()))
                stats["beyond"].append(float((err > 1 / 255 + 1e-9).mean()))
                if float(err.max()) > worst.get((precision, target), (-1.0, ""))[0]:
                    worst[(precision, target)] = (float(err.max()), shader.name)
            for reg in images:
                effect.set_input(reg, None)
    rows = []
    for (precision, target), s in per_mode.items():
        within = sum(1 for m in s["max"] if m <= 1 / 255 + 1e-9)
        row = {
            "precision": precision,
            "target": target,
            "median_ms": statistics.median(s["time"]) * 1000,
            "max_error": max(s["max"]),
            "mean_error": statistics.mean(s["mean"]),
            "within": within,
            "count": len(s["max"]),
            "worst": worst[(precision, target)][1],
            "beyond": max(s["beyond"]),
        }
        points.append(row)
        rows.append(
            [
                precision,
                target,
                f"{row['median_ms']:.2f}",
                f"{row['max_error'] * 255:.2f}/255",
                f"{row['mean_error'] * 255:.4f}/255",
                f"{within}/{len(s['max'])}",
                f"{row['beyond'] * 100:.2f} %",
                row["worst"],
            ]
        )
    text = (
        f"Each sample at {size[0]}x{size[1]} with its defaults on the benchmark's test image (float32 textures); error = |GPU - float64 "
        "reference| after both are clamped (and, for RGBA8, the reference rounded to bytes as the target stores it). "
        "Targets are real GL render targets (RGBA16F read back as half floats).\n\n"
        + table(
            [
                "precision",
                "target",
                "median frame (ms)",
                "max error",
                "mean error",
                "samples within 1/255",
                "most pixels beyond 1/255 in one sample",
                "worst sample",
            ],
            rows,
        )
    )
    return text, points
