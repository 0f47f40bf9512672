"""Written types (ast.TypeName plus array dimensions) to `compiler.types` values."""

from __future__ import annotations

from collections.abc import Callable

from ..source import Span
from ..types import (
    SCALARS,
    VOID,
    ArrayType,
    SamplerDim,
    SamplerType,
    ScalarKind,
    ScalarType,
    StructType,
    TextureType,
    Type,
    matrix_type,
    vector_type,
)
from . import ast
from .convert import ERROR
from .scope import Ctx

_SCALAR_NAMES = {
    "bool": ScalarKind.BOOL, "int": ScalarKind.INT, "uint": ScalarKind.UINT, "dword": ScalarKind.UINT,
    "half": ScalarKind.HALF, "float": ScalarKind.FLOAT, "double": ScalarKind.DOUBLE,
    # shader model 4 minimum-precision names: plain float/int on these profiles
    "min16float": ScalarKind.FLOAT, "min10float": ScalarKind.FLOAT, "min16int": ScalarKind.INT,
    "min12int": ScalarKind.INT, "min16uint": ScalarKind.UINT,
}


def _builtin_names() -> dict[str, Type]:
    # the shared values of `compiler.types`, not a new one per word: a declared `float` is then the
    # very object a literal's type is, and the checker's identity tests hold for it
    names: dict[str, Type] = {"void": VOID, "vector": vector_type(ScalarKind.FLOAT, 4),
                              "matrix": matrix_type(ScalarKind.FLOAT, 4, 4)}
    for word, kind in _SCALAR_NAMES.items():
        names[word] = SCALARS[kind]
        for n in range(1, 5):
            names[f"{word}{n}"] = vector_type(kind, n)
            for m in range(1, 5):
                names[f"{word}{n}x{m}"] = matrix_type(kind, n, m)
    for word in ("sampler", "SamplerState", "sampler_state"):
        names[word] = SamplerType(SamplerDim.GENERIC)
    for word, dim in (("sampler1D", SamplerDim.D1), ("sampler2D", SamplerDim.D2),
                      ("sampler3D", SamplerDim.D3), ("samplerCUBE", SamplerDim.CUBE)):
        names[word] = SamplerType(dim)
    for word in ("texture", "Texture", "texture1D", "texture2D", "texture3D", "textureCUBE", "Texture1D",
                 "Texture2D", "Texture3D", "TextureCube"):
        names[word] = TextureType()
    return names


BUILTIN_TYPES: dict[str, Type] = _builtin_names()

ConstInt = Callable[[Ctx, ast.Expr], int | None]


def resolve(ctx: Ctx, tn: ast.TypeName, const_int: ConstInt) -> Type:
    """The type a TypeName denotes; reports X3000-style errors and returns ERROR for unknown ones."""
    if tn.args and tn.name in ("vector", "matrix"):
        return _template(ctx, tn, const_int)
    t = ctx.types.get(tn.name) or BUILTIN_TYPES.get(tn.name)
    if t is None:
        ctx.diags.error("X3000", f"unrecognized identifier '{tn.name}'", tn.span)
        return ERROR
    return t


def _template(ctx: Ctx, tn: ast.TypeName, const_int: ConstInt) -> Type:
    want = 2 if tn.name == "vector" else 3
    elem = tn.args[0] if tn.args else None
    if len(tn.args) != want or not isinstance(elem, ast.TypeName):
        ctx.diags.error("X3000", f"'{tn.name}' needs {want} template arguments", tn.span)
        return ERROR
    base = resolve(ctx, elem, const_int)
    if not isinstance(base, ScalarType):
        if base is not ERROR:
            ctx.diags.error("X3000", f"'{tn.name}' element type must be a scalar, not '{base}'", elem.span)
        return ERROR
    sizes = []
    for a in tn.args[1:]:
        n = const_int(ctx, a) if isinstance(a, ast.Expr) else None
        if n is None or not 1 <= n <= 4:
            span = a.span if isinstance(a, ast.Expr | ast.TypeName) else tn.span
            if tn.name == "vector":
                ctx.diags.error("X3052", "vector dimension must be between 1 and 4", span)
            else:
                ctx.diags.error("X3053", "matrix dimensions must be between 1 and 4", span)
            return ERROR
        sizes.append(n)
    if tn.name == "vector":
        return vector_type(base.kind, sizes[0])
    return matrix_type(base.kind, sizes[0], sizes[1])


MAX_ARRAY_LENGTH = 65536  # fxc's X3059: "array dimension must be between 1 and 65536"


def with_dims(ctx: Ctx, t: Type, dims: list[ast.Expr | None], const_int: ConstInt,
              unsized: int | None = None, where: Span | None = None) -> Type:
    """`t` wrapped in array types for `x[2][3]` (outermost first); `x[]` takes `unsized`.

    Every dimension is fxc's 1..65536 (X3059), and so is the whole array's count of elements
    (`a[65536][65536]` would be four billion: no register file holds a fraction of that), checked
    here, in constant time, before anything walks the elements. `where` locates a dimension that
    has no expression (`x[]`)."""
    for d in reversed(dims):
        if t is ERROR:
            return t
        span = d.span if d is not None else where
        if d is None:
            if unsized is None:
                ctx.diags.error("X3074", "array dimensions must be given unless an initializer sizes them", where)
                return ERROR
            n: int | None = unsized
        else:
            n = const_int(ctx, d)
            if n is None:
                ctx.diags.error("X3058", "array dimensions must be literal scalar expressions", d.span)
                return ERROR
        if not 1 <= n <= MAX_ARRAY_LENGTH:
            ctx.diags.error("X3059", f"array dimension must be between 1 and {MAX_ARRAY_LENGTH}"
                            + (f" (this one is {n})" if n >= 1 else ""), span)
            return ERROR
        total = n * element_count(t)
        if total > MAX_ARRAY_LENGTH:
            ctx.diags.error("X3059", f"array dimension must be between 1 and {MAX_ARRAY_LENGTH}: with its "
                            f"elements' own arrays this one holds {total} values, more than {MAX_ARRAY_LENGTH}", span)
            return ERROR
        t = ArrayType(t, n)
    return t


def element_count(t: Type) -> int:
    """How many scalars, vectors or matrices a value of type `t` holds, through arrays and structs."""
    if isinstance(t, ArrayType):
        return t.length * element_count(t.element)
    if isinstance(t, StructType):
        return sum(element_count(f.type) for f in t.fields)
    return 1
