"""GPU figures for the benchmark report, on a machine with an NVIDIA GPU (headless EGL).

    python bench/gpu.py [--out bench/gpu.json]

Measures GPU time with GL timer queries (no readback, no CPU overhead in the figure): the
pass-through shader at 3840x2160 against the memory-bandwidth limit of the card (one RGBA8 read
and one RGBA8 write per pixel), and frames per second at 4K for a spread of library samples.
"""

from __future__ import annotations

import argparse
import datetime
import json
import statistics
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "bench"))

import numpy as np  # noqa: E402
from corpus import samples  # noqa: E402
from shazzam.compiler.pipeline import BuildOptions, build_effect  # noqa: E402
from shazzam.runtime import context  # noqa: E402
from shazzam.runtime.effect import Renderer  # noqa: E402

PASS_THROUGH = """sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR { return tex2D(input, uv); }
"""
# Peak memory bandwidth from the vendors' data sheets, GB/s, by the name nvidia-smi prints.
BANDWIDTH_GBS = {"H100 80GB HBM3": 3350, "H100 PCIe": 2000, "H100 NVL": 3900, "H200": 4800, "A100": 2039}
SIZE = (3840, 2160)


def gpu_seconds_per_frame(ctx, effect, frames: int) -> float:
    fbo = effect.renderer.framebuffer(SIZE)
    effect.render_to(fbo)  # warm up: uploads, program binding
    ctx.finish()
    samples_ns = []
    for _ in range(5):
        query = ctx.query(time=True)
        with query:  # one instanced draw: GPU time alone, no Python between frames
            effect.render_to(fbo, instances=frames)
        samples_ns.append(query.elapsed / frames)
    return statistics.median(samples_ns) / 1e9


def gpu_name() -> str:
    try:
        out = subprocess.run(["nvidia-smi", "--query-gpu=name", "--format=csv,noheader"], capture_output=True, text=True)
        return out.stdout.strip().splitlines()[0]
    except (OSError, IndexError):
        return "unknown"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", default=str(REPO / "bench" / "gpu.json"))
    parser.add_argument("--frames", type=int, default=200)
    args = parser.parse_args(argv)
    ctx = context.create_context()
    renderer = Renderer(ctx)
    image = np.full((SIZE[1], SIZE[0], 4), 128, np.uint8)
    build = build_effect(PASS_THROUGH, "PassThrough.fx", BuildOptions())
    effect = renderer.effect(build.glsl, build.metadata)
    effect.set_input(0, image)
    passthrough = gpu_seconds_per_frame(ctx, effect, args.frames)
    name = gpu_name()
    bandwidth = next((v for k, v in BANDWIDTH_GBS.items() if k in name), None)
    bytes_per_frame = SIZE[0] * SIZE[1] * 4 * 2
    figures = {
        "GPU": name,
        "pass-through 3840x2160, GPU time per frame": f"{passthrough * 1e6:.1f} µs ({1 / passthrough:.0f} frames/s)",
        "pass-through effective bandwidth": f"{bytes_per_frame / passthrough / 1e9:.0f} GB/s",
    }
    if bandwidth:
        limit = bytes_per_frame / (bandwidth * 1e9)
        figures["memory-bandwidth limit per frame (data sheet)"] = f"{limit * 1e6:.1f} µs at {bandwidth} GB/s"
        figures["pass-through / bandwidth limit"] = f"{passthrough / limit:.2f}x"
    fps = []
    library = samples()
    for shader in library[:: max(1, len(library) // 24)]:
        b = build_effect(shader.source, shader.name, BuildOptions(profile=shader.profile))
        e = renderer.effect(b.glsl, b.metadata)
        for s in b.metadata.samplers:
            e.set_input(s.register, image)
        t = gpu_seconds_per_frame(ctx, e, max(10, args.frames // 10))
        fps.append((1 / t, shader.name))
    fps.sort()
    figures["library samples at 3840x2160 (GPU time), median frames/s"] = f"{statistics.median(f for f, _ in fps):.0f} over {len(fps)} samples"
    figures["slowest sample at 4K"] = f"{fps[0][1]}: {fps[0][0]:.0f} frames/s"
    figures["fastest sample at 4K"] = f"{fps[-1][1]}: {fps[-1][0]:.0f} frames/s"
    # The precision previews round every intermediate in GLSL: what that costs on a real GPU.
    for name in ("blur/GaussianBlur.fx", "distortion/Ripple.fx", "colour/Sepia.fx"):
        shader = next((s for s in library if s.name == name), None)
        if shader is None:
            continue
        times = {}
        for precision in ("fp32", "fp24", "fp16"):
            b = build_effect(shader.source, shader.name, BuildOptions(profile=shader.profile, precision=precision))
            e = renderer.effect(b.glsl, b.metadata)
            for s in b.metadata.samplers:
                e.set_input(s.register, image)
            times[precision] = gpu_seconds_per_frame(ctx, e, max(10, args.frames // 10))
        figures[f"{name} at 4K, fp32 / fp24 / fp16 preview"] = " / ".join(
            f"{times[p] * 1e3:.2f} ms" for p in ("fp32", "fp24", "fp16")
        )
    data = {
        "renderer": ctx.info.get("GL_RENDERER", "?"),
        "date": f"{datetime.datetime.now(datetime.UTC):%Y-%m-%d}",
        "figures": figures,
    }
    Path(args.out).write_text(json.dumps(data, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
    print(json.dumps(data, indent=2, ensure_ascii=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
