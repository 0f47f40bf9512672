"""The one entry point everything uses: HLSL text (or a file) -> checked IR plus diagnostics."""

from __future__ import annotations

import contextlib
import gc
import stat
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from . import ir
from .diagnostics import Diagnostic, Diagnostics, Severity
from .encoding import W_ENCODING_ASSUMED, Decoded, DecodeError, decode
from .front.check import check
from .front.parser import parse
from .front.preprocess import preprocess
from .limits import SlotEstimate, check_limits
from .loops import check_loops, loop_bounds
from .source import SourceFile, Span
from .tags import EarlyTags, declared_entry, declared_profile, early_tags
from .uninit import check_uninitialized

MAX_SOURCE_BYTES = 4 * 1024 * 1024


@dataclass
class Compilation:
    source: SourceFile
    module: ir.Module | None
    diagnostics: list[Diagnostic]
    slots: SlotEstimate | None = None  # the estimated instruction slots (compiler.limits)
    # loops.loop_bounds(module), found once here for every later stage (the search walks every
    # expression; the back ends would each run it again); None where no bounds were searched
    bounds: dict | None = None
    # the main file's tags where the driver read them for <profile> / <entry> (compiler.effect
    # reuses them rather than reading the file's `///` blocks again); None where it did not
    tags: EarlyTags | None = None

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.is_error]

    @property
    def warnings(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity.value == "warning"]

    @property
    def ok(self) -> bool:
        return self.module is not None and not self.errors


def compile_hlsl(
    text: str,
    filename: str = "Effect.fx",
    *,
    profile: str = "ps_2_0",
    entry: str = "main",
    include_dirs: Sequence[str | Path] = (),
    defines: Mapping[str, str] | None = None,
    read_file: Callable[[Path], str | Decoded] | None = None,
    estimate: bool = True,
) -> Compilation:
    """Preprocess, parse and check `text`. Syntax errors stop before type checking (as fxc).

    `profile` is the default shader model: a `<profile>` tag in the main file overrides it, and
    the module's `profile` is the one it was checked for. `entry` is the default entry point,
    which an `<entry>` tag overrides likewise. `estimate=False` leaves out the slot estimate
    (`estimate_limits`: `slots` stays None) for a caller that counts the emitted `.ps` instead
    and runs the estimate itself only where that count cannot answer (compiler.pipeline).
    """
    with cyclic_gc_paused():
        return _compile(text, filename, profile, entry, include_dirs, defines, read_file, estimate)


@contextlib.contextmanager
def cyclic_gc_paused() -> Iterator[None]:
    """Python's cycle collector off while a compile runs: the tokens, tree and IR of a large file
    are millions of objects that all live until the end, and each full collection walks all of
    them again (measured: a third to a half of a megabyte compile). Reference counting still
    frees everything acyclic at once; the collector runs again as soon as the compile ends.

    Everything allocated meanwhile is still in the youngest generation then, so the first
    collection after it would walk the whole result at once (measured: 0.4 s after a megabyte
    compile, with the editor's UI waiting on the GIL). Freezing and unfreezing moves those
    objects to the oldest generation without walking them: a later full collection still finds
    any cycle among them, and a result dropped before then (the editor's previous build) is
    freed by reference counting without ever being walked."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.freeze()
            gc.unfreeze()
            gc.enable()


def _compile(text: str, filename: str, profile: str, entry: str, include_dirs: Sequence[str | Path],
             defines: Mapping[str, str] | None, read_file: Callable[[Path], str | Decoded] | None,
             estimate: bool) -> Compilation:  # fmt: skip
    source = SourceFile(filename, text)
    diags = Diagnostics()
    early = early_tags(source)  # one read of the tags for both (and for compiler.effect)
    profile = declared_profile(source, profile, diags, early)
    entry = declared_entry(source, entry, diags, early)
    tokens = preprocess(source, diags, include_dirs=include_dirs, defines=defines, read_file=read_file)
    module = None
    if not diags.has_errors:
        unit = parse(tokens, diags, preprocessed=True)
        if not diags.has_errors:
            module = check(unit, diags, profile=profile, entry=entry)
    slots = None
    bounds = None
    if module is not None:
        found = _check_unrolling(module, diags)
        if not diags.has_errors:  # fxc's optimiser warns (X4000) only about code that compiles
            # one search for the loop bounds serves every stage (it walks every expression)
            bounds = loop_bounds(module) if found is None else found
            check_uninitialized(module, diags, bounds)
            if estimate:
                slots = estimate_limits(module, diags, bounds)
    return Compilation(source, module, list(diags), slots, bounds, early)


def estimate_limits(module: ir.Module, diags: Diagnostics, bounds: dict | None = None) -> SlotEstimate:
    """The last stage of a compile: compiler.limits' estimate, its warnings, and the error for a
    shader certainly past every profile's slots."""
    slots = check_limits(module, diags, bounds)
    _refuse_far_too_many_slots(module, slots, diags)
    return slots


# fxc refuses past 512 instruction slots (X5608, the most any pixel shader profile here allows).
# The estimate is an estimate, so past the limit it only warns; at twice the limit it is certainly
# over, and an error, as fxc's: no GLSL is generated, so no GL driver spends seconds on a program
# of thousands of instructions that no D3D9 device could run.
MAX_SLOTS = 512
CERTAINLY_TOO_MANY_SLOTS = 2 * MAX_SLOTS


def _refuse_far_too_many_slots(module: ir.Module, slots: SlotEstimate, diags: Diagnostics) -> None:
    if slots.slots > CERTAINLY_TOO_MANY_SLOTS:
        notes = tuple((f"about {n} instruction slots on this line", s) for s, n in slots.heaviest[:3])
        least = "" if slots.complete else "at least "
        diags.error("X5608", f"compiled shader code uses too many instruction slots (estimated {least}{slots.slots}, more "
                    f"than twice the {MAX_SLOTS} that {module.profile} allows at most)",
                    module.entry.span if module.entry else None, *notes)


def _check_unrolling(module: ir.Module, diags: Diagnostics) -> dict | None:
    """ps_2_0 loops must unroll (X3511). The checker already reports loops bounded by a uniform,
    at the loop's span: those are not said twice. Returns the loop bounds it found, or None."""
    said = {(d.span.file.origin, d.span.start) for d in diags if d.code == "X3511" and d.span}
    found = Diagnostics()
    bounds = check_loops(module, found)
    if said:
        diags.extend(d for d in found if d.span is None or (d.span.file.origin, d.span.start) not in said)
    else:  # (most compiles: nothing to leave out, no test per loop)
        diags.extend(found)
    return bounds


def compile_file(
    path: str | Path,
    *,
    profile: str = "ps_2_0",
    entry: str = "main",
    include_dirs: Sequence[str | Path] = (),
    defines: Mapping[str, str] | None = None,
    read_file: Callable[[Path], str | Decoded] | None = None,
    estimate: bool = True,
) -> Compilation:
    """`compile_hlsl` on a file; a file that cannot be read gives an X1507 diagnostic, not an exception.

    The bytes may be in any encoding compiler.encoding reads; where it had to assume a code page,
    a warning (SZ0010) says so at the first byte that is not UTF-8. The file's own folder is
    searched for `#include "..."` first, as fxc does. `profile` is the default that a
    `<profile>` tag overrides.
    """
    path = Path(path)
    problem = None
    decoded = None
    try:
        info = path.stat()
        size = info.st_size
        if size > MAX_SOURCE_BYTES:
            problem = f"failed to open source file: '{path}' is {size} bytes, more than the 4 MB a shader may have"
        elif not (stat.S_ISREG(info.st_mode) or stat.S_ISDIR(info.st_mode)):  # /dev/zero, a FIFO: never ends
            problem = f"failed to open source file: '{path}' is not a regular file"
        else:
            decoded = decode(path.read_bytes())
    except FileNotFoundError:
        problem = f"failed to open source file: '{path}' (no such file)"
    except IsADirectoryError:
        problem = f"failed to open source file: '{path}' is a folder"
    except DecodeError as exc:
        problem = f"failed to open source file: '{path}': {exc}"
    except ValueError as exc:  # a path with a NUL character
        problem = f"failed to open source file: {str(path)!r} ({exc})"
    except OSError as exc:
        problem = f"failed to open source file: '{path}' ({exc.strerror or exc})"
    if problem is not None or decoded is None:
        source = SourceFile(str(path), "")
        diags = Diagnostics()
        # The file itself: its name, line 1.
        diags.error("X1507", problem or f"failed to open source file: '{path}'", Span(source, 0, 0))
        return Compilation(source, None, list(diags))
    compilation = compile_hlsl(decoded.text, str(path), profile=profile, entry=entry,
                               include_dirs=(path.parent, *include_dirs), defines=defines, read_file=read_file,
                               estimate=estimate)
    if decoded.assumed:
        span = Span(compilation.source, decoded.at, decoded.at + 1)
        compilation.diagnostics.insert(0, Diagnostic(Severity.WARNING, W_ENCODING_ASSUMED, decoded.warning, span))
    return compilation
