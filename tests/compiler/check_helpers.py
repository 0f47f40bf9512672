"""Helpers for the checker's tests: a shader around a body of main, the located diagnostics, and
the initialiser of one of main's locals."""

from __future__ import annotations

from shazzam.compiler import ir
from shazzam.compiler.driver import Compilation, compile_hlsl


def shader(body: str, pre: str = "", profile: str = "ps_2_0") -> Compilation:
    """`body` inside main; main's first body line is line 3 + the number of lines in `pre`."""
    return compile_hlsl(f"{pre}\nfloat4 main(float2 uv : TEXCOORD) : COLOR\n{{\n{body}\n}}\n", profile=profile)


def located(c: Compilation) -> list[tuple[int, int, str, str]]:
    """(line, column, code, message) of every diagnostic that has a place."""
    return [(d.span.line, d.span.column, d.code, d.message) for d in c.diagnostics if d.span is not None]


def init_of(c: Compilation, name: str) -> ir.Expr:
    """The initialiser of main's top-level local `name`; the compile must have succeeded."""
    assert c.ok, [d.format() for d in c.diagnostics]
    for s in c.module.entry.body.body:
        if isinstance(s, ir.Declare) and s.var.name == name:
            return s.init
    raise AssertionError(name)
