"""Table 2: render time per sample, GLSL on the moderngl context against the numpy reference."""

from __future__ import annotations

import functools
import statistics
import time

import numpy as np
from corpus import Shader
from shazzam.compiler.pipeline import BuildOptions, build_effect
from shazzam.runtime.effect import Renderer
from shazzam.runtime.oracle import render_reference
from timing import median_time, ms, table

SIZES = [(512, 512), (1920, 1080), (3840, 2160)]


@functools.lru_cache(maxsize=16)
def test_image(w: int, h: int, seed: int = 0) -> np.ndarray:
    """A smooth, partly transparent premultiplied RGBA8 picture (the same on every run; made once
    per size and seed: a 4K one costs seconds of numpy). Callers must not modify it."""
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    rgb = np.stack([x / w, y / h, 0.5 + 0.5 * np.sin(x * 0.05 + y * 0.03 + seed)], axis=-1)
    alpha = np.where(((x // 32 + y // 32) % 7) == 0, 0.5, 1.0)[..., None]
    return np.round(np.concatenate([rgb * alpha, alpha], axis=-1) * 255).astype(np.uint8)


def prepare(renderer: Renderer, shader: Shader, size: tuple[int, int], textures: dict | None = None):
    """Compile a sample and bind its test inputs; `textures` caches uploads across samples."""
    build = build_effect(shader.source, shader.name, BuildOptions(profile=shader.profile))
    effect = renderer.effect(build.glsl, build.metadata)
    images = {s.register: test_image(*size, seed=s.register) for s in build.metadata.samplers}
    for reg, img in images.items():
        if textures is None:
            effect.set_input(reg, img)
            continue
        key = (size, reg)
        if key not in textures:
            textures[key] = renderer.texture(img)
        effect.set_input(reg, textures[key])
    return build, effect, images


def gpu_frame_time(renderer: Renderer, effect, size: tuple[int, int], repeats: int) -> float:
    """Median time of render + readback into a preallocated array (what a preview pays)."""
    out = np.empty((size[1], size[0], 4), np.uint8)
    return median_time(lambda: effect.render(size, out=out), repeats, warmup=2)


def run(renderer: Renderer, shaders: list[Shader], repeats: int, reference_subset: int) -> tuple[str, dict]:
    rows = []
    ratios: dict[tuple[int, int], list[float]] = {s: [] for s in SIZES}
    gpu_times: dict[tuple[int, int], list[float]] = {s: [] for s in SIZES}
    # numpy at 4K takes tens of seconds a sample: every sample at 512x512, a spread at 1080p, a
    # few of those at 4K, so the whole benchmark stays within its ten minutes.
    spread = [s.name for s in shaders[:: max(1, len(shaders) // reference_subset)]]
    subsets = {SIZES[0]: {s.name for s in shaders[::2]}, SIZES[1]: set(spread), SIZES[2]: set(spread[::3])}
    textures: dict = {}
    for shader in shaders:
        cells = [shader.name]
        for size in SIZES:
            build, effect, images = prepare(renderer, shader, size, textures)
            gpu = gpu_frame_time(renderer, effect, size, repeats if size[0] < 1000 else max(3, repeats // 3))
            gpu_times[size].append(gpu)
            ref = None
            if shader.name in subsets[size]:
                t = time.perf_counter()
                render_reference(
                    build.compilation.module,
                    build.metadata,
                    size,
                    inputs=images,
                    mipmapped=build.glsl.mipmapped_samplers,
                    dtype=np.float32,
                )
                ref = time.perf_counter() - t
                ratios[size].append(ref / gpu)
            cells += [ms(gpu), ms(ref) if ref is not None else "", f"{ref / gpu:.0f}x" if ref is not None else ""]
        rows.append(cells)
    header = ["sample"]
    for w, h in SIZES:
        header += [f"GL {w}x{h} (ms)", "numpy f32 (ms)", "ratio"]
    summary_rows = []
    for size in SIZES:
        g = gpu_times[size]
        r = ratios[size]
        summary_rows.append(
            [
                f"{size[0]}x{size[1]}",
                ms(statistics.median(g)),
                f"{1 / statistics.median(g):.0f}",
                f"{statistics.median(r):.0f}x ({len(r)} samples)" if r else "",
            ]
        )
    text = (
        f"GL = the runtime's moderngl context ({renderer.ctx.info.get('GL_RENDERER', '?')}), render + readback into a "
        "preallocated RGBA8 array, median of repeated frames. numpy f32 = the reference back end in float32, one "
        f"run; it runs on every second sample at 512x512, on {len(subsets[SIZES[1]])} evenly spaced samples at 1920x1080 "
        f"and on {len(subsets[SIZES[2]])} of those at 3840x2160.\n\n"
        + table(["size", "median GL frame (ms)", "frames/s", "median numpy/GL"], summary_rows)
        + "\n\n<details><summary>Per sample</summary>\n\n"
        + table(header, rows)
        + "\n\n</details>"
    )
    return text, {"gpu_median_ms": {f"{w}x{h}": statistics.median(gpu_times[(w, h)]) * 1000 for w, h in SIZES}}
