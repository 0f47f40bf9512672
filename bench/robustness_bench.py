"""Tables 5 and 6: large inputs (time per compiler stage on megabyte shaders, bench/large_bench.py),
a bounded draw (how soon a draw far past its budget is refused), and the last long fuzz campaign
(bench/fuzz.json, written by `tools/fuzz.py --json`: a 30-minute run is not re-run here)."""

from __future__ import annotations

import json
import time
from pathlib import Path

import large_bench
from corpus import REPO
from large_inputs import SHAPES

HEAVY = """float4 main(float2 uv : TEXCOORD) : COLOR { float s = uv.x; float k = 0;
  while (k < 1000000000.0) { s += sin(s * 1.0001 + uv.y); k += 1; }
  return float4(frac(s), uv, 1); }"""


def large_inputs(quick: bool) -> tuple[str, dict]:
    shapes = list(SHAPES)[::4] if quick else list(SHAPES)
    sizes = (64 * 1024, 256 * 1024) if quick else (256 * 1024, 1024 * 1024)
    return large_bench.run(shapes, sizes, timeout=60.0, passes=1 if quick else 2)


def bounded_draw(renderer, size: tuple[int, int] = (3840, 2160), budget_s: float = 2.0) -> tuple[str, dict]:
    from shazzam.compiler.pipeline import BuildOptions, build_effect
    from shazzam.runtime.effect import RenderBudgetExceeded

    build = build_effect(HEAVY, "Heavy.fx", BuildOptions(profile="ps_3_0"))
    effect = renderer.effect(build.glsl, build.metadata)
    started = time.perf_counter()
    try:
        effect.render(size, budget_s=budget_s)
        outcome = {"refused": False, "estimate_s": None}
    except RenderBudgetExceeded as exc:
        outcome = {"refused": True, "estimate_s": round(exc.estimate_s, 1), "rows": exc.done_rows}
    outcome["seconds"] = round(time.perf_counter() - started, 3)
    if outcome["refused"]:
        text = (f"A ps_3_0 loop of 4096 `sin` per pixel over {size[0]}x{size[1]} with a {budget_s:g} s budget: "
                f"refused after {outcome['rows']} row(s) in {outcome['seconds']:.2f} s; the whole draw would take "
                f"about {outcome['estimate_s']:.0f} s here.")  # fmt: skip
    else:
        text = f"The same draw fitted its {budget_s:g} s budget here: {outcome['seconds']:.2f} s."
    return text, outcome


def fuzz_section() -> str:
    path = REPO / "bench" / "fuzz.json"
    if not path.exists():
        return "_No campaign figures: run `tools/fuzz.py --minutes 30 --json bench/fuzz.json`._"
    s = json.loads(path.read_text(encoding="utf-8"))
    findings = ", ".join(f"{k} {v}" for k, v in s["findings"].items())
    alone = f" ({s['slowest_alone_s']:.2f} s alone, after the campaign)" if "slowest_alone_s" in s else ""
    unconfirmed = s.get("unconfirmed") or s.get("memory_unconfirmed") or []  # (the older summaries listed memory alone)
    return "\n".join([
        f"Last long campaign (`tools/fuzz.py --minutes {s['seconds'] / 60:.0f} --workers {s['workers']} --seed {s['seed']}`, "
        "on this machine):",
        "",
        "| measure | value |",
        "| --- | --- |",
        f"| inputs | {s['inputs']} ({s['mutated']} mutated, {s['generated']} generated, {s.get('bytecode', 0)} .ps) |",
        f"| time | {s['seconds']:.0f} s, {s['inputs_per_second']:.1f} inputs/s |",
        f"| findings | {findings} ({s['distinct_findings']} distinct) |",
        f"| slowest input | {s['slowest_s']:.2f} s{alone}: {s['slowest_input']} ({s['slowest_bytes']} bytes) |",
        f"| largest input | {s['largest_input_bytes']} bytes |",
        f"| limits per input | {s['timeout_s']:g} s, {s['memory_mb']} MB; {s['worker_restarts']} worker restarts |",
        *([f"| findings, one line each | {'; '.join(s['finding_lines'])} |"] if s.get("finding_lines") else []),
        *([f"| not again in a fresh worker (not counted) | {'; '.join(unconfirmed)} |"] if unconfirmed else []),
    ])  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    """Sections 5 and 6 alone, into bench/ROBUSTNESS.md (bench/run.py includes them in its report)."""
    import argparse
    import datetime
    import os
    import platform

    from shazzam.runtime.context import create_context
    from shazzam.runtime.effect import Renderer

    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--out", default=str(REPO / "bench" / "ROBUSTNESS.md"))
    args = parser.parse_args(argv)
    started = time.perf_counter()
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    text, _ = large_inputs(args.quick)
    draw, _ = bounded_draw(Renderer(create_context()))
    parts = ["# Robustness figures", "",
             f"Measured {datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC on {platform.node() or 'this machine'}: "
             f"{os.cpu_count()} CPUs (load average {load:.1f} at the start: a shared machine), Python "
             f"{platform.python_version()}. Command: `.venv/bin/python bench/robustness_bench.py"
             f"{' --quick' if args.quick else ''}`. Nothing is edited by hand.",
             "", "## 5. Large inputs and bounded draws", "", text, "", draw, "", "## 6. Fuzzing", "", fuzz_section(),
             "", f"Wall time: {time.perf_counter() - started:.0f} s.", ""]  # fmt: skip
    Path(args.out).write_text("\n".join(parts), encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    raise SystemExit(main())
