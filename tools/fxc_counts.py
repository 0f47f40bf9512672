"""Our D3D9 instruction counts against Microsoft fxc's, on shaders whose fxc listing is known.

    .venv/bin/python tools/fxc_counts.py DIR               # table and summary
    .venv/bin/python tools/fxc_counts.py DIR --diff NAME   # fxc's instructions beside ours

DIR holds one folder per pair: the HLSL source (any .fx/.hlsl/.psh/.txt file but fxc.txt), fxc's
listing as `fxc /Fc` or `fxc /Fh` wrote it (`fxc.txt`), and `meta.json` with at least "profile"
and "entry" (the listing's own profile line wins when they disagree). fxc's counts are its
`// approximately N instruction slots used (T texture, A arithmetic)` line; ours are what
emit_d3d9 reports. Issue 10 asks for "instruction counts within 15 % of fxc's on the same
source": the summary says how many pairs are, the median ratio ours/fxc, the worst pairs, the
opcodes we emit more often than fxc over all pairs, and the refusals apart (what we said).
The pairs are other people's code: keep DIR outside the repository. Exit status 0 whatever it
finds (it measures).
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import sys
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

from shazzam.compiler.back.d3d9 import emit_d3d9
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.front.d3dbc import disassemble, read_shader
from shazzam.compiler.pipeline import BuildOptions, build_effect

TOLERANCE = 0.15
SOURCE_SUFFIXES = (".fx", ".hlsl", ".psh", ".fxh", ".txt")
_SLOTS = re.compile(r"approximately (\d+) instruction slots? used(?: \((\d+) texture, (\d+) arithmetic\))?")
_PROFILE = re.compile(r"^\s*(ps_\d_(?:\d|a|b|x|sw))\s*$")
# Lines of a listing that are no instruction: declarations, literals, fxc's `#line` markers.
_NOT_INSTRUCTION = re.compile(r"^(def[bi]?|dcl\w*|#line)\b")


@dataclass(frozen=True)
class Listing:
    """What an fxc-style listing says: its profile, its instruction lines and its slot counts
    (None where it has no "approximately" line; texture None where it gives only the total)."""

    profile: str | None
    instructions: tuple[str, ...]
    total: int | None
    texture: int | None
    arithmetic: int | None

    def opcodes(self) -> Counter:
        return Counter(line.split()[0] for line in self.instructions)


def parse_listing(text: str) -> Listing:
    """fxc's `/Fc` listing or `/Fh` header (the disassembly inside `#if 0`), or our disassembler's
    text, which has the same form: the profile line, then one instruction a line until the
    "approximately" comment or the end of the `#if 0` block."""
    profile, lines = None, []
    total = texture = arithmetic = None
    for raw in text.splitlines():
        line = raw.strip()
        found = _SLOTS.search(line)
        if found:
            total = int(found.group(1))
            if found.group(2) is not None:
                texture, arithmetic = int(found.group(2)), int(found.group(3))
            break
        if profile is None:
            match = _PROFILE.match(line)
            if match:
                profile = match.group(1)
            continue
        if line.startswith("#endif"):
            break
        if line and not line.startswith("//") and not _NOT_INSTRUCTION.match(line):
            lines.append(line)
    return Listing(profile, tuple(lines), total, texture, arithmetic)


@dataclass
class Result:
    name: str
    profile: str
    fxc: Listing
    ours: Listing | None = None  # our disassembly, parsed like fxc's
    arithmetic: int = 0
    texture: int = 0
    refusal: str | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def total(self) -> int:
        return self.arithmetic + self.texture

    @property
    def ratio(self) -> float | None:
        return self.total / self.fxc.total if self.refusal is None and self.fxc.total else None


def our_profile(profile: str) -> str:
    """The profile we compile for: ps_2_a / ps_2_b / ps_2_x are ps_2_0 with larger limits, which
    our back end does not target; ps_3_0 is itself."""
    return "ps_3_0" if profile.startswith("ps_3") else "ps_2_0"


def source_file(folder: Path) -> Path | None:
    found = sorted(p for p in folder.iterdir() if p.suffix.lower() in SOURCE_SUFFIXES and p.name != "fxc.txt")
    return found[0] if found else None


def measure(folder: Path) -> Result | None:
    """Compile one pair's source for its listing's profile and entry; None when the folder is
    not a pair (no fxc.txt or no source)."""
    listing_path, meta_path, source = folder / "fxc.txt", folder / "meta.json", source_file(folder)
    if not listing_path.is_file() or source is None:
        return None
    meta = json.loads(meta_path.read_text(encoding="utf-8")) if meta_path.is_file() else {}
    fxc = parse_listing(listing_path.read_text(encoding="utf-8", errors="replace"))
    declared = fxc.profile or meta.get("profile", "ps_2_0")
    profile = our_profile(declared)
    result = Result(folder.name, declared if declared == profile else f"{declared}->{profile}", fxc)
    options = BuildOptions(profile=profile, entry=meta.get("entry") or "main", languages=())
    build = build_effect(source.read_text(encoding="utf-8", errors="replace"), source.name, options)
    if not build.ok:
        result.refusal = build.errors[0].format()
        return result
    module = build.compilation.module
    if module.profile != profile:
        result.notes.append(f"compiled as {module.profile}")
    diags = Diagnostics()
    shader = emit_d3d9(module, diags)
    if shader is None:
        result.refusal = "; ".join(d.format() for d in diags.errors) or "emit_d3d9 gave no shader"
        return result
    result.arithmetic, result.texture = shader.arithmetic, shader.texture
    # Our own reader checks what the back end wrote (its validator should have refused the same).
    read = Diagnostics()
    parsed = read_shader(shader.bytecode, source.name, read)
    if parsed is None:
        result.notes.append("our reader refuses our bytecode: " + "; ".join(d.format() for d in read.errors))
        result.ours = parse_listing(f"{profile}\n{shader.listing}")  # the back end's own notation
    else:
        result.ours = parse_listing(disassemble(parsed))
    return result


def pairs(root: Path) -> list[Path]:
    return sorted(p for p in root.iterdir() if p.is_dir() and (p / "fxc.txt").is_file())


def _counts(arithmetic: int | None, texture: int | None, total: int | None) -> str:
    if total is None:
        return f"{'-':>5} {'-':>4} {'-':>5}"
    a = "-" if arithmetic is None else str(arithmetic)
    t = "-" if texture is None else str(texture)
    return f"{a:>5} {t:>4} {total:>5}"


def table(results: list[Result]) -> str:
    width = max([len(r.name) for r in results] + [4])
    out = [f"{'pair':<{width}}  {'profile':<14} {'fxc: arith tex total':>17}   {'ours: arith tex total':>17}   ratio"]
    for r in results:
        fxc = _counts(r.fxc.arithmetic, r.fxc.texture, r.fxc.total)
        if r.refusal is not None:
            out.append(f"{r.name:<{width}}  {r.profile:<14} {fxc}   refused")
            continue
        ratio = "-" if r.ratio is None else f"{r.ratio:.2f}"
        note = f"  ({'; '.join(r.notes)})" if r.notes else ""
        out.append(f"{r.name:<{width}}  {r.profile:<14} {fxc}   {_counts(r.arithmetic, r.texture, r.total)}   "
                   f"{ratio:>5}{note}")
    return "\n".join(out)


def summary(results: list[Result], worst: int = 5) -> str:
    compared = [r for r in results if r.ratio is not None]
    refused = [r for r in results if r.refusal is not None]
    out = [f"{len(results)} pairs: {len(compared)} compared, {len(refused)} refused, "
           f"{len(results) - len(compared) - len(refused)} without fxc's count"]
    if compared:
        ratios = [r.ratio for r in compared]
        within = sum(abs(x - 1) <= TOLERANCE for x in ratios)
        not_over = sum(x <= 1 + TOLERANCE for x in ratios)
        out.append(f"median ratio ours/fxc {statistics.median(ratios):.3f} (mean {statistics.mean(ratios):.3f}); "
                   f"within +-15 %: {within}/{len(compared)}; at most 15 % over: {not_over}/{len(compared)}; "
                   f"total slots ours {sum(r.total for r in compared)} vs fxc {sum(r.fxc.total for r in compared)}")
        out.append("worst: " + ", ".join(f"{r.name} {r.total}/{r.fxc.total} ({r.ratio:.2f})"
                                          for r in sorted(compared, key=lambda r: -r.ratio)[:worst]))
        more = opcode_excess(compared)
        if more:
            out.append("opcodes we emit more than fxc (all compared pairs): "
                       + ", ".join(f"{op} +{n}" for op, n in more.most_common()))
    for r in refused:
        out.append(f"refused {r.name}: {r.refusal}")
    return "\n".join(out)


def opcode_excess(results: list[Result]) -> Counter:
    """Per opcode, how many more instructions we emit than fxc, summed over the pairs (only the
    opcodes where we emit more)."""
    ours, theirs = Counter(), Counter()
    for r in results:
        if r.ours is not None:
            ours += r.ours.opcodes()
            theirs += r.fxc.opcodes()
    return Counter({op: n - theirs[op] for op, n in ours.items() if n > theirs[op]})


def side_by_side(result: Result) -> str:
    """fxc's instruction lines beside ours, then the opcode counts that differ."""
    left = list(result.fxc.instructions)
    right = list(result.ours.instructions) if result.ours is not None else [result.refusal or "(no listing)"]
    width = max([len(line) for line in left] + [len("fxc")]) + 2
    out = [f"{result.name} ({result.profile}): fxc {result.fxc.total} slots, ours "
           + (f"{result.total}" if result.refusal is None else "refused"),
           f"{'fxc':<{width}}ours"]
    for i in range(max(len(left), len(right))):
        a = left[i] if i < len(left) else ""
        b = right[i] if i < len(right) else ""
        out.append(f"{a:<{width}}{b}")
    if result.ours is not None:
        theirs, ours = result.fxc.opcodes(), result.ours.opcodes()
        differ = [f"{op} {theirs[op]}->{ours[op]}" for op in sorted(set(theirs) | set(ours)) if theirs[op] != ours[op]]
        out.append("opcodes fxc->ours: " + (", ".join(differ) if differ else "the same"))
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", type=Path, help="folder of pairs (NAME/source, NAME/fxc.txt, NAME/meta.json)")
    parser.add_argument("--diff", metavar="NAME", help="print fxc's listing beside ours for this pair")
    args = parser.parse_args(argv)
    if args.diff:
        result = measure(args.dir / args.diff)
        if result is None:
            print(f"{args.dir / args.diff}: no fxc.txt and source there", file=sys.stderr)
            return 2
        print(side_by_side(result))
        return 0
    results = [r for r in (measure(p) for p in pairs(args.dir)) if r is not None]
    if not results:
        print(f"{args.dir}: no pairs", file=sys.stderr)
        return 2
    print(table(results))
    print()
    print(summary(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
