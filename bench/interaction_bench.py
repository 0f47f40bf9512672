"""Table 4: parameter change to new frame at preview size, and editor start to first frame."""

from __future__ import annotations

import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from corpus import REPO, Shader
from render_bench import prepare
from shazzam.runtime.effect import Renderer
from timing import percentile, table

PREVIEW = (800, 600)


def parameter_to_frame(renderer: Renderer, shaders: list[Shader], frames: int) -> tuple[list[float], int]:
    """Per sample: the median time from `effect.set(...)` to a new frame read back; with counters."""
    medians = []
    out = np.empty((PREVIEW[1], PREVIEW[0], 4), np.uint8)
    programs_before = renderer.stats.programs_compiled
    for shader in shaders:
        build, effect, _ = prepare(renderer, shader, PREVIEW)
        numeric = [c for c in build.metadata.constants if c.dotnet_type in ("Double", "Single")]
        effect.render(PREVIEW, out=out)
        times = []
        for k in range(frames):
            t = time.perf_counter()
            if numeric:
                c = numeric[0]
                x = c.minimum[0] + (c.maximum[0] - c.minimum[0]) * (k % 10) / 10
                effect.set(c.name, x)
            effect.render(PREVIEW, out=out)
            times.append(time.perf_counter() - t)
        medians.append(statistics.median(times))
        effect.set_input(0, None)
    return medians, renderer.stats.programs_compiled - programs_before


def editor_first_frame() -> tuple[float, float] | None:
    """(seconds from QApplication creation to the first frame with the effect, seconds from process
    spawn to that process's exit) for the real editor window under Xvfb (tools/screenshots.py
    starts its own when there is no display)."""
    with tempfile.TemporaryDirectory() as tmp:
        started = time.perf_counter()
        try:
            done = subprocess.run(
                [sys.executable, str(REPO / "tools" / "screenshots.py"), "--out", str(Path(tmp) / "editor.png")],
                capture_output=True,
                text=True,
                timeout=120,
                cwd=REPO,
            )
        except subprocess.TimeoutExpired:
            return None
        whole = time.perf_counter() - started
    match = re.search(r"first frame after ([0-9.]+) s", done.stdout)
    return (float(match.group(1)), whole) if match else None


def run(renderer: Renderer, shaders: list[Shader], frames: int) -> tuple[str, dict]:
    medians, recompiles = parameter_to_frame(renderer, shaders, frames)
    start = editor_first_frame()
    uploads = renderer.stats
    rows = [
        [f"parameter change → new frame, {PREVIEW[0]}x{PREVIEW[1]}, median sample", f"{statistics.median(medians) * 1000:.2f} ms"],
        ["same, p95 over samples", f"{percentile(medians, 95) * 1000:.2f} ms"],
        ["same, slowest sample", f"{max(medians) * 1000:.2f} ms"],
        ["programs compiled during the parameter sweeps (the earlier tables compiled them all: 0 expected)", str(recompiles)],
        [
            "editor under Xvfb: window creation → first frame with the effect",
            f"{start[0]:.2f} s" if start else "not measured",
        ],
        [
            "same, whole process (Python start, Xvfb start, first frame, screenshot, exit)",
            f"{start[1]:.2f} s" if start else "not measured",
        ],
    ]
    text = (
        f"{frames} parameter changes per sample, each followed by a render and a readback into a preallocated "
        f"array. Runtime counters after the whole benchmark: {uploads}.\n\n" + table(["measure", "value"], rows)
    )
    return text, {"median_ms": statistics.median(medians) * 1000, "start_s": start[0] if start else None}
