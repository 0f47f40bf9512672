"""The words of the language, for tools such as the editor's auto-completion.

The editor never parses HLSL itself: it asks this module for the keywords, type names and
intrinsic functions (with readable signatures, built from the checker's own intrinsic table), and
for the identifiers a file declares (through the real lexer, so comments and strings never count).
"""

from __future__ import annotations

from functools import cache

from .diagnostics import Diagnostics
from .front.intrinsics import INTRINSICS, Intrinsic
from .front.lexer import tokenize
from .front.tokens import TokenKind
from .front.typenames import BUILTIN_TYPES
from .source import SourceFile

_KEYWORDS = (
    "break", "case", "column_major", "compile", "const", "continue", "default", "discard", "do",
    "else", "extern", "false", "for", "if", "in", "inline", "inout", "linear", "nointerpolation",
    "out", "pass", "register", "return", "row_major", "sampler_state", "shared", "static", "struct",
    "switch", "technique", "true", "typedef", "uniform", "volatile", "while",
)

# The semantics a WPF pixel shader meets: its inputs and its output.
_SEMANTICS = ("COLOR", "COLOR0", "TEXCOORD", "TEXCOORD0", "TEXCOORD1", "VPOS", "SV_Target", "SV_Position")

# How the intrinsic table's parameter patterns read in a signature tip.
_PATTERN_NAMES = {
    "T": "T", "V": "vector", "M": "matrix", "Q": "matrix", "S": "scalar",
    "f": "float", "f2": "float2", "f3": "float3", "f4": "float4", "i4": "int4",
    "s1": "sampler1D", "s2": "sampler2D", "s3": "sampler3D", "sC": "samplerCUBE",
    "b": "bool", "bT": "bool T", "iT": "int T", "tM": "matrix", "void": "void", "mul": "T",
    "A": "T", "B": "T",
}
_PARAM_NAMES = "xyzw"


def keywords() -> tuple[str, ...]:
    """Reserved words that are neither types nor functions, sorted."""
    return tuple(sorted(_KEYWORDS))


def semantics() -> tuple[str, ...]:
    return _SEMANTICS


@cache
def type_names() -> tuple[str, ...]:
    """Every built-in type name (float, float4, float4x4, sampler2D, ...), sorted."""
    return tuple(sorted(BUILTIN_TYPES))


def _signature(intr: Intrinsic) -> str:
    params = []
    for i, pattern in enumerate(intr.params):
        kind = _PATTERN_NAMES.get(pattern, pattern)
        prefix = "out " if i in intr.out_args else ""
        params.append(f"{prefix}{kind} {_PARAM_NAMES[i] if i < len(_PARAM_NAMES) else f'a{i}'}")
    result = _PATTERN_NAMES.get(intr.result, intr.result)
    note = "  (ps_3_0)" if intr.min_profile >= 3 else ""
    return f"{result} {intr.name}({', '.join(params)}){note}"


@cache
def intrinsics() -> dict[str, tuple[str, ...]]:
    """Intrinsic function name -> its signatures as text, e.g. 'float4 tex2D(sampler2D x, float2 y)'."""
    return {name: tuple(_signature(i) for i in overloads) for name, overloads in sorted(INTRINSICS.items())}


def identifiers(text: str) -> tuple[str, ...]:
    """Names the text itself uses (variables, functions, structs), sorted, without the language's
    own words. Lexer errors are ignored: a half-typed file still gives its names."""
    reserved = set(_KEYWORDS) | set(BUILTIN_TYPES) | set(INTRINSICS)
    tokens = tokenize(SourceFile("completion.fx", text), Diagnostics())
    return tuple(sorted({t.text for t in tokens if t.kind is TokenKind.IDENT and t.text not in reserved}))
