"""The checker's state for one translation unit: scopes, declared types and functions, profile."""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

from .. import ir
from ..diagnostics import Diagnostic, Diagnostics, Severity
from ..source import Span
from ..types import Type


@dataclass(eq=False)
class FunctionInfo:
    """A user function as the checker sees it: the IR function plus what checking needs."""

    function: ir.Function
    defaults: list[ir.Expr | None]
    defined: bool = False
    calls: list[FunctionInfo] = field(default_factory=list)  # callees, for the recursion check
    # `uniform` parameters (constants if this is the entry point) and their `: register(...)`
    uniform_params: list[tuple[ir.Variable, object | None]] = field(default_factory=list)
    # errors fxc reports only for code it compiles (an intrinsic or a loop the profile lacks):
    # said once the function turns out to be reachable from the entry point
    codegen_errors: list[Diagnostic] = field(default_factory=list)


@dataclass(eq=False)
class Ctx:
    diags: Diagnostics
    profile: str
    # Name lookup: `names` maps each name to the innermost variable of that name in scope, so a
    # lookup is one dict access whatever the nesting (a loop over the open scopes was most of the
    # cost of checking a name). Each open scope (`scopes`, the globals' first) keeps what its
    # declarations hid: name -> the variable visible before its first declaration there (None:
    # none), put back when it closes.
    names: dict[str, ir.Variable] = field(default_factory=dict)
    scopes: list[dict[str, ir.Variable | None]] = field(default_factory=lambda: [{}])
    types: dict[str, Type] = field(default_factory=dict)  # structs and typedefs
    functions: dict[str, list[FunctionInfo]] = field(default_factory=dict)
    # (name, parameter types) -> its FunctionInfo: a declaration and a call with exact argument
    # types find their function without comparing against every overload (n overloads and n
    # calls cost n**2 otherwise). Names with default parameters or an erroneous parameter type
    # (either can match a call as well as an exact signature) are `loose`: their calls compare.
    signatures: dict[tuple[str, tuple[Type, ...]], FunctionInfo] = field(default_factory=dict)
    loose: set[str] = field(default_factory=set)
    current: FunctionInfo | None = None
    loop_depth: int = 0
    switch_depth: int = 0
    row_major: set[int] = field(default_factory=set)  # ids of `row_major` uniforms (register counts)
    global_calls: list[FunctionInfo] = field(default_factory=list)  # called from global initializers
    dynamic: dict[int, str] = field(default_factory=dict)  # ids of locals set from uniforms (ps_2_x loops)
    dynamic_pending: list[tuple[ir.Variable, ir.Expr]] = field(default_factory=list)  # not yet walked
    uniform_read: bool = False  # whether the function being checked has read a uniform so far
    # ids of uniforms larger than their register file -> (the variable, fxc's X4507 message, where)
    oversized: dict[int, tuple[ir.Variable, str, Span]] = field(default_factory=dict)
    field_spans: dict[tuple[str, str], Span] = field(default_factory=dict)  # (struct, field) -> declaration
    # `tex.Sample(s, uv)`: the sampler fxc binds to each texture object (id of the texture ->
    # a sampler uniform on the texture's register number), added to the module's globals
    texture_samplers: dict[int, ir.Variable] = field(default_factory=dict)
    texture_registers: dict[int, int] = field(default_factory=dict)  # id of a texture -> its `register(tN)`
    sample_states: dict[int, ir.Variable] = field(default_factory=dict)  # sampler states passed to Sample

    @functools.cached_property  # asked at every assignment (`dynamic.note_assignment`)
    def shader_model(self) -> int:
        return 3 if self.profile.startswith("ps_3") else 2

    @property
    def has_derivatives(self) -> bool:
        """ddx/ddy/tex2Dgrad exist in ps_2_a/ps_2_b too (fxc), not in ps_2_0."""
        return self.profile != "ps_2_0"

    def codegen_error(self, code: str, message: str, span: Span | None) -> None:
        """An error fxc finds while generating code: in a function nothing calls, it never says it."""
        error = Diagnostic(Severity.ERROR, code, message, span)
        if self.current is not None:
            self.current.codegen_errors.append(error)
        else:
            self.diags.add(error)

    def lookup(self, name: str) -> ir.Variable | None:
        return self.names.get(name)

    def declare(self, var: ir.Variable) -> ir.Variable | None:
        """Adds `var` to the innermost scope; returns the earlier variable of that name there."""
        name, names, scope = var.name, self.names, self.scopes[-1]
        visible = names.get(name)
        names[name] = var
        if name in scope:
            return visible  # declared in this scope already: the visible one is that declaration
        scope[name] = visible
        return None

    def push(self) -> None:
        self.scopes.append({})

    def pop(self) -> None:
        names = self.names
        for name, hidden in self.scopes.pop().items():
            if hidden is None:
                del names[name]
            else:
                names[name] = hidden
