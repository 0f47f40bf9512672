"""Large inputs: the time of every compiler stage on megabyte shaders of each shape in
bench/large_inputs.py, at two sizes, so a superlinear stage shows as a ratio far above the size
ratio. Issue 11's goal: a 1 MB file compiles or is refused in under 2 s.

    .venv/bin/python bench/large_bench.py                 # all shapes, 256 KB and 1 MB
    .venv/bin/python bench/large_bench.py --shapes ifs    # one shape

Each shape runs in its own subprocess with a time limit, so a stage that hangs is reported as
such and the rest still run. It measures and prints; it asserts nothing.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from large_inputs import SHAPES, sized  # noqa: E402

STAGES = ("preprocess", "parse", "check", "loops", "uninit", "limits", "back end", "total")
PROFILE = {"switch_cases": "ps_3_0", "declared_switches": "ps_3_0"}


def stage_times(shape: str, size: int) -> dict:
    """Compile one input stage by stage, in this process: seconds per stage and the outcome.
    The total runs from the text to the first allocations after the compile (the collector's
    restart and the freeing of the tokens and the tree included), modules imported before."""
    from shazzam.compiler import driver, pipeline  # noqa: F401  (imported here: not timed)

    text = sized(SHAPES[shape], size)
    profile = PROFILE.get(shape, "ps_2_0")
    times: dict[str, float] = {}
    started = time.perf_counter()

    def timed(name, fn, *args, **kwargs):
        t = time.perf_counter()
        out = fn(*args, **kwargs)
        times[name] = times.get(name, 0.0) + time.perf_counter() - t  # "loops" may be two calls
        return out

    with driver.cyclic_gc_paused():  # as compile_hlsl and build_effect run
        result = _stages(shape, text, profile, timed, times)
    _ = [[] for _ in range(1000)]  # the allocations after a compile, where a collection would run
    times["total"] = time.perf_counter() - started  # the collector's restart included
    return result


def _stages(shape, text, profile, timed, times) -> dict:
    from shazzam.compiler import driver
    from shazzam.compiler.diagnostics import Diagnostics
    from shazzam.compiler.front.check import check
    from shazzam.compiler.front.parser import parse
    from shazzam.compiler.front.preprocess import preprocess
    from shazzam.compiler.limits import check_limits
    from shazzam.compiler.loops import loop_bounds
    from shazzam.compiler.pipeline import BuildOptions, _finish
    from shazzam.compiler.source import SourceFile
    from shazzam.compiler.uninit import check_uninitialized

    source = SourceFile("Large.fx", text)
    diags = Diagnostics()
    tokens = timed("preprocess", preprocess, source, diags)
    module = slots = None
    if not diags.has_errors:
        unit = timed("parse", parse, tokens, diags, preprocessed=True)  # as compile_hlsl parses
        if not diags.has_errors:
            module = timed("check", check, unit, diags, profile=profile, entry="main")
    if module is not None:
        bounds = timed("loops", driver._check_unrolling, module, diags)
        if not diags.has_errors:
            if bounds is None:  # as compile_hlsl: one search for the loop bounds serves every stage
                bounds = timed("loops", loop_bounds, module)
            timed("uninit", check_uninitialized, module, diags, bounds)
            slots = timed("limits", check_limits, module, diags, bounds)
            driver._refuse_far_too_many_slots(module, slots, diags)
    compilation = driver.Compilation(source, module, list(diags), slots)
    build = timed("back end", _finish, compilation, BuildOptions(profile=profile, bytecode=True))  # as the editor builds
    first_error = next((d for d in build.diagnostics if d.is_error), None)
    return {"shape": shape, "bytes": len(text.encode()), "times": times, "ok": build.ok,
            "error": f"{first_error.code}: {first_error.message[:80]}" if first_error else ""}  # fmt: skip


def measure(shape: str, size: int, timeout: float) -> dict:
    code = ("import json, sys; sys.path.insert(0, 'bench'); import large_bench; "
            f"print(json.dumps(large_bench.stage_times({shape!r}, {size})))")  # fmt: skip
    repo = Path(__file__).resolve().parents[1]
    try:
        done = subprocess.run([sys.executable, "-c", code], cwd=repo, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"shape": shape, "bytes": size, "times": {"total": timeout}, "ok": False, "error": f"over {timeout:g} s"}
    if done.returncode != 0:
        return {"shape": shape, "bytes": size, "times": {}, "ok": False, "error": done.stderr.strip().splitlines()[-1][:120]}
    return json.loads(done.stdout.strip().splitlines()[-1])


def run(shapes: list[str], sizes: tuple[int, int], timeout: float, passes: int = 2) -> tuple[str, dict]:
    """Every shape at both sizes, `passes` times over all the shapes in turn; each shape's fastest
    run (by its total) at each size is its row (bench/timing.py's round_robin_times says why)."""
    small, big = sizes
    rows = []
    results: dict = {}
    for _ in range(passes):
        for shape in shapes:
            for key, size in (("small", small), ("big", big)):
                run_ = measure(shape, size, timeout)
                best = results.setdefault(shape, {}).get(key)
                if best is None or run_["times"].get("total", 0) < best["times"].get("total", 0):
                    results[shape][key] = run_
    for shape in shapes:
        a, b = results[shape]["small"], results[shape]["big"]
        ratio = b["times"].get("total", 0) / max(a["times"].get("total", 0), 1e-9)
        cells = [shape, f"{b['bytes'] / 1024:.0f} KB"]
        cells += [f"{b['times'][s] * 1000:.0f}" if s in b["times"] else "" for s in STAGES]
        cells += [f"{ratio:.1f}x", "compiles" if b["ok"] else (b["error"] or "refused")]
        rows.append(cells)
    slowest = max(rows, key=lambda r: float(r[2 + len(STAGES) - 1] or 0))
    head = ["shape", "size", *(f"{s} ms" for s in STAGES), f"total vs {small // 1024} KB", "outcome"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    text = "\n".join(lines) + (
        f"\n\nEach row is one input of about {big // 1024} KB, compiled stage by stage in its own process, "
        f"the fastest of {passes} passes over all the shapes; "
        f"the ratio column is its total time against the same shape at {small // 1024} KB "
        f"({big // small}x the size: linear is about {big // small}x). Slowest: {slowest[0]} at {slowest[2 + len(STAGES) - 1]} ms."
    )
    return text, results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shapes", nargs="*", default=list(SHAPES))
    parser.add_argument("--small", type=int, default=256 * 1024)
    parser.add_argument("--big", type=int, default=1024 * 1024)
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--passes", type=int, default=2, help="runs of every shape; each row is its fastest")
    args = parser.parse_args(argv)
    text, _ = run(args.shapes, (args.small, args.big), args.timeout, args.passes)
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
