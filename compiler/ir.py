"""The typed IR: what the type checker produces and what every back end walks.

Everything here is already checked and explicit:
- every expression has its final `type`;
- implicit conversions are `Convert` nodes (scalar splat, truncation, kind change, reshape);
- operands of a `Binary` have the same shape; comparison and logical results are bool-shaped;
- compound assignment `a += b` is `Assign(a, Binary('+', a, b))`, `i++` is
  `Assign(i, i + 1, yields_old=True)`;
- calls to user functions and intrinsics have their arguments converted to the parameter types
  of the chosen overload;
- variables are objects (`Variable`), referred to by identity: back ends may rename freely.

Back ends must not need the AST or the source text; spans are only for their diagnostics.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

from .source import Span
from .types import Type


# --------------------------------------------------------------------------- variables
class VarKind(enum.Enum):
    UNIFORM = "uniform"  # a global the application sets: constant register or sampler
    STATIC_GLOBAL = "static global"  # `static` global: private to the shader, writable
    CONST_GLOBAL = "const global"  # `static const` / `const` global with an initializer
    LOCAL = "local"
    STATIC_LOCAL = "static local"  # keeps its value across calls within one pixel
    PARAM = "param"


class Direction(enum.Enum):
    IN = "in"
    OUT = "out"
    INOUT = "inout"


@dataclass(frozen=True, slots=True)
class Register:
    """A D3D register binding: kind 'c' (float4 constants), 'i' (int4), 'b' (bool), 's' (sampler)."""

    kind: str
    index: int

    def __str__(self) -> str:
        return f"{self.kind}{self.index}"


@dataclass(eq=False, slots=True)
class Variable:
    """One declared variable. Identity matters; two locals may share a name in nested scopes."""

    name: str
    type: Type
    kind: VarKind
    span: Span | None = None
    direction: Direction = Direction.IN  # for PARAM only
    semantic: str | None = None  # upper-cased, e.g. "TEXCOORD0", "COLOR", "VPOS"
    register: Register | None = None  # UNIFORM only: the final register (explicit or assigned)
    register_explicit: bool = False  # written as `: register(c0)` in the source
    initializer: Expr | None = None  # globals: the checked initializer (consteval folds it)
    is_const: bool = False  # `const`: read-only

    def __repr__(self) -> str:
        return f"<{self.kind.value} {self.type} {self.name}>"


# --------------------------------------------------------------------------- expressions
@dataclass(eq=False, slots=True)
class Expr:
    type: Type
    span: Span | None


@dataclass(eq=False, slots=True)
class Const(Expr):
    """A literal or folded constant: components in row-major order, as Python bool/int/float."""

    value: tuple[bool | int | float, ...]


@dataclass(eq=False, slots=True)
class VarRef(Expr):
    var: Variable


@dataclass(eq=False, slots=True)
class Swizzle(Expr):
    """Vector (or scalar) components, e.g. `.zyx` is (2, 1, 0). The type is scalar for one component."""

    base: Expr
    components: tuple[int, ...]


@dataclass(eq=False, slots=True)
class MatrixElements(Expr):
    """Matrix element selection, `m._m01_m10` or `m._12_21`: zero-based (row, col) pairs."""

    base: Expr
    elements: tuple[tuple[int, int], ...]


@dataclass(eq=False, slots=True)
class Index(Expr):
    """`a[i]`: array element, vector component or matrix row (a vector of `cols` components)."""

    base: Expr
    index: Expr  # int or uint scalar


@dataclass(eq=False, slots=True)
class Member(Expr):
    base: Expr
    field: str


@dataclass(eq=False, slots=True)
class Unary(Expr):
    op: str  # '-', '+', '!', '~'
    operand: Expr


@dataclass(eq=False, slots=True)
class Binary(Expr):
    """Component-wise. Both operands have the same shape; for arithmetic also the same type.

    ops: + - * / % (float % truncates toward zero as fmod does), < > <= >= == != (bool-shaped
    result), && || (both sides always evaluated, component-wise on bool operands),
    & | ^ << >> (integers).
    """

    op: str
    left: Expr
    right: Expr


@dataclass(eq=False, slots=True)
class Select(Expr):
    """`c ? a : b`. HLSL evaluates all three; a vector condition selects per component."""

    condition: Expr
    if_true: Expr
    if_false: Expr


class ConvertMode(enum.Enum):
    KIND = "kind"  # same shape, other component kind (float -> int truncates toward zero)
    SPLAT = "splat"  # scalar (or 1-component vector) to every component of a vector/matrix
    TRUNCATE = "truncate"  # keep the leading components: float4 -> float2, float4x4 -> float3x3
    RESHAPE = "reshape"  # same component count, other shape: float4 <-> float2x2, float1 <-> float


@dataclass(eq=False, slots=True)
class Convert(Expr):
    """An implicit or explicit conversion. Component kind and shape may both change."""

    operand: Expr
    mode: ConvertMode
    explicit: bool = False


@dataclass(eq=False, slots=True)
class Construct(Expr):
    """`float4(rgb, a)`, initializer lists `{...}` and struct/array initialisation.

    Numeric types: `args` are numeric values (already of the target's component kind) whose
    components, taken in row-major order, fill the result in row-major order.
    Arrays: one argument per element; structs: one per field; each of that element's type.
    """

    args: list[Expr]


@dataclass(eq=False, slots=True)
class Call(Expr):
    """A call to a user function. OUT/INOUT arguments are l-values (copy-in/copy-out)."""

    function: Function
    args: list[Expr]


@dataclass(eq=False, slots=True)
class IntrinsicCall(Expr):
    """A call to an HLSL intrinsic; `name` is HLSL's (e.g. 'mul', 'tex2D', 'sincos').

    `arg_types` is the chosen overload's parameter types; args are converted to them already.
    `out_args` lists the argument positions that are written (sincos, modf, frexp).
    """

    name: str
    args: list[Expr]
    out_args: tuple[int, ...] = ()


@dataclass(eq=False, slots=True)
class Assign(Expr):
    """`target = value` as an expression: its value is the new value (or the old one for `i++`)."""

    target: Expr  # an l-value: VarRef, Swizzle (no repeats), MatrixElements, Index, Member
    value: Expr  # already of target.type
    yields_old: bool = False


@dataclass(eq=False, slots=True)
class Sequence(Expr):
    """The comma operator: evaluate all, value of the last."""

    exprs: list[Expr]


# --------------------------------------------------------------------------- statements
@dataclass(eq=False, slots=True)
class Stmt:
    span: Span | None


@dataclass(eq=False, slots=True)
class Block(Stmt):
    body: list[Stmt]


@dataclass(eq=False, slots=True)
class Declare(Stmt):
    var: Variable
    init: Expr | None


@dataclass(eq=False, slots=True)
class ExprStmt(Stmt):
    expr: Expr


@dataclass(eq=False, slots=True)
class If(Stmt):
    condition: Expr  # bool scalar
    then: Stmt
    otherwise: Stmt | None
    attributes: tuple[str, ...] = ()  # 'branch', 'flatten'


@dataclass(eq=False, slots=True)
class For(Stmt):
    init: list[Stmt]
    condition: Expr | None
    step: list[Expr]
    body: Stmt
    attributes: tuple[str, ...] = ()  # 'unroll', 'loop', 'fastopt'
    unroll_count: int | None = None  # `[unroll(n)]`


@dataclass(eq=False, slots=True)
class While(Stmt):
    condition: Expr
    body: Stmt
    attributes: tuple[str, ...] = ()


@dataclass(eq=False, slots=True)
class DoWhile(Stmt):
    body: Stmt
    condition: Expr
    attributes: tuple[str, ...] = ()


@dataclass(eq=False, slots=True)
class SwitchCase:
    labels: list[int | None]  # None is `default`
    body: list[Stmt]  # falls through into the next case unless it breaks
    span: Span | None = None


@dataclass(eq=False, slots=True)
class Switch(Stmt):
    selector: Expr  # int scalar
    cases: list[SwitchCase]
    attributes: tuple[str, ...] = ()


@dataclass(eq=False, slots=True)
class Break(Stmt):
    pass


@dataclass(eq=False, slots=True)
class Continue(Stmt):
    pass


@dataclass(eq=False, slots=True)
class Return(Stmt):
    value: Expr | None  # already of the function's return type


@dataclass(eq=False, slots=True)
class Discard(Stmt):
    pass


# --------------------------------------------------------------------------- module
@dataclass(eq=False, slots=True)
class Function:
    name: str
    params: list[Variable]  # kind PARAM, with direction and semantic
    return_type: Type
    return_semantic: str | None
    body: Block | None  # None only for a forward declaration never defined (an error)
    span: Span | None = None
    is_inline: bool = False

    def __repr__(self) -> str:
        return f"<function {self.return_type} {self.name}({', '.join(str(p.type) for p in self.params)})>"


@dataclass(eq=False, slots=True)
class Module:
    """One checked shader: its globals in declaration order, functions in definition order
    (callees before callers, as HLSL requires declaration before use), and the entry point."""

    globals: list[Variable] = field(default_factory=list)
    functions: list[Function] = field(default_factory=list)
    entry: Function | None = None
    profile: str = "ps_2_0"
    # the entry point's `uniform` parameters: uniform globals (also in `globals`) no property sets
    uniform_parameters: list[Variable] = field(default_factory=list)

    @property
    def uniforms(self) -> list[Variable]:
        return [v for v in self.globals if v.kind is VarKind.UNIFORM]
