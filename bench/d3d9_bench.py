"""Table 5: the D3D9 back end (`.ps` bytecode): per sample and profile the instruction slots,
temporaries and constant registers of the emitted code, beside compiler/limits.py's estimate;
emission time; how many samples fit ps_2_0; and, where Wine is installed, how many of the
emitted files Wine's Direct3D 9 (wined3d) loads and renders within 1/255 of the GLSL preview.
"""

from __future__ import annotations

import statistics
import sys
from collections.abc import Callable

from corpus import REPO, Shader
from shazzam.compiler.back.d3d9 import emit_d3d9
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.pipeline import BuildOptions, build_effect
from timing import ms, round_robin_times, table

PROFILES = ("ps_2_0", "ps_3_0")


def run(shaders: list[Shader], repeats: int, renderer=None) -> tuple[str, dict]:
    rows = []
    results: dict = {"samples": {}}
    emits: list[tuple[dict, Callable[[], object]]] = []  # (the sample's entry, its emission)
    wholes: list[Callable[[], object]] = []
    fits = {p: 0 for p in PROFILES}
    tried = {p: 0 for p in PROFILES}
    refusals: list[str] = []
    estimate_errors: list[float] = []
    for shader in shaders:
        cells = [shader.name]
        entry: dict = {}
        for profile in PROFILES:
            b = build_effect(shader.source, shader.name, BuildOptions(profile=profile, languages=()))
            if not b.ok or b.compilation.module.profile != profile:
                cells.append("(tag: " + (b.compilation.module.profile if b.ok else "error") + ")")
                continue
            tried[profile] += 1
            module = b.compilation.module
            diags = Diagnostics()
            out = emit_d3d9(module, diags)
            if out is None:
                code = diags.errors[0].code if diags.errors else "?"
                cells.append(f"refused ({code})")
                refusals.append(f"{shader.name} {profile}: {diags.errors[0].message if diags.errors else '?'}")
                entry[profile] = {"refused": [d.format() for d in diags]}
                continue
            fits[profile] += 1
            if profile == shader.profile:
                # the path `shazzam-compile --out` takes to the .ps (no GLSL, which only a preview
                # or --precision-report renders); the C#/VB wrappers are left out
                whole = BuildOptions(profile=profile, languages=(), glsl=False, bytecode=True)
                wholes.append(lambda s=shader, o=whole: build_effect(s.source, s.name, o))
            est = b.compilation.slots
            if est is not None and est.arithmetic and out.arithmetic:  # a lone texld into oC0 has none
                estimate_errors.append((est.arithmetic - out.arithmetic) / out.arithmetic)
            estimate = f" (est. {est.arithmetic}+{est.texture})" if est is not None else ""
            cells.append(f"{out.arithmetic}+{out.texture} slots, r{out.temporaries}, c{out.constants}{estimate}")
            entry[profile] = {"arithmetic": out.arithmetic, "texture": out.texture, "temporaries": out.temporaries,
                              "constants": out.constants, "bytes": len(out.bytecode),
                              "estimate": [est.arithmetic, est.texture] if est is not None else None}
            emits.append((entry[profile], lambda m=module: emit_d3d9(m)))
        rows.append(cells)
        results["samples"][shader.name] = entry
    # Each sample's fastest pass is its time (as timeit's advice has it: the slower runs measure
    # the machine's other work); the median pass is shown beside it.
    emit_runs = round_robin_times([fn for _, fn in emits], repeats)
    for (entry, _), spent in zip(emits, emit_runs, strict=True):
        entry["emit_ms"] = min(spent) * 1000
    emit_times = [min(t) for t in emit_runs]
    whole_runs = round_robin_times(wholes, repeats)
    whole_times = [min(t) for t in whole_runs]
    whole_medians = [statistics.median(t) for t in whole_runs]
    lines = [
        f"ps_2_0: **{fits['ps_2_0']} of {tried['ps_2_0']}** samples compiled for ps_2_0 fit it and emit a `.ps`; "
        f"ps_3_0: **{fits['ps_3_0']} of {tried['ps_3_0']}** (samples whose `<profile>` tag picks ps_3_0 are not "
        "tried as ps_2_0).",
        f"Emission (IR to bytecode, `emit_d3d9`): median **{ms(statistics.median(emit_times))} ms**, "
        f"max {ms(max(emit_times))} ms over {len(emit_times)} sample/profile pairs; the whole compile "
        f"(HLSL to `.ps` as `shazzam-compile --out` builds it: metadata, no GLSL, no C#/VB): median **{ms(statistics.median(whole_times))} ms** over "
        f"{len(whole_times)} samples in their own profile. Each time is the sample's fastest of {repeats} round-robin "
        f"passes over the library (bench/timing.py says why); with each sample's median pass instead, the whole "
        f"compile's median is {ms(statistics.median(whole_medians))} ms.",
        f"compiler/limits.py's arithmetic estimate against the real count: median error "
        f"{statistics.median(estimate_errors) * 100:+.0f} %, worst {max(estimate_errors, key=abs) * 100:+.0f} %.",
    ]
    results.update(fits=fits, tried=tried, emit_ms_median=statistics.median(emit_times) * 1000,
                   whole_ms_median=statistics.median(whole_times) * 1000,
                   whole_ms_median_of_median_passes=statistics.median(whole_medians) * 1000, passes=repeats)
    if refusals:
        lines += ["", "Refused (fxc's error for a shader past the profile):", ""]
        lines += [f"- {r}" for r in refusals]
    wine = _wined3d(renderer)
    if wine is not None:
        text, outcomes = wine
        lines += ["", text]
        results["wined3d"] = outcomes
    lines += ["", "Cells: arithmetic+texture instruction slots, temporaries used, constant registers "
              "(uniforms read and literal `def`s), then limits.py's estimate.", "",
              table(["sample", "ps_2_0", "ps_3_0"], rows)]
    return "\n".join(lines), results


def _wined3d(renderer) -> tuple[str, list] | None:
    sys.path.insert(0, str(REPO / "tools" / "wined3d"))
    try:
        import library
        from wined3d import PsRender, available
    finally:
        sys.path.pop(0)
    reason = available()
    if reason is not None or renderer is None:
        return f"_wined3d not measured: {reason or 'no GL renderer'}_", []
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory(prefix="psrender-") as folder:
        runner = PsRender(Path(folder))
        try:
            outcomes = library.compare(renderer, runner, sorted((REPO / "samples").rglob("*.fx")), PROFILES)
        finally:
            runner.close()
    edges = [f"{o.sample} {o.profile} ({o.differing} px, up to {o.worst}/255)" for o in outcomes
             if o.status == "edges"]
    differs = [f"{o.sample} {o.profile} ({o.detail}, up to {o.worst}/255)" for o in outcomes
               if o.status == "differs"]
    failed = [f"{o.sample} {o.profile}: {o.detail}" for o in outcomes if o.status == "failed"]
    text = ["**In Wine's Direct3D 9** (wined3d on llvmpipe, `tools/wined3d/library.py`, "
            f"{library.SIZE[0]}x{library.SIZE[1]}, defaults): " + library.summary(outcomes).replace("\n", "; ") + "."]
    if edges:
        text.append("Beyond 1/255 only at discontinuities of the effect (pixels where the float64 reference "
                    "itself jumps beyond 1/255 under a float32-sized nudge of uv or an input, "
                    "tools/wined3d/explain.py): " + "; ".join(edges) + ".")
    if differs:
        text.append("Beyond 1/255 elsewhere (real mismatches): " + "; ".join(differs) + ".")
    if failed:
        text.append("Not loaded or not rendered: " + "; ".join(failed) + ".")
    return " ".join(text), [o.__dict__ for o in outcomes]
