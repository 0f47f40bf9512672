"""The project's own fuzzer (tools/fuzz.py), as tests: every shrunk finding in fuzz_cases/ stays
fixed, a short campaign with a fixed seed finds nothing, and the fuzzer's own parts (the worker
pool's limits, the classification, the shrinker) do what they claim."""

from __future__ import annotations

import random
import sys
from pathlib import Path

import pytest

TOOLS = Path(__file__).resolve().parents[2] / "tools"
sys.path.insert(0, str(TOOLS))

import fuzz  # noqa: E402
from fuzz_inputs import MAX_INPUT, MUTATORS, Case, cases, chunks, corpus, duplicate_tokens, long_run  # noqa: E402
from fuzz_shrink import ddmin, shrink  # noqa: E402
from fuzz_worker import WorkerPool  # noqa: E402

FOLDER = Path(__file__).parent / "fuzz_cases"
CASES = sorted([*FOLDER.glob("*.hlsl"), *FOLDER.glob("*.ps")])
GOOD = b"float4 main(float2 uv : TEXCOORD) : COLOR { return uv.x; }\n"


@pytest.fixture(scope="module")
def pool():
    # 30 s, not the campaigns' 10: a megabyte input takes a few seconds, more on a busy machine,
    # and the hangs this catches ran for minutes.
    with WorkerPool(2, timeout=30.0) as p:
        yield p


def test_every_regression_case_now_compiles_or_is_refused_cleanly(pool):
    assert CASES, "fuzz_cases/ holds the shrunk findings of earlier campaigns"
    failing = fuzz.replay(pool, CASES)
    assert not failing, "\n".join(f"{c.origin}: {o.finding}: {o.detail[:400]}" for c, o in failing)


def test_a_short_fixed_campaign_finds_nothing(pool):
    # 30-60 s on two workers: mutations of every sample and test shader and of compiled shaders,
    # and generated programs whose GLSL the real driver compiles. The long run is
    # `tools/fuzz.py --minutes N`.
    summary = fuzz.campaign(pool, seed=20261219, count=800)
    found = summary.pop("found")
    assert summary["inputs"] == 800 and summary["generated"] > 100 and summary["bytecode"] > 40
    assert 0 < summary["slowest_alone_s"] < 30  # the slowest input, run again alone
    assert not found, "\n".join(f"{o.finding}: {c.origin}: {o.detail[-400:]}" for c, o in found.values())


def test_a_case_past_the_time_limit_is_a_hang_and_the_worker_is_replaced():
    with WorkerPool(1, timeout=0.0, startup_timeout=60.0) as p:
        outcomes = [o for _, o in p.run([Case(GOOD), Case(GOOD, "ps_3_0")])]
    # The first waits for the worker's start-up; the second has no time at all.
    assert outcomes[0].finding is None and outcomes[1].finding == "hang"
    assert p.restarts == 1


def test_a_memory_finding_counts_only_when_a_fresh_worker_runs_out_too():
    sys.path.insert(0, str(TOOLS.parent / "bench"))
    from large_inputs import SHAPES, sized

    small_cap = WorkerPool(1, memory_mb=150, glsl=False)  # (only its settings are used)
    big = Case(sized(SHAPES["statements"], 1 << 20).encode())  # a few hundred MB to compile
    assert fuzz.rerun_alone(small_cap, big).finding == "memory"
    assert fuzz.rerun_alone(small_cap, Case(GOOD)).finding is None  # what a grown worker's cap met: not the input's


def test_hangs_memory_and_worker_deaths_count_only_when_they_repeat_alone():
    from fuzz_worker import Outcome

    assert fuzz.needs_repeating(Outcome("hang", "", 10.0, "hang"))
    assert fuzz.needs_repeating(Outcome("memory", "MemoryError", 1.0, "memory"))
    assert fuzz.needs_repeating(Outcome("crash", "worker died (exit -6)", 1.0, "crash:exit-6"))
    assert fuzz.needs_repeating(Outcome("crash", "SystemError: error return without exception set", 1.0,
                                        "crash:SystemError@parser.py:80"))
    # any other traceback, or a wrong answer, is the input's wherever it runs
    assert not fuzz.needs_repeating(Outcome("crash", "Traceback ...", 0.1, "crash:ValueError@check.py:12"))
    assert not fuzz.needs_repeating(Outcome("glsl-rejected", "error", 0.1, "glsl-rejected:0:1"))


def test_a_hang_is_rerun_alone_after_a_warm_up_case():
    # With no time at all every case is a hang, unless the rerun counted the start-up against it
    # or skipped the warm-up; with the campaigns' limit, a small shader is not.
    assert fuzz.rerun_alone(WorkerPool(1, timeout=0.0, glsl=False), Case(GOOD)).finding == "hang"
    assert fuzz.rerun_alone(WorkerPool(1, timeout=10.0, glsl=False), Case(GOOD)).finding is None


def test_the_worker_reports_unlocated_and_out_of_file_diagnostics():
    from fuzz_worker import _Checker

    checker = _Checker(glsl=False)
    assert checker.hlsl(GOOD, "ps_2_0", False) == (None, "", "")
    finding, _, signature = checker.hlsl(b"float4 main(float2 uv : TEXCOORD) : COLOR { return 1 +; }", "ps_2_0", False)
    assert finding is None  # a syntax error is the product working: located, no traceback
    finding, detail, _ = checker.hlsl(b"float4 main(float2 uv) : COLOR { return 1; }", "ps_3_0", True)
    assert finding == "rejected" and "X3502" in detail  # a generated program must compile


def test_ddmin_finds_a_one_minimal_subsequence():
    parts = list("abcdefghijklmnop")
    kept = ddmin(parts, lambda p: "d" in p and "k" in p, lambda: True)
    assert kept == ["d", "k"]


def test_shrink_keeps_the_failure_and_drops_the_rest():
    text = "\n".join(f"float g{i};" for i in range(50)) + "\nfloat4 main() : COLOR { return BAD; }\n"
    small = shrink(text.encode(), lambda data: b"BAD" in data)
    assert small == b"BAD"


def test_chunks_join_back_to_the_text():
    for _, text in corpus()[:40]:
        assert "".join(chunks(text)) == text


def test_mutators_are_reproducible_and_cases_cover_both_profiles_and_generation():
    pool_texts = [t for _, t in corpus()[:10]]
    for mutator in MUTATORS:
        a = mutator(random.Random(5), pool_texts[0], pool_texts)
        b = mutator(random.Random(5), pool_texts[0], pool_texts)
        assert a == b, mutator.__name__
    first = [c for _, c in zip(range(200), cases(1), strict=False)]
    assert first == [c for _, c in zip(range(200), cases(1), strict=False)]
    assert {c.profile for c in first} == {"ps_2_0", "ps_3_0"} and any(c.generated for c in first)
    assert any(c.suffix == ".ps" and c.origin.startswith("bytecode:") for c in first)  # compiled shaders too


def test_every_bytecode_seed_builds_so_its_mutations_reach_past_the_reader():
    from fuzz_inputs import LISTINGS, bytecode_corpus
    from shazzam.compiler.pipeline import build_bytecode

    seeds = bytecode_corpus()
    assert len(seeds) == len(LISTINGS)
    for data in seeds:
        build = build_bytecode(data)
        assert build.ok, [d.format() for d in build.diagnostics]


def test_binary_inputs_shrink_a_whole_token_at_a_time():
    data = b"".join(i.to_bytes(4, "little") for i in range(40))
    small = shrink(data, lambda d: (7).to_bytes(4, "little") in d and len(d) % 4 == 0, words=True)
    assert small == (7).to_bytes(4, "little")


def test_repeating_a_long_piece_stays_within_the_input_bound():
    # a mutation repeats a line or a run of tokens up to 50,000 times; a piece can be long already
    # (an earlier mutation's 3 MB line asked for 150 GB, and the fuzzer itself ran out of memory)
    text = "float4 main(float2 uv : TEXCOORD) : COLOR { return " + "1" * 30_000 + "; }\n"
    for seed in range(60):
        for mutator in (long_run, duplicate_tokens):
            assert len(mutator(random.Random(seed), text, [])) <= len(text) + MAX_INPUT
