"""The library's `.ps` files in a real Direct3D 9 runtime: each sample's bytecode (this project's
D3D9 back end) rendered by Wine's wined3d (psrender.exe) against our GLSL preview of the same
HLSL, with the same inputs and parameter defaults.

    .venv/bin/python tools/wined3d/library.py [--profile ps_2_0] [SAMPLE.fx ...]

prints one line a sample and profile: `ok` (loaded, rendered within 1/255 everywhere), `edges`
(differs beyond 1/255 only at pixels where the float64 reference itself jumps beyond 1/255 under a
float32-sized nudge: discontinuities of the effect, explain.py), `differs` (a real mismatch: by how
much, how many pixels, which are not at discontinuities), `refused` (by our back end: fxc's error), `failed` (by
CreatePixelShader or psrender), and a summary. Needs wine64, mingw-w64 and Xvfb (README.md);
bench/d3d9_bench.py reports the same figures where they are installed.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(HERE))

from explain import explain  # noqa: E402
from wined3d import Job, PsRender, available  # noqa: E402

SIZE = (48, 32)


@dataclass(frozen=True)
class Outcome:
    sample: str
    profile: str
    status: str  # 'ok', 'edges', 'differs', 'refused', 'failed', 'other profile'
    detail: str = ""
    worst: int = 0  # largest difference, in 1/255
    differing: int = 0  # pixels beyond 1/255
    at_discontinuities: int = 0  # of those, where the reference itself jumps (explain.py)


def picture(w: int, h: int, seed: int) -> np.ndarray:
    """A premultiplied RGBA8 test picture: gradients, a little noise, varying alpha."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:h, 0:w]
    rgb = np.stack([x / max(w - 1, 1), y / max(h - 1, 1), 0.5 + 0.5 * np.sin(x * 0.7 + y * 0.3)], -1)
    rgb = rgb * 0.85 + rng.random((h, w, 3)) * 0.15
    alpha = 0.6 + 0.4 * np.cos(x * 0.2 - y * 0.5)
    rgba = np.concatenate([rgb * alpha[..., None], alpha[..., None]], -1)
    return np.round(np.clip(rgba, 0, 1) * 255).astype(np.uint8)


def compare(renderer, runner: PsRender, paths: Iterable[Path], profiles: Iterable[str],
            size: tuple[int, int] = SIZE) -> list[Outcome]:
    from shazzam.compiler.back.d3d9 import emit_d3d9
    from shazzam.compiler.diagnostics import Diagnostics
    from shazzam.compiler.pipeline import BuildOptions, build_file
    from shazzam.runtime import registers

    outcomes: list[Outcome | None] = []
    jobs: list[Job] = []
    pending: list[tuple[int, str, str, np.ndarray, object, dict]] = []
    for path in paths:
        name = path.relative_to(REPO / "samples").as_posix() if path.is_relative_to(REPO / "samples") else path.name
        for profile in profiles:
            b = build_file(path, BuildOptions(profile=profile, languages=()))
            if not b.ok or b.metadata is None or b.glsl is None:
                outcomes.append(Outcome(name, profile, "failed", "does not compile"))
                continue
            if b.compilation.module.profile != profile:
                outcomes.append(Outcome(name, profile, "other profile", b.compilation.module.profile))
                continue
            diags = Diagnostics()
            shader = emit_d3d9(b.compilation.module, diags)
            if shader is None:
                outcomes.append(Outcome(name, profile, "refused", "; ".join(d.format() for d in diags)))
                continue
            inputs = {s.register: picture(*size, seed=s.register + 1) for s in b.metadata.samplers}
            floats, ints, bools = {}, {}, {}
            for c in b.metadata.constants:
                value = registers.components(c.property_name, c.dotnet_type, c.default)
                contents = registers.register_values(c, value)
                {"c": floats, "i": ints, "b": bools}[c.register_kind][c.register] = \
                    contents if c.register_kind != "b" else bool(contents[0])
            effect = renderer.effect(b.glsl, b.metadata)
            for reg, image in inputs.items():
                effect.set_input(reg, image)
            preview = effect.render(size)
            pending.append((len(outcomes), name, profile, preview, b, inputs))
            outcomes.append(None)
            jobs.append(Job(shader.bytecode, size, inputs, floats, ints, bools))
    results = runner.render(jobs) if jobs else []
    for (at, name, profile, preview, b, inputs), result in zip(pending, results, strict=True):
        if isinstance(result, str):
            outcomes[at] = Outcome(name, profile, "failed", result)
            continue
        outcomes[at] = judge(name, profile, result, preview, b, inputs)
    return [o for o in outcomes if o is not None]


def judge(name: str, profile: str, got: np.ndarray, preview: np.ndarray, b, inputs: dict) -> Outcome:
    """One render's outcome; differing pixels are split by the reference (explain.py)."""
    worst = int(np.abs(got.astype(int) - preview.astype(int)).max())
    if worst <= 1:
        return Outcome(name, profile, "ok")
    s = explain(got, preview, b.compilation.module, b.metadata, inputs)
    of = f"{s.differing} of {got.shape[0] * got.shape[1]} pixels"
    if s.only_discontinuities:
        return Outcome(name, profile, "edges", f"{of}, all at discontinuities of the effect", worst,
                       s.differing, s.at_discontinuities)
    where = " ".join(f"({x},{y})" for x, y in s.real[:8]) + (" ..." if len(s.real) > 8 else "")
    return Outcome(name, profile, "differs", f"{of}, {s.at_discontinuities} at discontinuities, "
                   f"{len(s.real)} not: {where}; of those, wined3d within 1/255 of the float64 reference "
                   f"at {s.got_right}, the preview at {s.want_right}", worst, s.differing, s.at_discontinuities)


def summary(outcomes: list[Outcome]) -> str:
    lines = []
    for profile in sorted({o.profile for o in outcomes}):
        mine = [o for o in outcomes if o.profile == profile and o.status != "other profile"]
        ok = sum(o.status == "ok" for o in mine)
        edges = [o for o in mine if o.status == "edges"]
        real = sum(o.status == "differs" for o in mine)
        emitted = sum(o.status in ("ok", "edges", "differs", "failed") for o in mine)
        lines.append(f"{profile}: {ok} of {emitted} emitted .ps load and render within 1/255 in wined3d, "
                     f"{len(edges)} more differ only at discontinuities of the effect "
                     f"({sum(o.differing for o in edges)} pixels), {real} differ elsewhere "
                     f"({len(mine)} samples for this profile, {len(mine) - emitted} refused by the back end)")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("samples", nargs="*", type=Path, help="default: every samples/**/*.fx")
    parser.add_argument("--profile", action="append", choices=("ps_2_0", "ps_3_0"))
    args = parser.parse_args(argv)
    reason = available()
    if reason is not None:
        print(f"wined3d cannot run here: {reason}", file=sys.stderr)
        return 2
    from shazzam.runtime.context import create_context
    from shazzam.runtime.effect import Renderer

    paths = [p.resolve() for p in args.samples] or sorted((REPO / "samples").rglob("*.fx"))
    renderer = Renderer(create_context())
    with tempfile.TemporaryDirectory(prefix="psrender-") as folder:
        runner = PsRender(Path(folder))
        try:
            outcomes = compare(renderer, runner, paths, args.profile or ["ps_2_0", "ps_3_0"])
        finally:
            runner.close()
    for o in outcomes:
        if o.status != "other profile":
            print(f"{o.status:8} {o.profile} {o.sample} {o.detail}".rstrip())
    print(summary(outcomes))
    return 0 if all(o.status in ("ok", "edges", "refused", "other profile") for o in outcomes) else 1


if __name__ == "__main__":
    raise SystemExit(main())
