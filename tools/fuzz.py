"""Our fuzzer: hostile and generated shaders through the whole product, in capped subprocesses.

    .venv/bin/python tools/fuzz.py --minutes 30 --workers 2 --json bench/fuzz.json   # a campaign
    .venv/bin/python tools/fuzz.py --count 500 --seed 7                              # a fixed run
    .venv/bin/python tools/fuzz.py --replay tests/robustness/fuzz_cases              # the regressions

Inputs are mutations of every shader in samples/ and tests/ (token deletion, duplication and
splicing, giant sizes, huge literals, register numbers, deep nesting, macro bombs, megabyte runs,
truncation, odd characters and encodings, Shazzam tags) and generated well-typed programs
(tests/accuracy/random_programs.py), in a reproducible stream per seed (tools/fuzz_inputs.py).
Each runs in a worker subprocess with a time and a memory limit (tools/fuzz_worker.py says what is
checked and the classes of findings). A finding is shrunk (tools/fuzz_shrink.py) and written to
the regression folder, which tests/robustness/test_fuzz.py replays: a fixed bug stays fixed.

The summary (stdout, and --json) gives the inputs run, findings by class, the slowest input and
the throughput. Run long campaigns at low priority on a shared machine: `nice -n 19`.
"""

from __future__ import annotations

import argparse
import hashlib
import itertools
import json
import sys
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from fuzz_inputs import REPO, Case, cases, corpus  # noqa: E402
from fuzz_shrink import shrink  # noqa: E402
from fuzz_worker import CLASSES, Outcome, WorkerPool  # noqa: E402

CASES_DIR = REPO / "tests" / "robustness" / "fuzz_cases"


def campaign(pool: WorkerPool, *, seed: int, minutes: float | None = None, count: int | None = None,
             progress: bool = False) -> dict:  # fmt: skip
    """Run cases until the time or the count is used up; the summary, with the first case of
    each distinct finding (by signature) under "found"."""
    started = time.perf_counter()
    deadline = started + minutes * 60 if minutes is not None else None
    stream = cases(seed, corpus())
    if count is not None:
        stream = itertools.islice(stream, count)

    def until_deadline():
        for case in stream:
            if deadline is not None and time.perf_counter() >= deadline:
                return
            yield case

    by_class: Counter[str] = Counter()
    found: dict[str, tuple[Case, Outcome]] = {}
    lines: list[str] = []  # each finding in one line, for the report
    unconfirmed: list[str] = []  # findings a fresh worker did not repeat (`needs_repeating`)
    inputs = generated = bytecode = biggest = 0
    slowest: tuple[float, Case | None] = (0.0, None)
    for case, outcome in pool.run(until_deadline()):
        inputs += 1
        generated += case.generated
        bytecode += case.suffix == ".ps"
        biggest = max(biggest, len(case.data))
        if outcome.finding != "hang" and outcome.seconds > slowest[0]:
            slowest = (outcome.seconds, case)
        if needs_repeating(outcome):
            again = rerun_alone(pool, case)
            if again.finding != outcome.finding:
                unconfirmed.append(f"{outcome.finding}: {case.origin} ({len(case.data)} bytes; alone {again.seconds:.2f} s, "
                                   f"{again.finding or 'no finding'})")  # fmt: skip
                if progress:
                    print(f"  not again in a fresh worker: {unconfirmed[-1]}", flush=True)
                continue
        if outcome.finding is not None:
            by_class[outcome.finding] += 1
            found.setdefault(outcome.signature, (case, outcome))
            if len(lines) < 100:
                lines.append(f"{outcome.finding}: {case.origin} ({len(case.data)} bytes)")
            if progress:
                print(f"  {outcome.finding}: {case.origin} ({len(case.data)} bytes): {outcome.detail.splitlines()[-1][:160] if outcome.detail else ''}",
                      flush=True)  # fmt: skip
        if progress and inputs % 500 == 0:
            print(f"  {inputs} inputs, {sum(by_class.values())} findings, {time.perf_counter() - started:.0f} s", flush=True)
    seconds = time.perf_counter() - started
    # the slowest input's time alone too: in a campaign it shares the machine with the other
    # workers (and whatever else runs), and this machine's speed drifts
    alone = rerun_alone(pool, slowest[1]).seconds if slowest[1] is not None else 0.0
    return {
        "seed": seed,
        "inputs": inputs,
        "generated": generated,
        "mutated": inputs - generated - bytecode,
        "bytecode": bytecode,
        "seconds": round(seconds, 1),
        "inputs_per_second": round(inputs / seconds, 2) if seconds else 0.0,
        "workers": pool.size,
        "timeout_s": pool.timeout,
        "memory_mb": pool.memory_mb,
        "findings": {c: by_class.get(c, 0) for c in CLASSES},
        "distinct_findings": len(found),
        "slowest_s": round(slowest[0], 3),
        "slowest_input": slowest[1].origin if slowest[1] else "",
        "slowest_bytes": len(slowest[1].data) if slowest[1] else 0,
        "slowest_alone_s": round(alone, 3),
        "largest_input_bytes": biggest,
        "worker_restarts": pool.restarts,
        "unconfirmed": unconfirmed,
        "finding_lines": lines,
        "found": found,
    }


WARM_UP = Case(b"float4 main(float2 uv : TEXCOORD) : COLOR { return uv.x; }\n")


def needs_repeating(outcome: Outcome) -> bool:
    """Whether a finding counts only when it happens again in a worker of its own (`rerun_alone`):
    a hang, a memory finding, or a worker's death without a traceback (a signal). The last two
    can be a grown worker's, not the input's: a worker serves thousands of inputs, and what the
    allocator keeps of the biggest of them counts against its address-space cap. An input that
    peaks at a few hundred megabytes on its own can meet the cap in such a worker (one in 70,000
    inputs of a 30-minute campaign did), as a MemoryError or, inside the GL driver's native code,
    as an abort (a 3 MB input that takes 365 MB alone, seed 20261229). A hang can be a stalled
    worker: this machine's speed drifts (a 1.5 KB input that compiles in 0.1 s once met the 10 s
    limit, and did not again in 12 replays). The interpreter's own SystemError ("error return
    without exception set") is the same: C code that ran out of memory without saying so (seed
    20261232: a 1 MB input, clean alone, in a worker that then died on a 219-byte one). Any other
    traceback, or a wrong answer, is the input's always."""
    return (outcome.finding in ("hang", "memory") or outcome.signature.startswith("crash:exit")
            or outcome.signature.startswith("crash:SystemError"))


def rerun_alone(pool: WorkerPool, case: Case) -> Outcome:
    """`case` again, in a worker of its own, after a warm-up case (a fresh worker's first case also
    waits for its start-up, which would hide a hang)."""
    with WorkerPool(1, timeout=pool.timeout, memory_mb=pool.memory_mb, glsl=pool.glsl, target=pool.target) as fresh:
        outcomes = [o for _, o in fresh.run([WARM_UP, case])]
    return outcomes[-1]


def shrink_finding(pool: WorkerPool, case: Case, outcome: Outcome, max_seconds: float) -> Case:
    """The smallest input with the same finding at the same place."""

    def still_fails(data: bytes) -> bool:
        candidate = Case(data, case.profile, case.origin, case.generated, case.suffix)
        _, again = next(iter(pool.run([candidate])))
        return again.signature == outcome.signature

    tests = 12 if outcome.finding == "hang" else 400
    small = shrink(case.data, still_fails, max_tests=tests, max_seconds=max_seconds, words=case.suffix == ".ps")
    return Case(small, case.profile,
                case.origin, case.generated, case.suffix)  # fmt: skip


def write_case(case: Case, outcome: Outcome, folder: Path) -> Path:
    """`<class>-<hash>.<profile>[.generated].hlsl`: the name says how the replay runs it (not .fx: the
    test suites that compile every .fx under tests/ expect them to compile)."""
    folder.mkdir(parents=True, exist_ok=True)
    digest = hashlib.sha1(case.data).hexdigest()[:10]
    extension = ".ps" if case.suffix == ".ps" else ".hlsl"
    path = folder / f"{outcome.finding}-{digest}.{case.profile}{'.generated' if case.generated else ''}{extension}"
    path.write_bytes(case.data)
    return path


def case_from_file(path: Path) -> Case:
    parts = path.name.split(".")
    profile = next((p for p in parts if p.startswith("ps_")), "ps_2_0")
    return Case(path.read_bytes(), profile, f"replay:{path.name}", generated="generated" in parts[1:],
                suffix=".ps" if path.suffix == ".ps" else ".fx")


def replay(pool: WorkerPool, paths: list[Path]) -> list[tuple[Case, Outcome]]:
    """The cases (regression files) that still give a finding."""
    return [(c, o) for c, o in pool.run(case_from_file(p) for p in paths) if o.finding is not None]


def report(summary: dict) -> str:
    f = summary["findings"]
    lines = [
        f"fuzz: {summary['inputs']} inputs ({summary['mutated']} mutated, {summary['generated']} generated, "
        f"{summary['bytecode']} bytecode) in "
        f"{summary['seconds']:.0f} s on {summary['workers']} worker(s), {summary['inputs_per_second']:.1f}/s, seed {summary['seed']}",
        "findings: " + ", ".join(f"{c} {f[c]}" for c in CLASSES) + f" ({summary['distinct_findings']} distinct)",
        f"slowest input: {summary['slowest_s']:.2f} s, {summary['slowest_alone_s']:.2f} s alone "
        f"({summary['slowest_input']}, {summary['slowest_bytes']} bytes); "
        f"largest input {summary['largest_input_bytes']} bytes; limits {summary['timeout_s']:g} s, "
        f"{summary['memory_mb']} MB; worker restarts {summary['worker_restarts']}",
    ]
    if summary.get("unconfirmed"):
        lines.append(f"not again in a fresh worker (not counted): {len(summary['unconfirmed'])}: "
                     + "; ".join(summary["unconfirmed"][:3]))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, help="run for this long (default: 1 minute unless --count)")
    parser.add_argument("--count", type=int, help="run this many inputs")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds per input before it is a hang")
    parser.add_argument("--memory-mb", type=int, default=1536, help="address space per input beyond the worker's own")
    parser.add_argument("--no-glsl", action="store_true", help="skip the GL driver check")
    parser.add_argument("--no-shrink", action="store_true", help="write findings as found, unshrunk")
    parser.add_argument("--shrink-seconds", type=float, default=120.0)
    parser.add_argument("--cases", type=Path, default=CASES_DIR, help="where shrunk findings go")
    parser.add_argument("--json", type=Path, help="write the summary here")
    parser.add_argument("--replay", type=Path, nargs="*", help="run these regression files (or folders) instead")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)
    with WorkerPool(args.workers, timeout=args.timeout, memory_mb=args.memory_mb, glsl=not args.no_glsl) as pool:
        if args.replay is not None:
            paths = sorted(p for r in (args.replay or [CASES_DIR]) for p in ([r] if r.is_file() else [*r.glob("*.hlsl"), *r.glob("*.ps")]))
            failing = replay(pool, paths)
            for case, outcome in failing:
                print(f"{case.origin}: {outcome.finding}: {outcome.detail[:300]}")
            print(f"replayed {len(paths)} cases, {len(failing)} still failing")
            return 1 if failing else 0
        minutes = args.minutes if args.minutes is not None or args.count is not None else 1.0
        summary = campaign(pool, seed=args.seed, minutes=minutes, count=args.count, progress=not args.quiet)
        found = summary.pop("found")
        written = []
        for case, outcome in found.values():
            small = case if args.no_shrink else shrink_finding(pool, case, outcome, args.shrink_seconds)
            path = write_case(small, outcome, args.cases)
            written.append(str(path.relative_to(REPO) if path.is_relative_to(REPO) else path))
            print(f"{outcome.finding}: {case.origin} -> {path.name} ({len(case.data)} -> {len(small.data)} bytes): "
                  f"{outcome.detail.splitlines()[-1][:200] if outcome.detail else ''}")  # fmt: skip
        summary["cases_written"] = written
    print(report(summary))
    if args.json:
        args.json.write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    return 1 if summary["distinct_findings"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
