"""The syntax tree the parser builds: untyped, close to the source, every node with its span.

The type checker (compiler.front.check) turns it into the typed IR (compiler.ir); nothing else
reads it. Names are resolved by the checker, not the parser, except that the parser must know
which identifiers name types (built-ins, structs, typedefs) to tell casts from parenthesised
expressions and constructors from calls, as C parsers do.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..source import Span


# --------------------------------------------------------------------------- types
@dataclass(eq=False, slots=True)
class TypeName:
    """A written type: `float4`, `vector<float, 3>`, `matrix<half,2,2>`, `MyStruct`, `sampler2D`.

    `args` holds template arguments: TypeName for the element type, Expr for sizes.
    """

    name: str
    span: Span
    args: list[TypeName | Expr] = field(default_factory=list)


# --------------------------------------------------------------------------- expressions
@dataclass(eq=False, slots=True)
class Expr:
    span: Span


@dataclass(eq=False, slots=True)
class IntLiteral(Expr):
    value: int
    suffix: str  # '', 'u', 'l', ...


@dataclass(eq=False, slots=True)
class FloatLiteral(Expr):
    value: float
    suffix: str  # '', 'f', 'h', 'l'


@dataclass(eq=False, slots=True)
class BoolLiteral(Expr):
    value: bool


@dataclass(eq=False, slots=True)
class Name(Expr):
    name: str


@dataclass(eq=False, slots=True)
class Unary(Expr):
    op: str  # '-', '+', '!', '~', '++', '--'
    operand: Expr
    postfix: bool = False  # `i++` rather than `++i`


@dataclass(eq=False, slots=True)
class Binary(Expr):
    op: str  # '+', '-', '*', '/', '%', '<', '>', '<=', '>=', '==', '!=', '&&', '||', '&', '|', '^', '<<', '>>'
    left: Expr
    right: Expr


@dataclass(eq=False, slots=True)
class Assign(Expr):
    op: str  # '=', '+=', '-=', '*=', '/=', '%=', '&=', '|=', '^=', '<<=', '>>='
    target: Expr
    value: Expr


@dataclass(eq=False, slots=True)
class Conditional(Expr):
    condition: Expr
    if_true: Expr
    if_false: Expr


@dataclass(eq=False, slots=True)
class Comma(Expr):
    exprs: list[Expr]


@dataclass(eq=False, slots=True)
class Call(Expr):
    """`f(a, b)`: a user function or an intrinsic; the checker resolves which."""

    callee: str
    callee_span: Span
    args: list[Expr]


@dataclass(eq=False, slots=True)
class Construct(Expr):
    """`float4(a, b)` or `MyStruct(...)` (the latter is an error HLSL reports)."""

    type: TypeName
    args: list[Expr]


@dataclass(eq=False, slots=True)
class Cast(Expr):
    """`(float3)x`, `(MyStruct)0`."""

    type: TypeName
    array_dims: list[Expr]  # `(float[2])x` is rare but parses
    operand: Expr


@dataclass(eq=False, slots=True)
class Member(Expr):
    """`a.b`: struct field or swizzle (`.xyz`, `.rgba`, `._m00_m11`, `._11_22`)."""

    base: Expr
    name: str
    name_span: Span


@dataclass(eq=False, slots=True)
class MethodCall(Expr):
    """`tex.Sample(s, uv)`: a texture object's method (fxc maps Sample onto tex2D in ps_2_0/ps_3_0)."""

    base: Expr
    name: str
    name_span: Span
    args: list[Expr]


@dataclass(eq=False, slots=True)
class Index(Expr):
    base: Expr
    index: Expr


@dataclass(eq=False, slots=True)
class InitList(Expr):
    """`{ a, b, { c, d } }`: only as an initializer; the checker flattens it against the type."""

    items: list[Expr]


@dataclass(eq=False, slots=True)
class StateBlock(Expr):
    """`sampler_state { Texture = <tex>; AddressU = Clamp; }`: kept as name/value text pairs."""

    entries: list[tuple[str, str, Span]]


# --------------------------------------------------------------------------- declarations
@dataclass(eq=False, slots=True)
class Attribute:
    """`[unroll]`, `[unroll(4)]`, `[loop]`, `[branch]`, `[flatten]`, `[fastopt]`..."""

    name: str
    args: list[Expr]
    span: Span


@dataclass(eq=False, slots=True)
class RegisterBinding:
    """`: register(c0)`, `: register(ps_2_0, s1)`; the text is validated by the checker."""

    profile: str | None
    register: str  # e.g. 'c0', 's1', 'b3'
    span: Span


@dataclass(eq=False, slots=True)
class Declarator:
    """One name in a declaration: `float a[3] : register(c0) <string x = "";> = {1, 2, 3}`."""

    name: str
    name_span: Span
    array_dims: list[Expr | None]  # None: `a[]` (size from the initializer)
    semantic: str | None
    semantic_span: Span | None
    register: RegisterBinding | None
    initializer: Expr | None  # may be InitList or StateBlock
    span: Span  # the whole declarator


@dataclass(eq=False, slots=True)
class VarDecl:
    """A declaration statement or global: qualifiers, one type, several declarators."""

    qualifiers: list[str]  # 'static', 'const', 'uniform', 'extern', 'volatile', 'shared', 'row_major', 'column_major', 'precise', 'nointerpolation', 'linear', 'centroid', 'noperspective'
    type: TypeName
    declarators: list[Declarator]
    span: Span


@dataclass(eq=False, slots=True)
class StructField:
    qualifiers: list[str]
    type: TypeName
    name: str
    array_dims: list[Expr | None]
    semantic: str | None
    span: Span


@dataclass(eq=False, slots=True)
class StructDecl:
    """`struct S { ... };`, possibly followed by variables: `struct S {...} s;`"""

    name: str | None  # anonymous structs only appear with variables
    fields: list[StructField]
    span: Span
    variables: VarDecl | None = None  # the declarators after the closing brace, if any


@dataclass(eq=False, slots=True)
class TypedefDecl:
    qualifiers: list[str]  # 'const'
    type: TypeName | StructDecl
    names: list[tuple[str, list[Expr | None], Span]]  # name, array dims, span
    span: Span


@dataclass(eq=False, slots=True)
class Param:
    modifiers: list[str]  # 'in', 'out', 'inout', 'uniform', 'const', interpolation modifiers
    type: TypeName
    name: str
    name_span: Span
    array_dims: list[Expr | None]
    semantic: str | None
    semantic_span: Span | None
    default: Expr | None
    span: Span
    register: RegisterBinding | None = None  # `uniform sampler2D s : register(s0)` (entry points)


@dataclass(eq=False, slots=True)
class FunctionDecl:
    attributes: list[Attribute]
    modifiers: list[str]  # 'inline', 'static', 'precise'
    return_type: TypeName
    name: str
    name_span: Span
    params: list[Param]
    return_semantic: str | None
    return_semantic_span: Span | None
    body: Block | None  # None: forward declaration (prototype)
    span: Span


# --------------------------------------------------------------------------- statements
@dataclass(eq=False, slots=True)
class Stmt:
    span: Span


@dataclass(eq=False, slots=True)
class Block(Stmt):
    body: list[Stmt]


@dataclass(eq=False, slots=True)
class DeclStmt(Stmt):
    decl: VarDecl | StructDecl | TypedefDecl


@dataclass(eq=False, slots=True)
class ExprStmt(Stmt):
    expr: Expr


@dataclass(eq=False, slots=True)
class Empty(Stmt):
    pass


@dataclass(eq=False, slots=True)
class If(Stmt):
    condition: Expr
    then: Stmt
    otherwise: Stmt | None
    attributes: list[Attribute] = field(default_factory=list)


@dataclass(eq=False, slots=True)
class For(Stmt):
    init: Stmt | None  # DeclStmt or ExprStmt
    condition: Expr | None
    step: Expr | None
    body: Stmt
    attributes: list[Attribute] = field(default_factory=list)


@dataclass(eq=False, slots=True)
class While(Stmt):
    condition: Expr
    body: Stmt
    attributes: list[Attribute] = field(default_factory=list)


@dataclass(eq=False, slots=True)
class DoWhile(Stmt):
    body: Stmt
    condition: Expr
    attributes: list[Attribute] = field(default_factory=list)


@dataclass(eq=False, slots=True)
class Case:
    labels: list[Expr | None]  # None: `default:`
    body: list[Stmt]
    span: Span


@dataclass(eq=False, slots=True)
class Switch(Stmt):
    selector: Expr
    cases: list[Case]
    attributes: list[Attribute] = field(default_factory=list)


@dataclass(eq=False, slots=True)
class Break(Stmt):
    pass


@dataclass(eq=False, slots=True)
class Continue(Stmt):
    pass


@dataclass(eq=False, slots=True)
class Return(Stmt):
    value: Expr | None


@dataclass(eq=False, slots=True)
class Discard(Stmt):
    pass


# --------------------------------------------------------------------------- the file
TopLevel = VarDecl | StructDecl | TypedefDecl | FunctionDecl


@dataclass(eq=False, slots=True)
class TranslationUnit:
    items: list[TopLevel]
    end: Span | None = None  # the end of the main file: where a missing entry point is reported
