"""Megabyte-sized shaders of the shapes that make a compiler stage superlinear: long token runs,
long statement lists, many functions and calls, many globals, long macro expansions, deep
nesting, long comments and lines. Each `shape(n)` gives a shader whose size grows linearly with
`n`; `sized(shape, bytes)` picks the `n` that makes it about that big. Used by bench/large_bench.py
(time per stage against size) and by tests/robustness (the stages stay linear in their work)."""

from __future__ import annotations

from collections.abc import Callable

MAIN_HEAD = "float4 main(float2 uv : TEXCOORD) : COLOR\n{\n"


def sum_chain(n: int) -> str:
    """One expression of n operands: `return uv.x + 1 + 1 + ...;` on lines of 20."""
    terms = "".join(" + 1" + ("\n" if i % 20 == 19 else "") for i in range(n))
    return MAIN_HEAD + f"    return uv.x{terms};\n}}\n"


def statements(n: int) -> str:
    """n assignments in one block."""
    body = "".join(f"    x = x * 0.5 + {i % 7};\n" for i in range(n))
    return MAIN_HEAD + "    float x = uv.x;\n" + body + "    return x;\n}\n"


def declarations(n: int) -> str:
    """n local variables, each read by the next."""
    body = "".join(f"    float v{i + 1} = v{i} * 0.5;\n" for i in range(n))
    return MAIN_HEAD + "    float v0 = uv.x;\n" + body + f"    return v{n};\n}}\n"


def functions(n: int) -> str:
    """n functions, each calling the one before (call resolution and the call graph)."""
    fns = "float f0(float x) { return x; }\n" + "".join(
        f"float f{i}(float x) {{ return f{i - 1}(x) * 0.5; }}\n" for i in range(1, n)
    )
    return fns + MAIN_HEAD + f"    return f{n - 1}(uv.x);\n}}\n"


def overloads(n: int) -> str:
    """n overloads of one name, told apart by a struct type each, and n calls of them."""
    structs = "".join(f"struct S{i} {{ float v; }};\n" for i in range(n))
    fns = "".join(f"float f(S{i} s) {{ return s.v; }}\n" for i in range(n))
    calls = "".join(f"    {{ S{i} s; s.v = {i % 3}; x += f(s); }}\n" for i in range(n))
    return structs + fns + MAIN_HEAD + "    float x = uv.x;\n" + calls + "    return x;\n}\n"


def globals_(n: int) -> str:
    """n static globals (never read but the last)."""
    decls = "".join(f"static const float g{i} = {i}.5;\n" for i in range(n))
    return decls + MAIN_HEAD + f"    return uv.x * g{n - 1};\n}}\n"


def macro_body(n: int) -> str:
    """One macro of n tokens, used once."""
    body = " ".join("1 +" for _ in range(n))
    return f"#define LONG {body} 0\n" + MAIN_HEAD + "    return uv.x + LONG;\n}\n"


def macro_uses(n: int) -> str:
    """A short function-like macro used n times."""
    uses = "".join(f"    x = M(x, {i % 5});\n" for i in range(n))
    return "#define M(a, b) ((a) * 0.5 + (b))\n" + MAIN_HEAD + "    float x = uv.x;\n" + uses + "    return x;\n}\n"


def macro_many(n: int) -> str:
    """n object-like macros, each defined from the one before."""
    defs = "#define D0 1\n" + "".join(f"#define D{i} D{i - 1}\n" for i in range(1, min(n, 200))) + "".join(
        f"#define E{i} {i}\n" for i in range(n)
    )
    return defs + MAIN_HEAD + f"    return uv.x + D{min(n, 200) - 1} + E{n - 1};\n}}\n"


def conditionals(n: int) -> str:
    """n `#if`/`#else`/`#endif` groups, alternately taken and skipped."""
    groups = "".join(f"#if {i % 2}\nstatic const float c{i} = 1;\n#else\nstatic const float c{i} = 2;\n#endif\n" for i in range(n))
    return groups + MAIN_HEAD + "    return uv.x;\n}\n"


def nested_blocks(n: int) -> str:
    """Blocks nested n deep (past the parser's nesting limit: refused, located)."""
    return MAIN_HEAD + "    float x = uv.x;\n" + "{" * n + "x += 1;" + "}" * n + "\n    return x;\n}\n"


def nested_parens(n: int) -> str:
    """Parentheses nested n deep (past the parser's nesting limit: refused, located)."""
    return MAIN_HEAD + "    return " + "(" * n + "uv.x" + ")" * n + ";\n}\n"


def comment(n: int) -> str:
    """A block comment of n lines, then a line comment of n characters."""
    return "/*\n" + "a comment line\n" * n + "*/\n// " + "x" * n + "\n" + MAIN_HEAD + "    return uv.x;\n}\n"


def long_line(n: int) -> str:
    """The statements of `statements(n)` on one line."""
    body = "".join(f" x = x * 0.5 + {i % 7};" for i in range(n))
    return MAIN_HEAD + "    float x = uv.x;" + body + "\n    return x;\n}\n"


def initializer(n: int) -> str:
    """A static array with an initialiser of n values (n at most 65536: X3059 past it)."""
    n = min(n, 65536)
    values = ", ".join(f"{i % 10}.5" for i in range(n))
    return f"static const float table[{n}] = {{ {values} }};\n" + MAIN_HEAD + "    return uv.x * table[3];\n}\n"


def switch_cases(n: int) -> str:
    """A switch of n cases (ps_3_0)."""
    cases = "".join(f"        case {i}: x += {i % 9}; break;\n" for i in range(n))
    return (MAIN_HEAD + "    float x = 0;\n    int k = (int)(uv.x * 8);\n    switch (k)\n    {\n" + cases
            + "        default: x = 1; break;\n    }\n    return x;\n}\n")  # fmt: skip


def ifs(n: int) -> str:
    """n if statements in a row."""
    body = "".join(f"    if (x > {i % 10}.5) x -= 0.25; else x += 0.5;\n" for i in range(n))
    return MAIN_HEAD + "    float x = uv.x;\n" + body + "    return x;\n}\n"


def while_loops(n: int) -> str:
    """n counters declared first, then n while loops, each bounded by its own (the loop-bound search
    looks back past every loop before it for the counter's start)."""
    decls = "".join(f"    float k{i} = 0;\n" for i in range(n))
    loops = "".join(f"    while (k{i} < 2) {{ x += uv.y; k{i} += 1; }}\n" for i in range(n))
    return MAIN_HEAD + "    float x = uv.x;\n" + decls + loops + "    return x;\n}\n"


def declared_ifs(n: int) -> str:
    """n locals, then n if/else statements, each reading one (an if that copies every variable's
    state for its else side costs n**2)."""
    decls = "".join(f"    float v{i} = uv.x * {i}.5;\n" for i in range(n))
    ifs = "".join(f"    if (x > {i % 10}.5) x -= v{i}; else x += 0.5;\n" for i in range(n))
    return MAIN_HEAD + "    float x = uv.x;\n" + decls + ifs + "    return x;\n}\n"


def declared_switches(n: int) -> str:
    """n locals, then n switches of two cases, each reading one (ps_3_0)."""
    decls = "".join(f"    float v{i} = uv.x * {i}.5;\n" for i in range(n))
    cases = "".join(f"    switch (k) {{ case 0: x -= v{i}; break; default: x += 0.5; break; }}\n" for i in range(n))
    return MAIN_HEAD + "    float x = uv.x;\n    int k = (int)(uv.y * 4);\n" + decls + cases + "    return x;\n}\n"


def long_loops(n: int) -> str:
    """n while loops of 4000 trips each (the loop-bound search must not take a step per trip)."""
    decls = "".join(f"    float k{i} = 0;\n" for i in range(n))
    loops = "".join(f"    while (k{i} < 4000) {{ x += uv.y; k{i} += 1; }}\n" for i in range(n))
    return MAIN_HEAD + "    float x = uv.x;\n" + decls + loops + "    return x;\n}\n"


SHAPES: dict[str, Callable[[int], str]] = {
    "sum_chain": sum_chain,
    "statements": statements,
    "declarations": declarations,
    "functions": functions,
    "overloads": overloads,
    "globals": globals_,
    "macro_body": macro_body,
    "macro_uses": macro_uses,
    "macro_many": macro_many,
    "conditionals": conditionals,
    "nested_blocks": nested_blocks,
    "nested_parens": nested_parens,
    "comment": comment,
    "long_line": long_line,
    "initializer": initializer,
    "switch_cases": switch_cases,
    "ifs": ifs,
    "while_loops": while_loops,
    "declared_ifs": declared_ifs,
    "declared_switches": declared_switches,
    "long_loops": long_loops,
}


def sized(shape: Callable[[int], str], size: int) -> str:
    """`shape(n)` with n chosen so that the text is about `size` characters."""
    per = max(1, len(shape(1000)) - len(shape(0 if shape is not functions else 1))) / 1000
    return shape(max(1, int(size / per)))
