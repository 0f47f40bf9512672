"""What the fuzzer feeds the compiler: mutations of our own shaders, and generated programs.

A `Case` is the bytes of one `.fx` file (the editor opens files as bytes: encodings, BOMs and NUL
characters are part of the attack surface) plus the default profile it is compiled for. Mutations
work on a tokenised form (`chunks`: words, numbers, punctuation and the whitespace between them,
so that joining them gives the text back exactly) and are stacked one to three at a time. Each
mutator is a small pure function of a random generator and the text, so a seed replays a run.

Generated programs come from tests/accuracy/random_programs.py (well-typed HLSL that both back
ends must agree on); they must compile, and their GLSL must pass the real driver.

Compiled shaders (`.ps`, D3D9 bytecode, which the editor opens too) are a third kind: listings
assembled by compiler.front.d3dbc, mutated a 32-bit token at a time (bit flips, boundary values,
deletion, duplication, splicing, huge comment and instruction lengths, truncation).
"""

from __future__ import annotations

import functools
import random
import re
import struct
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests" / "accuracy"))

import random_programs  # noqa: E402  (the generator the accuracy tests use)

sys.path.insert(0, str(REPO / "bench"))
import large_inputs  # noqa: E402  (the benchmark's large shapes)

PROFILES = ("ps_2_0", "ps_3_0")
MAIN = "float4 main(float2 uv : TEXCOORD) : COLOR\n{\n    return %s;\n}\n"
MAX_INPUT = 3_000_000  # characters: an input stays around a megabyte or three (the driver refuses past 4 MB)


@dataclass(frozen=True)
class Case:
    data: bytes
    profile: str = "ps_2_0"
    origin: str = ""  # how it was made: "mutated:<file>:<mutators>" or "generated:<kind>:<seed>"
    generated: bool = False  # a generated program must compile (ps_3_0) and pass the driver
    suffix: str = ".fx"  # the file's extension: ".ps" is read as bytecode


# --------------------------------------------------------------------------- corpus
def corpus() -> list[tuple[str, str]]:
    """(name, text) of every shader in samples/ and tests/, in a stable order."""
    out = []
    for folder in ("samples", "tests", "app"):
        for path in sorted((REPO / folder).rglob("*.fx*")):
            if "fuzz_cases" in path.parts:
                continue
            try:
                out.append((str(path.relative_to(REPO)), path.read_text("utf-8")))
            except (UnicodeDecodeError, OSError):
                continue
    return out


_CHUNK = re.compile(r"\s+|[A-Za-z_]\w*|\d[\w.]*|\.\d\w*|//[^\n]*|/\*.*?\*/|\"[^\"\n]*\"|.", re.S)


def chunks(text: str) -> list[str]:
    """Words, numbers, punctuation, comments and whitespace runs; ''.join gives `text` back."""
    return _CHUNK.findall(text)


def _tokens(parts: list[str]) -> list[int]:
    """Indices of the chunks that are not whitespace."""
    return [i for i, p in enumerate(parts) if not p.isspace()]


# --------------------------------------------------------------------------- mutators
GIANT_SIZES = ["0", "-1", "65536", "65537", "1048576", "2147483647", "2147483648", "4294967296",
               "1000000000000", "18446744073709551616", "1" * 40, "9" * 5000, "1" * 8192]  # fmt: skip
HUGE_NUMBERS = ["1e400", "1e-400", "1e38", "3.4e38f", "1" * 9000 + ".5", "." + "0" * 5000 + "1",
                "0x" + "f" * 5000, "0" + "7" * 5000, "1" * 4301, "1e" + "9" * 5000, "0x", "1e+", "1.#INF",
                "4294967295u", "2147483648", "-2147483648", "1" * 400 + "e-400"]  # fmt: skip


def delete_tokens(rng: random.Random, text: str, pool: list[str]) -> str:
    parts = chunks(text)
    toks = _tokens(parts)
    if not toks:
        return text
    start = rng.choice(toks)
    for i in range(start, min(len(parts), start + rng.choice([1, 1, 2, 3, 8]))):
        parts[i] = ""
    return "".join(parts)


def duplicate_tokens(rng: random.Random, text: str, pool: list[str]) -> str:
    parts = chunks(text)
    if not parts:
        return text
    i = rng.randrange(len(parts))
    j = min(len(parts), i + rng.choice([1, 2, 5, 20]))
    times = _bounded(rng.choice([1, 2, 10, 1000]), sum(map(len, parts[i:j])))
    return "".join(parts[:j] + parts[i:j] * times + parts[j:])


def _bounded(times: int, length: int) -> int:
    """`times` repeats of a piece of `length` characters, or fewer: as many as MAX_INPUT holds
    (at least one). A piece can be megabytes already (a long line, a huge literal), and one
    mutation repeating it 50,000 times asked for 150 GB (seed 20261231, the fuzzer's own
    MemoryError)."""
    return max(1, min(times, MAX_INPUT // max(1, length)))


def splice(rng: random.Random, text: str, pool: list[str]) -> str:
    """A run of tokens from another shader, inserted at a random place (or replacing one)."""
    other = chunks(rng.choice(pool))
    if not other:
        return text
    i = rng.randrange(len(other))
    piece = other[i : i + rng.choice([1, 3, 10, 50, 400])]
    parts = chunks(text)
    at = rng.randrange(len(parts) + 1)
    cut = rng.choice([0, 0, 1, 5])
    return "".join(parts[:at] + piece + parts[at + cut :])


def swap_tokens(rng: random.Random, text: str, pool: list[str]) -> str:
    parts = chunks(text)
    toks = _tokens(parts)
    if len(toks) < 2:
        return text
    a, b = rng.sample(toks, 2)
    parts[a], parts[b] = parts[b], parts[a]
    return "".join(parts)


def giant_size(rng: random.Random, text: str, pool: list[str]) -> str:
    """An integer (an array size, a register number, a loop bound) replaced by a huge one."""
    parts = chunks(text)
    numbers = [i for i, p in enumerate(parts) if p[:1].isdigit()]
    size = rng.choice(GIANT_SIZES)
    if numbers and rng.random() < 0.7:
        parts[rng.choice(numbers)] = size
        return "".join(parts)
    decl = rng.choice([f"float big[{size}]", f"float4 big[{size}] : register(c0)", f"static float big[{size}]",
                       f"static float big[{size}][{size}]", f"float big[{size}] : register(c{rng.choice(GIANT_SIZES)})",
                       f"sampler2D big[{size}]", f"struct B {{ float4 a[{size}]; }}; B big",
                       f"float4x4 big[{size}] : register(c100)", f"static const float big[{size}] = {{ 1, 2 }}"])  # fmt: skip
    return f"{decl};\n{text}"


def huge_literal(rng: random.Random, text: str, pool: list[str]) -> str:
    parts = chunks(text)
    numbers = [i for i, p in enumerate(parts) if p[:1].isdigit()]
    value = rng.choice(HUGE_NUMBERS)
    if numbers:
        parts[rng.choice(numbers)] = value
        return "".join(parts)
    return text + MAIN % value


def register_number(rng: random.Random, text: str, pool: list[str]) -> str:
    bank = rng.choice("csibtxC")
    number = rng.choice(["0", "31", "32", "223", "224", "65535", "2147483647", "2147483648", "4294967296",
                         "99999999999999999999", "1" * 5000, "", "-1", "0x10"])  # fmt: skip
    reg = f"register({rng.choice(['', 'ps, ', 'ps_3_0, '])}{bank}{number})"
    found = list(re.finditer(r"register\s*\([^)]*\)", text))
    if found:
        m = rng.choice(found)
        return text[: m.start()] + reg + text[m.end() :]
    return f"float4 r0 : {reg};\nsampler2D r1 : {reg};\n{text}"


def deep_nesting(rng: random.Random, text: str, pool: list[str]) -> str:
    depth = rng.choice([50, 200, 1000, 5000, 30000])
    form = rng.choice(["paren", "block", "if", "unary", "call", "index", "ternary", "cast", "struct"])
    if form == "paren":
        expr = "(" * depth + "uv.x" + ")" * depth
    elif form == "unary":
        expr = rng.choice(["-", "!", "~", "- "]) * depth + "uv.x"
    elif form == "call":
        expr = "abs(" * depth + "uv.x" + ")" * depth
    elif form == "index":
        expr = "float4(1,2,3,4)" + "[0]" * min(depth, 3) + "." + "x" * min(depth, 5000)
    elif form == "ternary":
        expr = "uv.x > 0.5 ? " * depth + "1" + " : 0" * depth
    elif form == "cast":
        expr = "(float)" * depth + "uv.x"
    else:
        expr = "uv.x"
    if form in ("block", "if", "struct"):
        opener = {"block": "{", "if": "if (uv.x > 0) {", "struct": "{"}[form]
        body = opener * depth + " uv.x += 1; " + "}" * depth
        return text + "\nfloat4 deep(float2 uv : TEXCOORD) : COLOR { " + body + " return uv.x; }\n"
    return text + "\nfloat deep(float2 uv) { return " + expr + "; }\n" if rng.random() < 0.5 else MAIN % expr


def macro_bomb(rng: random.Random, text: str, pool: list[str]) -> str:
    n = rng.choice([10, 20, 30, 64, 5000])
    kind = rng.choice(["double", "chain", "args", "paste_digits", "recursive", "if_nest", "long_body", "stringize"])
    if kind == "double":
        defs = "".join(f"#define A{i} A{i + 1} A{i + 1}\n" for i in range(n)) + f"#define A{n} 1\n"
        use = "A0"
    elif kind == "chain":
        defs = "".join(f"#define A{i} A{i + 1}\n" for i in range(n)) + f"#define A{n} 1\n"
        use = "A0"
    elif kind == "args":
        defs = "#define F(x) x x\n"
        use = "F(" * min(n, 40) + "1" + ")" * min(n, 40)
    elif kind == "paste_digits":  # an integer literal of 2**k digits, built by pasting
        k = rng.choice([8, 12, 13, 16])
        defs = "#define CAT(a, b) a##b\n#define X(a) CAT(a, a)\n#define D0 1\n" + "".join(
            f"#define D{i + 1} X(D{i})\n" for i in range(k))
        use = f"D{k}"
    elif kind == "recursive":
        defs = "#define F(x) G(x)\n#define G(x) F(x) x\n"
        use = "F(1)"
    elif kind == "if_nest":
        defs = "#if 1\n" * min(n, 2000) + "#endif\n" * min(n, 2000)
        use = "1"
    elif kind == "stringize":
        defs = "#define S(x) #x\n#define T(x) S(x)\n"
        use = "T(" + "a" * (n * 100) + ")"
    else:
        defs = "#define L " + " + ".join(["uv.x"] * (n * 10)) + "\n"
        use = "L"
    return defs + text.replace("return ", f"return {use} + ", 1) if "return " in text else defs + MAIN % use


def long_run(rng: random.Random, text: str, pool: list[str]) -> str:
    """Megabyte-sized inputs: a line, a declaration, a function or an expression repeated."""
    times = rng.choice([1000, 10000, 50000])
    kind = rng.choice(["line", "globals", "functions", "overloads", "expression", "statements", "calls", "switch",
                       "shape", "shape"])  # fmt: skip
    if kind == "shape":  # one of the benchmark's megabyte shapes (bench/large_inputs.py), at some size
        name = rng.choice(sorted(large_inputs.SHAPES))
        return large_inputs.sized(large_inputs.SHAPES[name], rng.choice([16, 64, 256, 1024]) * 1024)
    lines = text.split("\n")
    if kind == "line" and lines:
        i = rng.randrange(len(lines))
        return "\n".join(lines[:i] + [lines[i]] * _bounded(times, len(lines[i]) + 1) + lines[i:])
    if kind == "globals":
        return "".join(f"float g{i};\n" for i in range(times)) + text
    if kind == "functions":
        return "".join(f"float f{i}(float x) {{ return x * {i}; }}\n" for i in range(times // 10)) + text
    if kind == "overloads":
        types = ["float", "float2", "float3", "float4", "int", "half", "bool", "float2x2"]
        return "".join(f"float ov({types[i % 8]} x, {types[(i // 8) % 8]} y{'' if i < 64 else f', float z{i}'}) {{ return 1; }}\n"
                       for i in range(min(times // 10, 2000))) + (MAIN % " + ".join(["ov(uv.x, uv.y)"] * 500)) # fmt: skip
    if kind == "expression":
        return MAIN % " + ".join(["uv.x * 2"] * (times // 10))
    if kind == "calls":
        return "float id(float x) { return x; }\n" + MAIN % ("id(" * 2000 + "uv.x" + ")" * 2000)
    if kind == "switch":
        cases = "".join(f"case {i}: r = {i}; break;\n" for i in range(times // 10))
        return ("float4 main(float2 uv : TEXCOORD) : COLOR\n{ float r = 0; int k = (int)(uv.x * 8);\n"
                f"[branch] switch (k) {{\n{cases} }} return r; }}\n")  # fmt: skip
    body = "".join("    x = x * 1.0001 + uv.y;\n" for _ in range(times // 10))
    return f"float4 main(float2 uv : TEXCOORD) : COLOR\n{{\n    float x = uv.x;\n{body}    return x;\n}}\n"


def truncate(rng: random.Random, text: str, pool: list[str]) -> str:
    """A half-typed buffer: cut anywhere."""
    return text[: rng.randrange(len(text) + 1)] if text else text


def remove_returns(rng: random.Random, text: str, pool: list[str]) -> str:
    found = list(re.finditer(r"\breturn\b[^;]*;", text))
    if not found:
        return text
    m = rng.choice(found)
    return text[: m.start()] + rng.choice(["", "discard;", ";", "if (uv.x > 0.5) return 1;"]) + text[m.end() :]


def characters(rng: random.Random, text: str, pool: list[str]) -> str:
    """Odd characters anywhere: NUL, a lone CR, control characters, non-BMP, backslash-newline."""
    odd = rng.choice(["\0", "\r", "\r\n", "\x1b", "\u2028", "\ufeff", "\U0001f600", "\\\n", "\\", "\t", "\x7f",
                      "#", "##", "\"", "'", "/*", "*/", "é", "\u202e", "\ud800"])  # fmt: skip
    at = rng.randrange(len(text) + 1)
    return text[:at] + odd * rng.choice([1, 1, 3, 1000]) + text[at:]


def shazzam_tags(rng: random.Random, text: str, pool: list[str]) -> str:
    tag = rng.choice(["profile", "class", "namespace", "description", "target", "summary", "minValue",
                      "maxValue", "defaultValue", "type"])  # fmt: skip
    value = rng.choice(["ps_3_0", "ps_9_9", "", "<x>", "1e999", "#FF", "sc#1,2", "1," * 10000, "A" * 5000,
                        "Foo\0Bar", "nan", "-0", "</x>", "&amp;&#xFFFFFFFF;&#99999999999;"])  # fmt: skip
    line = f"/// <{tag}>{value}</{tag}>\n"
    lines = text.split("\n")
    at = rng.randrange(len(lines) + 1)
    return "\n".join(lines[:at] + [line] + lines[at:])


MUTATORS: list[Callable[[random.Random, str, list[str]], str]] = [
    delete_tokens, delete_tokens, duplicate_tokens, splice, splice, swap_tokens, giant_size, huge_literal,
    register_number, deep_nesting, macro_bomb, long_run, truncate, remove_returns, characters, shazzam_tags,
]  # fmt: skip


def encode(rng: random.Random, text: str) -> bytes:
    """UTF-8 mostly; sometimes a BOM, UTF-16, CR line ends, or invalid bytes."""
    k = rng.random()
    data = text.encode("utf-8", "surrogatepass")
    if k < 0.80:
        return data
    if k < 0.85:
        return b"\xef\xbb\xbf" + data
    if k < 0.88:
        return text.encode("utf-16", "surrogatepass")
    if k < 0.93:
        return data.replace(b"\n", rng.choice([b"\r", b"\r\n", b"\n\r"]))
    at = rng.randrange(len(data) + 1)
    return data[:at] + rng.choice([b"\xff", b"\xc3", b"\xed\xa0\x80", b"\x00", b"\xe2\x80"]) + data[at:]


# --------------------------------------------------------------------------- generation
def generated(rng: random.Random) -> Case:
    """A well-typed program from the accuracy tests' generators, for either profile."""
    kind = rng.choice(["expression", "statements", "functions"])
    seed = rng.randrange(1 << 30)
    make = {"expression": random_programs.expression_shader, "statements": random_programs.statement_shader,
            "functions": random_programs.function_shader}[kind]  # fmt: skip
    return Case(make(seed).encode(), "ps_3_0", f"generated:{kind}:{seed}", generated=True)


def mutated(rng: random.Random, pool: list[tuple[str, str]]) -> Case:
    name, text = rng.choice(pool)
    texts = [t for _, t in pool]
    names = []
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        mutator = rng.choice(MUTATORS)
        names.append(mutator.__name__)
        text = mutator(rng, text, texts)
        if len(text) > MAX_INPUT:
            text = text[:MAX_INPUT]
    return Case(encode(rng, text), rng.choice(PROFILES), f"mutated:{name}:{'+'.join(names)}")


def cases(seed: int, pool: list[tuple[str, str]] | None = None, generated_share: float = 0.25,
          bytecode_share: float = 0.1) -> Iterator[Case]:  # fmt: skip
    """An endless, reproducible stream of cases for one seed."""
    rng = random.Random(seed)
    pool = pool if pool is not None else corpus()
    while True:
        k = rng.random()
        if k < generated_share:
            yield generated(rng)
        elif k < generated_share + bytecode_share:
            yield mutated_bytecode(rng)
        else:
            yield mutated(rng, pool)


# --------------------------------------------------------------------------- bytecode
_CTAB_HEADER = """//
// Parameters:
//
{params}//
//
// Registers:
//
//   Name         Reg   Size
//   ------------ ----- ----
{regs}//

"""
LISTINGS = (
    _CTAB_HEADER.format(params="//   float Amount;\n//   sampler2D input;\n",
                        regs="//   Amount       c0       1\n//   input        s0       1\n") + """
    ps_2_0
    def c1, 1, 0.5, 0, 0
    dcl t0.xy
    dcl_2d s0
    texld r0, t0, s0
    mul r0.xyz, r0, c0.x
    mad r0.w, r0.w, c1.y, c1.y
    mov oC0, r0
""",
    _CTAB_HEADER.format(params="//   float4 Tint;\n//   float Count;\n//   sampler2D input;\n",
                        regs="//   Tint         c0       1\n//   Count        c1       1\n//   input        s0       1\n") + """
    ps_3_0
    def c2, 0, 1, 0.25, 0
    defi i0, 8, 0, 1, 0
    dcl_texcoord v0.xy
    dcl_2d s0
    mov r1, c2.x
    loop aL, i0
      texld r0, v0, s0
      add r1, r1, r0
    endloop
    mul r1, r1, c2.z
    if_lt c1.x, c2.y
      mul r1, r1, c0
    else
      add r1, r1, -c0
    endif
    mov oC0, r1
""",
    "    ps_3_0\n    defi i0, 4, 0, 1, 0\n    dcl vPos.xy\n    dcl vFace\n    rep i0\n    break_gt vPos.x, vPos.y\n"
    "    endrep\n    mov r0, vPos\n    texkill r0\n    mov oC0, vPos.xyxy\n    mov oDepth, vFace.x\n",
)  # fmt: skip


@functools.cache
def bytecode_corpus() -> tuple[bytes, ...]:
    """The listings, assembled (those our assembler takes: a listing it refuses is left out)."""
    from shazzam.compiler.front.d3dbc.assemble import AssemblyError, assemble

    out = []
    for listing in LISTINGS:
        try:
            out.append(assemble(listing))
        except AssemblyError:
            continue
    return tuple(out)


_BOUNDARY = (0, 1, 0xFFFFFFFF, 0x7FFFFFFF, 0x80000000, 0x0000FFFF, 0xFFFE0000, 0x7FFEFFFE, 0xFFFF0300,
             0xFFFF0200, 0xFFFF0FFF, 0x00001F1F, 0x7F800000, 0xFF800000, 0x7FC00000)  # fmt: skip


def _words(data: bytes) -> list[int]:
    return list(struct.unpack(f"<{len(data) // 4}I", data[: len(data) // 4 * 4]))


def _flip(rng: random.Random, t: list[int], seeds: tuple[bytes, ...]) -> list[int]:
    i = rng.randrange(len(t))
    t[i] ^= 1 << rng.randrange(32)
    return t


def _boundary(rng: random.Random, t: list[int], seeds: tuple[bytes, ...]) -> list[int]:
    t[rng.randrange(len(t))] = rng.choice(_BOUNDARY) if rng.random() < 0.8 else rng.getrandbits(32)
    return t


def _length_field(rng: random.Random, t: list[int], seeds: tuple[bytes, ...]) -> list[int]:
    """A comment's or an instruction's length (bits 16..30 / 24..27) made huge or wrong."""
    i = rng.randrange(len(t))
    if t[i] & 0xFFFF == 0xFFFE:
        t[i] = 0xFFFE | (rng.choice([0, 1, 0x7FFF, rng.randrange(0x8000)]) << 16)
    else:
        t[i] = (t[i] & ~(0xF << 24)) | (rng.randrange(16) << 24)
    return t


def _delete(rng: random.Random, t: list[int], seeds: tuple[bytes, ...]) -> list[int]:
    i = rng.randrange(len(t))
    return t[:i] + t[i + rng.choice([1, 1, 2, 4]) :]


def _duplicate(rng: random.Random, t: list[int], seeds: tuple[bytes, ...]) -> list[int]:
    i = rng.randrange(len(t))
    j = min(len(t), i + rng.choice([1, 2, 4, 8]))
    return t[:j] + t[i:j] * rng.choice([1, 2, 1000]) + t[j:]


def _splice(rng: random.Random, t: list[int], seeds: tuple[bytes, ...]) -> list[int]:
    other = _words(rng.choice(seeds))
    return t[: rng.randrange(len(t) + 1)] + other[rng.randrange(len(other)) :]


BYTECODE_MUTATORS = [_flip, _flip, _boundary, _boundary, _length_field, _delete, _duplicate, _splice]


def mutated_bytecode(rng: random.Random) -> Case:
    seeds = bytecode_corpus()
    k = rng.randrange(len(seeds))
    tokens = _words(seeds[k])
    names = []
    for _ in range(rng.choice([1, 1, 2, 3])):
        mutator = rng.choice(BYTECODE_MUTATORS)
        names.append(mutator.__name__.lstrip("_"))
        tokens = mutator(rng, tokens, seeds) or [0]
    data = struct.pack(f"<{len(tokens)}I", *tokens)
    if rng.random() < 0.1:  # not a whole number of tokens
        data = data[: rng.randrange(len(data) + 1)]
    return Case(data, "ps_3_0", f"bytecode:{k}:{'+'.join(names)}", suffix=".ps")
