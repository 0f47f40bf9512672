"""The fuzzer's workers: each input runs in a subprocess with a time and a memory cap.

`WorkerPool(n)` keeps n workers (`python tools/fuzz_worker.py`), each reading cases from its stdin
and answering one JSON line per case. A worker that runs past the time limit is killed (a *hang*);
one that dies or runs out of memory is replaced. So a campaign survives anything an input does,
and a worker serves thousands of inputs (its GL context and imports are made once).

What a worker checks, per case (`examine`), is the user's path through the product: the bytes
are opened as a file (`pipeline.build_file`: decoding, preprocessing, checking, limits, GLSL, C#,
VB), every diagnostic must carry a span inside its file, and an accepted program's GLSL must be
accepted by the real GL driver and render one small frame. The classes of findings:

| class | what |
| --- | --- |
| crash | an exception escaped (a traceback), or an internal-error diagnostic (SZ3199) |
| hang | the case ran past the time limit |
| memory | it ran past the memory limit |
| glsl-rejected | the compiler accepted the HLSL, the GL driver refused the GLSL it generated |
| unlocated | a diagnostic without a span, or with a span outside its file |
| rejected | a generated (well-typed) program did not compile |

Another kind of input (a `.ps` bytecode reader, say) is a new entry in `TARGETS`: a function
from the case to a finding or None, run in the same workers.
"""

from __future__ import annotations

import contextlib
import json
import os
import resource
import selectors
import signal
import struct
import subprocess
import sys
import tempfile
import time
import traceback
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

CLASSES = ("crash", "hang", "memory", "glsl-rejected", "unlocated", "rejected")
INTERNAL_CODES = ("SZ3199", "SZ3299")  # "internal error ... please report this shader"


@dataclass(frozen=True)
class Outcome:
    finding: str | None  # one of CLASSES, or None: the product behaved
    detail: str = ""  # the traceback's last line, the diagnostic, the driver's message
    seconds: float = 0.0
    signature: str = ""  # what identifies the same bug while shrinking (class + where)


# --------------------------------------------------------------------------- in the worker
class _Checker:
    """The checks one worker runs; the GL context is made once per worker."""

    def __init__(self, glsl: bool) -> None:
        self.folder = Path(tempfile.mkdtemp(prefix="shazzam-fuzz-"))
        self.renderer = None
        if glsl:
            from shazzam.runtime.context import create_context
            from shazzam.runtime.effect import Renderer

            self.renderer = Renderer(create_context())

    def hlsl(self, data: bytes, profile: str, generated: bool, suffix: str = ".fx") -> tuple[str | None, str, str]:
        from shazzam.compiler.pipeline import BuildOptions, build_file

        path = self.folder / f"Effect{suffix}"  # ".ps": the bytecode reader
        path.write_bytes(data)
        build = build_file(path, BuildOptions(profile=profile))
        for d in build.diagnostics:
            if d.code in INTERNAL_CODES:
                return "crash", d.format()[:400], f"crash:{d.code}"
            if d.severity.value == "note":
                continue
            if d.span is None:
                return "unlocated", d.format()[:400], f"unlocated:{d.code}"
            file = d.span.file
            n = len(file.text) if hasattr(file, "text") else file.size  # a SourceFile, or a .ps's BinaryFile
            if not (0 <= d.span.start <= d.span.end <= n):
                return "unlocated", f"span {d.span.start}..{d.span.end} outside a file of {n}: {d.format()[:300]}", \
                    f"unlocated:{d.code}"
        if not build.ok:
            if generated and profile == "ps_3_0":
                first = build.errors[0]
                return "rejected", first.format()[:400], f"rejected:{first.code}"
            return None, "", ""
        if self.renderer is not None and build.glsl is not None and build.metadata is not None:
            from shazzam.runtime.effect import ShaderBuildError

            self.renderer._programs.clear()  # every program is compiled afresh, and none kept
            try:
                effect = self.renderer.effect(build.glsl, build.metadata)
            except ShaderBuildError as exc:
                first = next((line for line in str(exc).splitlines() if "error" in line.lower()), str(exc))
                return "glsl-rejected", f"{first[:300]}\n{build.glsl.source[:3000]}", "glsl-rejected"
            effect.render((4, 4))
            effect.program.release()
        return None, "", ""


TARGETS: dict[str, Callable[[_Checker, bytes, str, bool, str], tuple[str | None, str, str]]] = {
    "hlsl": _Checker.hlsl,
}


def _limit_memory(megabytes: int) -> None:
    """Address space: what the worker has now (Python, numpy, the GL driver) plus `megabytes`."""
    with open("/proc/self/status") as f:
        vm = next(int(line.split()[1]) for line in f if line.startswith("VmSize:"))
    cap = (vm << 10) + (megabytes << 20)
    resource.setrlimit(resource.RLIMIT_AS, (cap, cap))


def worker_main(glsl: bool, memory_mb: int) -> int:
    """Read framed cases from stdin, answer one JSON line each, forever."""
    checker = _Checker(glsl)
    _limit_memory(memory_mb)
    stdin, stdout = sys.stdin.buffer, sys.stdout
    while True:
        head = stdin.read(4)
        if len(head) < 4:
            return 0
        message = json.loads(stdin.read(struct.unpack("<I", head)[0]))
        data = bytes.fromhex(message["data"])
        started = time.perf_counter()
        fatal = False
        try:
            finding, detail, signature = TARGETS[message.get("target", "hlsl")](
                checker, data, message["profile"], message["generated"], message.get("suffix", ".fx"))
        except MemoryError:
            finding, detail, signature, fatal = "memory", "MemoryError", "memory", True
        except RecursionError as exc:
            finding, detail, signature = "crash", _last_frames(exc), f"crash:{_where(exc)}"
            fatal = True
        except Exception as exc:  # noqa: BLE001 (every escape is the finding)
            finding, detail, signature = "crash", _last_frames(exc), f"crash:{_where(exc)}"
        seconds = time.perf_counter() - started
        stdout.write(json.dumps({"finding": finding, "detail": detail, "seconds": seconds, "signature": signature}) + "\n")
        stdout.flush()
        if fatal:  # the interpreter's state is suspect after these: start afresh
            return 3


def _where(exc: BaseException) -> str:
    tb = traceback.extract_tb(exc.__traceback__)
    last = tb[-1] if tb else None
    return f"{type(exc).__name__}@{Path(last.filename).name}:{last.lineno}" if last else type(exc).__name__


def _last_frames(exc: BaseException) -> str:
    lines = traceback.format_exception(type(exc), exc, exc.__traceback__)
    text = "".join(lines)
    return text[-1500:]


# --------------------------------------------------------------------------- in the parent
class _Worker:
    def __init__(self, glsl: bool, memory_mb: int) -> None:
        # No shader cache: every input costs the GL driver what it costs a user's first compile, and
        # a finding replays as it was found (a cached program once hid a 4.5 GB driver compile).
        env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1", "MESA_SHADER_CACHE_DISABLE": "true"}
        self.process = subprocess.Popen(
            [sys.executable, __file__, "--glsl" if glsl else "--no-glsl", str(memory_mb)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env, start_new_session=True,
        )  # fmt: skip
        self.buffer = b""
        self.fresh = True  # its first case also waits for its start-up (imports, the GL context)
        self.case = None
        self.deadline = 0.0
        self.started = 0.0

    def send(self, case, timeout: float, target: str) -> None:
        message = json.dumps({"data": case.data.hex(), "profile": case.profile, "generated": case.generated,
                              "target": target, "suffix": getattr(case, "suffix", ".fx")}).encode()  # fmt: skip
        self.case = case
        self.started = time.perf_counter()
        self.deadline = self.started + timeout
        assert self.process.stdin is not None
        try:
            self.process.stdin.write(struct.pack("<I", len(message)) + message)
            self.process.stdin.flush()
        except (BrokenPipeError, OSError):
            pass  # it died: the read side reports it

    def kill(self) -> None:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(self.process.pid, signal.SIGKILL)
        self.process.wait()


class WorkerPool:
    """`run(cases)` yields (case, Outcome) as workers finish them, in any order."""

    def __init__(self, workers: int = 1, *, timeout: float = 10.0, memory_mb: int = 1536, glsl: bool = True,
                 target: str = "hlsl", startup_timeout: float = 60.0) -> None:  # fmt: skip
        self.size, self.timeout, self.memory_mb, self.glsl, self.target = workers, timeout, memory_mb, glsl, target
        self.startup_timeout = startup_timeout
        self.restarts = 0
        self._idle: list[_Worker] = []

    def _new(self) -> _Worker:
        return _Worker(self.glsl, self.memory_mb)

    def run(self, cases: Iterable) -> Iterator[tuple[object, Outcome]]:
        it = iter(cases)
        selector = selectors.DefaultSelector()
        busy: dict[int, _Worker] = {}
        exhausted = False
        workers = self._idle or [self._new() for _ in range(self.size)]
        self._idle = []

        def feed(w: _Worker) -> bool:
            nonlocal exhausted
            if exhausted:
                return False
            case = next(it, None)
            if case is None:
                exhausted = True
                return False
            w.send(case, self.timeout + (self.startup_timeout if w.fresh else 0), self.target)
            assert w.process.stdout is not None
            selector.register(w.process.stdout, selectors.EVENT_READ, w)
            busy[id(w)] = w
            return True

        def replace(w: _Worker) -> _Worker:
            w.kill()
            self.restarts += 1
            return self._new()

        for w in workers:
            if not feed(w):
                self._idle.append(w)
        try:
            yield from self._collect(selector, busy, feed, replace)
        finally:  # the caller stopped early: what is still running is of no use
            for w in busy.values():
                w.kill()
            selector.close()

    def _collect(self, selector, busy, feed, replace) -> Iterator[tuple[object, Outcome]]:
        while busy:
            now = time.perf_counter()
            wait = max(0.0, min(w.deadline for w in busy.values()) - now)
            for key, _ in selector.select(timeout=wait):
                w: _Worker = key.data
                chunk = os.read(key.fd, 65536)
                if chunk:
                    w.buffer += chunk
                    if b"\n" not in w.buffer:
                        continue
                    line, w.buffer = w.buffer.split(b"\n", 1)
                    answer = json.loads(line)
                    outcome = Outcome(answer["finding"], answer["detail"], answer["seconds"], answer["signature"])
                else:  # EOF: it died (a segfault, or it exited after a MemoryError)
                    code = w.process.wait()
                    outcome = Outcome("crash", f"worker died (exit {code})", time.perf_counter() - w.started,
                                      f"crash:exit{code}")
                selector.unregister(key.fileobj)
                del busy[id(w)]
                case = w.case
                w.fresh = False
                if not chunk or outcome.finding == "memory" or w.process.poll() is not None:
                    w = replace(w)
                yield case, outcome
                if not feed(w):
                    self._idle.append(w)
            now = time.perf_counter()
            for w in [w for w in busy.values() if now >= w.deadline]:
                assert w.process.stdout is not None
                selector.unregister(w.process.stdout)
                del busy[id(w)]
                case = w.case
                nw = replace(w)
                yield case, Outcome("hang", f"no answer in {self.timeout:g} s", now - w.started, "hang")
                if not feed(nw):
                    self._idle.append(nw)

    def close(self) -> None:
        for w in self._idle:
            w.kill()
        self._idle = []

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


if __name__ == "__main__":
    sys.exit(worker_main(sys.argv[1] == "--glsl", int(sys.argv[2])))
