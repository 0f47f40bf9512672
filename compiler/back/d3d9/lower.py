"""Lowering a checked module to D3D9 instructions: the statements, the entry point, flow control.

Every user function is inlined at its calls (parameters copied in, out/inout parameters copied
out in order). Variables live in `env` as component values (values.py), so assignments cost
nothing until something computes with them.

Flow control is flattened the way fxc does it for ps_2_0, which has none:
- `if` runs both sides, each on its own copy of the variables, then merges every variable the
  sides left different with one `cmp` per component (a constant condition keeps one side only);
- loops unroll, the counter a literal in each iteration, so conditions fold and the loop stops
  when its condition is a literal false (`loops.loop_bounds` caps loops whose conditions do not);
- `return`, `break` and `continue` under a condition become flags (pseudo-variables merged like
  any other): code after them runs on, its assignments selecting the old value where a flag is set,
  its side effects (texkill) guarded; the entry point's result is the merged return value.
ps_3_0 is flattened and unrolled the same way; with `real_loops` (emit_d3d9 retries with it when
the unrolled code passes 512 slots) a loop with a static trip count of at most 255, or with none
but a condition (then at most 255 iterations, as fxc's dynamic loops), becomes a real `rep i#` (`defi`): the variables its body changes live in home registers, copied in before `rep`
and back at the end of each iteration, its condition and its `break` flag become `breakc`.
A loop marked `[unroll]`, or one that changes anything else (a struct or array, a bool, a
`return` flag), unrolls as before.

ps_3_0 `[branch] if` (and, in that retry, a plain `if` whose side returns: there branching saves
slots) is real flow control (`real_if`): `if_<cmp> a, b` on a scalar comparison's operands,
`if b#` on a bool uniform, `if_<test> x, 0` on any other condition's value; each side is lowered
from the variables as they were before the if, and a variable a side changes gets a home
register (a bool's holds 1.0 / 0.0; a struct or array gets one a member), its old value copied
in before the `if` where only one side writes it. `if (c) { ...; return x; } rest` takes `rest`
as its else side, so no return flag is needed and the result is written after the `endif`.
A `return`, `break` or `continue` on one side only is a flag in a home (1.0 / 0.0) that the
code after the `endif` selects on, as after a flattened if. Gradients (texld, dsx, dsy) move out
before the `if` with the arithmetic they read, as fxc moves them; where they read a variable the
branch changed, the if flattens (with SZ5615 where it was marked `[branch]`). `[flatten]` ifs
and ps_2_0 always flatten.

A ps_3_0 `bool` uniform lives in a b register, which only flow control can read: where the code
uses it as a value (`flag ? a : b` is a `cmp` on it), it is copied into a temporary first, at the
top, with `if b# / mov 1 / else / mov 0 / endif` (static flow control: every pixel takes the same
branch, so texture reads and outputs may follow anywhere). A b register read once as a value,
by one `cmp`, chooses by itself instead: `mov d, no / if b# / mov d, yes / endif`.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field

from ... import d3d9_bytecode as bc
from ... import ir
from ...front.check import register_count
from ...types import (
    ArrayType,
    MatrixType,
    SamplerDim,
    SamplerType,
    ScalarKind,
    ScalarType,
    StructType,
    TextureType,
    Type,
    VectorType,
    VoidType,
    component_count,
    shape,
)
from .asm import FLOW_OPS, INVERSE_COMPARISON, Dst, File, Fixed, Inst, Lit, Op, Src, VReg
from .builder import MAX_CODE, Builder
from .lower_expr import Exprs
from .lower_intrinsics import Intrinsics
from .lower_ops import Ops
from .values import Agg, Comp, Cond, CondComp, Num, RegComp, Value, cond_literal, negate

MAX_REP = 255  # the largest rep count ps_3_0 takes
MAX_IF_DEPTH = 24  # how deep ps_3_0 nests if blocks
W_FLATTENED = "SZ5615"  # a [branch] if that cannot branch: flattened, with this warning
_IFC_COMPARISONS = {">": bc.Comparison.GT, "==": bc.Comparison.EQ, ">=": bc.Comparison.GE,
                    "<": bc.Comparison.LT, "!=": bc.Comparison.NE, "<=": bc.Comparison.LE}
_TEST_COMPARISONS = {"ge": bc.Comparison.GE, "lt": bc.Comparison.LT, "eq": bc.Comparison.EQ, "ne": bc.Comparison.NE}
_GRADIENT_OPS = frozenset({Op.TEX, Op.DSX, Op.DSY})  # need derivatives: not under a per-pixel condition
_FLAG_KINDS = frozenset({"returned", "broken", "continued"})  # env keys (kind, id) of the flags
# read for every variable and declaration: a module global costs less than the enum member
_UNIFORM, _CONST_GLOBAL, _STATIC_LOCAL = ir.VarKind.UNIFORM, ir.VarKind.CONST_GLOBAL, ir.VarKind.STATIC_LOCAL


def _is_num(v: object) -> bool:
    return isinstance(v, tuple) and len(v) > 0 and all(isinstance(c, (float, RegComp)) for c in v)


class _Unrollable(Exception):
    """This loop cannot be a real `rep` (it changes something that cannot live in a register)."""


class BackendError(Exception):
    """Something the D3D9 profile cannot do (fxc's error, where fxc has one)."""

    def __init__(self, code: str, message: str, span: object = None) -> None:
        super().__init__(message)
        self.code = code
        self.message = message
        self.span = span


@dataclass
class Input:
    """A declared shader input: the register, its components, and (ps_3_0) its semantic."""

    reg: Fixed
    mask: int
    usage: str  # 'texcoord', 'color', 'vpos', 'vface'
    index: int


@dataclass
class Outputs:
    color: dict[int, Num] = field(default_factory=dict)  # oC# -> its four components
    depth: Comp | None = None


class Lowering(Ops, Exprs, Intrinsics):
    """One lowering of a module (construct, then `run`); see the module docstring."""

    def __init__(self, module: ir.Module, bounds: dict, unroll_limit: int, real_loops: bool = False,
                 max_code: int = MAX_CODE, real_ifs: bool = False) -> None:
        self.module = module
        self.real_loops = real_loops and module.profile.startswith("ps_3")
        # ps_3_0: every `if` with no attribute may branch too (emit_d3d9's retry past 512 slots);
        # `[branch]` ifs branch in any case, `[flatten]` ones never
        self.real_ifs = real_ifs and module.profile.startswith("ps_3")
        # (code, message, span): why a `[branch]` if was flattened after all (emit_d3d9 warns)
        self.warnings: list[tuple[str, str, object]] = []
        # the ifs _early_return made (their else side: the rest), by id; kept alive here so that
        # no other object gets one of these ids while the lowering runs
        self._early_ifs: dict[int, ir.If] = {}
        self.defis: list[tuple[int, tuple[int, int, int, int]]] = []  # rep counts: (i#, values)
        self.sm3 = module.profile.startswith("ps_3")
        self.b = Builder(self.sm3, max_code)
        self.bounds = bounds
        self.unroll_limit = unroll_limit
        self.env: dict[object, Value] = {}
        self.known_bool: dict[RegComp, CondComp] = {}
        self.frames: list[ir.Function] = []
        self._frame_ids: list[int] = []  # the frame number of each call in `frames`
        self.loop_depth = 0
        self.if_depth = 0  # real ifs open around the code being lowered
        self.guard: Cond | None = None  # the enclosing flattened branches' conditions
        self.samplers: dict[int, SamplerDim] = {}
        self.sampler_comps: dict[Fixed, Num] = {}  # s# -> its components (texture reads)
        self.inputs: dict[tuple[str, int], Input] = {}
        self.outputs = Outputs()
        self._flag_ids = 0
        # the flag keys made and not yet dropped (a superset of those in env): `dead` runs before
        # every statement and looks at these few instead of scanning every variable in env
        self._flags: set[tuple] = set()
        # node type -> the (unbound: no reference cycle) method `_<TypeName>` that lowers it, looked
        # up once per class instead of by name at every node (or for every shader)
        self.handlers: dict[type, Callable] = _handlers(type(self))
        self.consts: dict[int, Value] = {}  # id of an ir.Const -> its value
        self.uniforms: dict[int, Value] = {}  # id of a uniform variable -> its registers' value
        self._bool_registers = False  # whether a uniform in b registers was read (_bools_as_numbers)

    # ------------------------------------------------------------------ the whole shader
    def run(self) -> None:
        module = self.module
        entry = module.entry
        if entry is None or entry.body is None:
            raise BackendError("X3501", "entrypoint not found")
        self.b.span = entry.span
        initialised = (ir.VarKind.STATIC_GLOBAL, ir.VarKind.CONST_GLOBAL)
        for var in module.globals:
            if var.kind in initialised:
                self.env[id(var)] = self.ex(var.initializer) if var.initializer is not None else self.zero(var.type)
        args = [self.entry_input(p) for p in entry.params]
        result = self.call(entry, args)
        self.b.span = entry.span
        self.collect_outputs(entry.return_semantic, entry.return_type, result)
        for p in entry.params:
            if p.direction is not ir.Direction.IN:
                self.collect_outputs(p.semantic, p.type, self.env.get(id(p), self.zero(p.type)))
        self.write_outputs()
        if self._bool_registers:
            self.b.code = _bools_as_numbers(self.b.code, self.b.vreg)

    # ------------------------------------------------------------------ values of variables
    def zero(self, t: Type) -> Value:
        if isinstance(t, ArrayType):
            return Agg(tuple(self.zero(t.element) for _ in range(t.length)))
        if isinstance(t, StructType):
            return Agg(tuple(self.zero(f.type) for f in t.fields))
        if isinstance(t, (SamplerType, TextureType, VoidType)):
            return ()
        return (0.0,) * component_count(t)

    def var_value(self, var: ir.Variable, span: object) -> Value:
        if var.kind is _UNIFORM:
            return self.uniform_value(var, span)
        key = id(var)
        if key not in self.env:
            if var.kind is _CONST_GLOBAL and var.initializer is not None:
                self.env[key] = self.ex(var.initializer)
            else:  # read before any write (fxc's X4000 warns): zero, as fxc's registers start
                self.env[key] = self.zero(var.type)
        return self.env[key]

    def uniform_value(self, var: ir.Variable, span: object) -> Value:
        value = self.uniforms.get(id(var))
        if value is None:
            value = self.uniforms[id(var)] = self._uniform_registers(var, span)
        return value

    def _uniform_registers(self, var: ir.Variable, span: object) -> Value:
        reg = var.register
        if reg is None:
            raise BackendError("X4500", f"'{var.name}' has no register", span)
        if reg.kind == "b":
            self._bool_registers = True
        if reg.kind == "s":
            if not isinstance(var.type, ArrayType):
                return Fixed(File.SAMPLER, reg.index)
            return Agg(tuple(Fixed(File.SAMPLER, reg.index + i) for i in range(_array_length(var.type))))
        return _registers(var.type, reg.kind, reg.index, var.name, span)

    # ------------------------------------------------------------------ flags and masks
    def new_flag(self, kind: str) -> tuple:
        self._flag_ids += 1
        key = (kind, self._flag_ids)
        self.env[key] = False
        self._flags.add(key)
        return key

    def drop_flag(self, key: tuple) -> Value:
        """The flag's last value; it leaves env (its loop, switch or call is over)."""
        self._flags.discard(key)
        return self.env.pop(key)

    def flag_keys(self) -> list:
        return [k for k in self.env if isinstance(k, tuple) and k[0] in _FLAG_KINDS]

    def running(self, keys: list | None = None) -> Cond | None:
        """The condition under which code here runs (None: every pixel that got here), from the
        return/break/continue flags set so far."""
        if keys is None:
            env = self.env
            for key in self._flags:  # (a superset of the flags in env: see dead)
                if env.get(key, False) is not False:
                    break
            else:  # no flag is set (most assignments): no need to find them in env, in its order
                return None
            keys = self.flag_keys()
        mask: Cond | None = None
        for key in keys:
            flag = self.env[key]
            if flag is False:
                continue
            live = Cond((False,)) if flag is True else self.cond_not(flag)  # type: ignore[arg-type]
            mask = live if mask is None else self.cond_and(mask, live)
        return mask

    def dead(self) -> bool:
        """Every pixel that reached this point has returned, broken or continued."""
        env = self.env
        # a plain loop, not any() of a list: this runs twice per statement over a few flags, and
        # building the list cost more than the tests (measured 2.4x)
        for k in self._flags:  # noqa: SIM110
            if env.get(k) is True:
                return True
        return False

    def set_var(self, var_key: object, value: Value) -> None:
        """An assignment: pixels a flag has stopped keep the old value."""
        mask = self.running()
        if mask is not None and var_key in self.env:
            value = self.merge_value(mask, value, self.env[var_key])
        self.env[var_key] = value

    def merge_value(self, c: Cond, a: Value, b: Value) -> Value:
        """`c ? a : b` over any value (structs and arrays member by member)."""
        if a is b or a == b:
            return a
        if isinstance(a, Agg):
            return Agg(tuple(self.merge_value(c, x, y) for x, y in zip(a.items, b.items, strict=True)))  # type: ignore[union-attr]
        if isinstance(a, bool) or isinstance(b, bool):
            return self.cond_select(c, _as_cond(a), _as_cond(b))
        if isinstance(a, Cond) or isinstance(b, Cond):
            if isinstance(a, Cond) and isinstance(b, Cond):
                return self.cond_select(c, a, b)
            a = self.bool_number(a) if isinstance(a, Cond) else a
            b = self.bool_number(b) if isinstance(b, Cond) else b
        return self.select(c, a, b)  # type: ignore[arg-type]

    def cond_select(self, c: Cond, a: Cond, b: Cond) -> Cond:
        known_a = [cond_literal(x) for x in a.comps]
        known_b = [cond_literal(x) for x in b.comps]
        if len(a.comps) == len(c.comps) == 1:
            if known_a == [True] and known_b == [False]:
                return c
            if known_a == [False] and known_b == [True]:
                return self.cond_not(c)
            if known_b == [False]:
                return self.cond_and(c, a)
            if known_a == [True]:
                return self.cond_or(c, b)
        if a == b:
            return a
        return self.number_bool(self.select(c, self.bool_number(a), self.bool_number(b)))

    def merge_env(self, c: Cond, then_env: dict, else_env: dict, keys: object) -> None:
        env = {}
        for key in list(keys) + [k for k in then_env if isinstance(k, tuple) and k[0] == "ret"]:  # type: ignore[call-overload]
            a, b = then_env.get(key), else_env.get(key)
            if a is None or b is None:
                if isinstance(key, tuple) and key[0] == "ret" and (a or b) is not None:
                    env[key] = a if a is not None else b  # one side returned: the other returns later
                continue  # declared on one side only: local to it
            env[key] = self.merge_value(c, a, b)
        for key in else_env:
            if isinstance(key, tuple) and key[0] == "ret" and key not in env:
                env[key] = else_env[key]
        self.env = env

    # ------------------------------------------------------------------ statements
    def stmt(self, s: ir.Stmt) -> None:
        if self.dead():
            return
        self._live_stmt(s)

    def _live_stmt(self, s: ir.Stmt) -> None:
        """A statement where some pixel still runs (stmt's test made)."""
        if s.span is not None:
            self.b.span = s.span
        handler: Callable | None = self.handlers.get(type(s))
        if handler is None:
            raise BackendError("SZ3100", f"the D3D9 back end cannot compile a {type(s).__name__}", s.span)
        handler(self, s)

    def _Block(self, s: ir.Block) -> None:
        body = s.body
        for i, inner in enumerate(body):
            if isinstance(inner, ir.If) and i + 1 < len(body) and self._may_branch(inner, early=True):
                early = _early_return(inner, body[i + 1:])
                if early is not None:  # `if (c) { ...; return x; } rest`: the rest is its else side
                    self._early_ifs[id(early)] = early
                    self.stmt(early)
                    break
            # live: the block was entered live (through stmt), and the test below leaves it once
            # every pixel has stopped, so stmt's test of each statement would repeat it
            self._live_stmt(inner)
            if self.dead():
                break

    def _Declare(self, s: ir.Declare) -> None:
        var = s.var
        if var.kind is _STATIC_LOCAL:
            if id(var) not in self.env:  # initialised once, keeps its value across calls
                self.env[id(var)] = self.ex(s.init) if s.init is not None else self.zero(var.type)
            return
        value = self.ex(s.init) if s.init is not None else self.zero(var.type)
        self.env[id(var)] = value  # a fresh variable: no old value to keep

    def _ExprStmt(self, s: ir.ExprStmt) -> None:
        self.ex(s.expr)

    def _may_branch(self, s: ir.If, early: bool = False) -> bool:
        """Whether `s` is tried as a real if: `[branch]`, or (the retry past 512 slots) a plain
        if with a side that returns (`early`: whether it is one), the one kind whose branch
        takes fewer slots than its flattened code, where every later assignment selects on the
        return flag; any other branch takes more (its copies into homes and the flow control
        against one `cmp` a variable)."""
        if not self.sm3 or "flatten" in s.attributes:
            return False
        return "branch" in s.attributes or (self.real_ifs and (early or id(s) in self._early_ifs))

    def _If(self, s: ir.If) -> None:
        wanted = self._may_branch(s)
        operands = self._compared(s.condition) if wanted else None
        if operands is not None:
            op, a, b = operands
            c = self.compare(op, a, b)  # what self.cond gives, its operands kept for `if_<cmp> a, b`
        else:
            c = self.cond(s.condition)
        known = cond_literal(c.comps[0])
        if known is not None:
            branch = s.then if known else s.otherwise
            if branch is not None:
                self.stmt(branch)
            return
        if wanted and self.real_if(s, c, operands):
            return
        self.flattened_if(c, s.then, s.otherwise)

    def flattened_if(self, c: Cond, then: ir.Stmt | None, otherwise: ir.Stmt | None) -> None:
        saved, guard = dict(self.env), self.guard
        self.guard = c if guard is None else self.cond_and(guard, c)
        if then is not None:
            self.stmt(then)
        then_env = self.env
        self.env = dict(saved)
        not_c = self.cond_not(c)
        self.guard = not_c if guard is None else self.cond_and(guard, not_c)
        if otherwise is not None:
            self.stmt(otherwise)
        else_env = self.env
        self.guard = guard
        self.merge_env(c, then_env, else_env, saved.keys())

    # ------------------------------------------------------------------ real ifs (ps_3_0)
    def _compared(self, e: ir.Expr) -> tuple | None:
        """(op, a, b) of a scalar comparison (`if_<cmp> a, b` reads both operands), else None."""
        if isinstance(e, ir.Binary) and e.op in _IFC_COMPARISONS and component_count(e.left.type) == 1:
            return e.op, self.num(e.left), self.num(e.right)
        return None

    def _branch_test(self, c: Cond, operands: tuple | None) -> tuple[Inst, bool, bool] | None:
        """(the `if` instruction, whether its sides swap, whether it is static) for condition `c`:
        `if_<cmp> a, b` on a comparison's operands, `if b#` on a bool uniform (its `else` side
        first where the test is `!b`), else `if_<test> x, 0` on the condition's value."""
        cc = c.comps[0]
        if not isinstance(cc, CondComp):
            return None
        value = cc.value
        if isinstance(value, RegComp) and isinstance(value.reg, Fixed) and value.reg.file is File.CONSTBOOL:
            if cc.test not in ("ne", "eq"):
                return None
            return Inst(Op.IF, None, [Src(value.reg)]), cc.test == "eq", True
        b = self.b
        if operands is not None:
            op, x, y = operands
            srcs = [b.source((x[0],) * 4, [0]), b.source((y[0],) * 4, [0])]
            return Inst(Op.IFC, None, srcs, controls=int(_IFC_COMPARISONS[op])), False, False
        srcs = [b.source((value,) * 4, [0]), Src(Lit((0.0, 0.0, 0.0, 0.0)))]
        return Inst(Op.IFC, None, srcs, controls=int(_TEST_COMPARISONS[cc.test])), False, False

    def real_if(self, s: ir.If, c: Cond, operands: tuple | None) -> bool:
        """The if as real flow control: `if` ... `else` ... `endif`, each side lowered from the
        variables as they were before it; a variable a side changes gets a home register (its old
        value copied in before the `if` where the other side keeps it, each side's new components
        copied in at the side's end), read after the `endif`. False, with nothing emitted, where the
        if must flatten: a side changes a value no register holds (a sampler), or takes a gradient (texld, dsx, dsy) of a value the
        branch computes under a condition that varies per pixel (other gradients move out before
        the `if`, as fxc moves them)."""
        test = self._branch_test(c, operands)
        if test is None or self.if_depth >= MAX_IF_DEPTH:  # deeper ifs than ps_3_0 nests flatten
            return False
        inst, swapped, static = test
        saved = self._snapshot()
        b = self.b
        before = dict(self.env)
        at = len(b.code)
        first, second = (s.otherwise, s.then) if swapped else (s.then, s.otherwise)
        b.emit(inst)
        homes: dict = {}
        sides = []
        for body in (first, second):
            if body is second:
                else_at = len(b.code)
                b.emit(Inst(Op.ELSE))
            self.if_depth += 1
            try:
                after = self._real_side(body, before, homes)
            finally:
                self.if_depth -= 1
            if after is None:
                self._restore(saved)
                self._branch_refused(s, "a side changes a value no register holds (a sampler)")
                return False
            sides.append(after)
        b.emit(Inst(Op.ENDIF))
        pre: list[Inst] = []
        env = dict(before)
        mark = len(b.code)  # a bool's old value as 1.0 / 0.0 is computed here, then moved up with `pre`
        members: dict[object, dict[tuple, Value]] = {}  # variable -> path -> its value after the if
        for (key, path), home in homes.items():
            leaves = [_leaf(side[key], path) if key in side else None for side in sides]
            truth = isinstance(next(leaf for leaf in leaves if leaf is not None), Cond)
            if key not in before:  # a first return: the value is the home's (0 where a side did not return)
                comps: list = [RegComp(home, k) for k in range(home.size)]
                if None in leaves:
                    pre += self._copies(home, dict.fromkeys(range(home.size), 0.0))
                members.setdefault(key, {})[path] = \
                    Cond(tuple(CondComp(c, "ne") for c in comps)) if truth else tuple(comps)
                continue
            old = _leaf(before[key], path)
            comps = list(old.comps if truth else old)  # type: ignore[union-attr, arg-type]
            kept: dict[int, Comp] = {}  # the old components one side keeps
            for k in range(home.size):
                writes = [(leaf.comps if truth else leaf)[k] != comps[k] for leaf in leaves]  # type: ignore[union-attr, index]
                if not any(writes):
                    continue
                if not all(writes):
                    kept[k] = self.bool_number(Cond((comps[k],)))[0] if truth else comps[k]
                comps[k] = CondComp(RegComp(home, k), "ne") if truth else RegComp(home, k)
            pre += self._copies(home, kept)
            members.setdefault(key, {})[path] = Cond(tuple(comps)) if truth else tuple(comps)
        for key, replaced in members.items():
            template = before[key] if key in before else next(side[key] for side in sides if key in side)
            env[key] = _with_members(template, replaced, ())
        code = b.code
        pre = code[mark:] + pre
        del code[mark:]
        if len(code) - else_at == 2:  # nothing on the else side
            del code[else_at]
        elif else_at == at + 1 and inst.op is Op.IFC:  # nothing on the then side: the test inverted
            inst.controls = int(INVERSE_COMPARISON[bc.Comparison(inst.controls)])
            del code[else_at]
        if len(code) - at == 2 and code[at + 1].op is Op.ENDIF:  # nothing on either side
            del code[at:]
        # last: moving gradients out shifts the `if` (and the `else`) down
        if not static and not _hoist_gradients(code, at):
            self._restore(saved)
            self._branch_refused(s, "it computes a gradient (a texture read with derivatives, ddx, ddy) from values "
                                    "the branch computes, under a condition that varies per pixel")
            return False
        for key in (k for side in sides for k in side if isinstance(k, tuple) and k[0] in _FLAG_KINDS):
            if all(side.get(key) is True for side in sides):
                env[key] = True  # both sides returned (broke, continued): what follows is dead
        code[at:at] = pre
        self.env = env
        return True

    def _real_side(self, body: ir.Stmt | None, before: dict, homes: dict) -> dict | None:
        """One side of a real if, lowered from the variables `before`; each numeric variable it
        changes gets its new components copied into its home (made here if the other side made
        none; a bool's holds 1.0 / 0.0; a struct's or array's members each get one). Returns the
        variables after it, or None where it changed something a home cannot hold (a flag, a
        value of another shape)."""
        b = self.b
        self.env = dict(before)
        b.push_scope()
        try:
            if body is not None:
                self.stmt(body)
            after = self.env
            for key, new in after.items():
                old = before.get(key)
                if isinstance(key, tuple) and key[0] in _FLAG_KINDS:
                    # a return, break or continue flag is a bool (set where this side set it): the
                    # code after the if selects on it as after a flattened one; where both sides
                    # set it, real_if leaves it set and nothing reads the home
                    if old is not None and new is not old \
                            and not self._into_home(homes, (key, ()), _as_cond(old), _as_cond(new)):
                        return None
                    continue
                if old is None and not (isinstance(key, tuple) and key[0] == "ret"):
                    continue  # declared inside: local to the side (a first return: every component is new)
                if new is old or new == old:
                    continue
                pairs = _leaf_pairs(old, new, ())
                if pairs is None:
                    return None
                for path, was, now in pairs:
                    if (now is not was and now != was) and not self._into_home(homes, (key, path), was, now):
                        return None
            return after
        finally:
            b.pop_scope()

    def _into_home(self, homes: dict, where: tuple, old: Value | None, new: Value) -> bool:
        """Copy the components of `new` that differ from `old` (every one where old is None) into
        the home of `where` (a variable and the path to a member of its struct or array), made
        here if the other side made none; a bool's holds 1.0 / 0.0. False where a home cannot
        hold it (a value of another shape)."""
        if isinstance(new, Cond):
            if not (old is None or (isinstance(old, Cond) and len(old.comps) == len(new.comps))):
                return False
            size = len(new.comps)
            comps = {k: self.bool_number(Cond((cc,)))[0] for k, cc in enumerate(new.comps)
                     if old is None or cc != old.comps[k]}  # type: ignore[union-attr]
        elif _is_num(new) and (old is None or (_is_num(old) and len(old) == len(new))):  # type: ignore[arg-type]
            size = len(new)  # type: ignore[arg-type]
            comps = {k: c for k, c in enumerate(new) if old is None or c != old[k]}  # type: ignore[arg-type, index]
        else:
            return False
        home = homes.get(where)
        if home is None:
            home = homes[where] = self.b.vreg(size, home=True)
        elif home.size != size:
            return False
        for inst in self._copies(home, comps):
            self.b.emit(inst)
        return True

    def _copies(self, home: VReg, comps: dict[int, Comp]) -> list[Inst]:
        """`mov`s of these components into the home: one for the lanes that read one register
        with the same modifiers (or literals), not one a component."""
        groups: dict[object, list[int]] = {}
        for k, c in comps.items():
            key = "literal" if isinstance(c, float) else (id(c.reg) if isinstance(c.reg, VReg) else c.reg, c.neg, c.abs)
            groups.setdefault(key, []).append(k)
        out = []
        for lanes in groups.values():
            values = tuple(comps.get(k, comps[lanes[0]]) for k in range(4))
            out.append(Inst(Op.MOV, Dst(home, sum(1 << k for k in lanes)), [self.b.source(values, lanes)],
                            span=self.b.span))
        return out

    def _branch_refused(self, s: ir.If, why: str) -> None:
        warning = (W_FLATTENED, f"[branch] if flattened: {why}", s.span)
        if "branch" in s.attributes and warning not in self.warnings:  # once, not per unrolled iteration
            self.warnings.append(warning)

    def _Switch(self, s: ir.Switch) -> None:
        """A chain of flattened ifs: fall-through cases share their bodies, `break` ends a case."""
        selector = self.num(s.selector)
        broken = self.new_flag("broken")
        entered: Cond = Cond((False,))  # an earlier case matched and fell through to here
        default_index = next((i for i, c in enumerate(s.cases) if None in c.labels), None)
        matched_any: Cond = Cond((False,))
        for i, case in enumerate(s.cases):
            labels = [lab for lab in case.labels if lab is not None]
            hit: Cond = Cond((False,))
            for lab in labels:
                hit = self.cond_or(hit, self.compare("==", selector, (float(lab),)))
            matched_any = self.cond_or(matched_any, hit)
            if i == default_index:
                later = Cond((False,))
                for c2 in s.cases[i + 1:]:
                    for lab in c2.labels:
                        if lab is not None:
                            later = self.cond_or(later, self.compare("==", selector, (float(lab),)))
                hit = self.cond_or(hit, self.cond_not(self.cond_or(matched_any, later)))
            entered = self.cond_or(entered, hit)
            self.flattened_if(entered, ir.Block(case.span, list(case.body)), None)
        self.drop_flag(broken)

    def _Break(self, s: ir.Break) -> None:
        key = self._innermost("broken")
        if key is None:
            raise BackendError("X3518", "'break' outside of a loop or switch", s.span)
        self._set_flag(key)

    def _Continue(self, s: ir.Continue) -> None:
        key = self._innermost("continued")
        if key is None:
            raise BackendError("X3518", "'continue' outside of a loop", s.span)
        self._set_flag(key)

    def _set_flag(self, key: tuple) -> None:
        """A return, break or continue here sets its flag for the pixels still running here: one
        an earlier flag stopped (a `continue`, then `if (b) break;`) keeps its old value."""
        mask = self.running()
        self.env[key] = True if mask is None else self.merge_value(mask, True, self.env[key])

    def _innermost(self, kind: str) -> tuple | None:
        keys = [k for k in self.env if isinstance(k, tuple) and k[0] in ("broken", "continued", "frame")]
        for k in reversed(keys):
            if k[0] == "frame":
                return None
            if k[0] == kind:
                return k
        return None

    def _Return(self, s: ir.Return) -> None:
        ret_key, returned_key = self._frame_keys()
        if s.value is not None:
            value = self.ex(s.value)
            mask = self.running()
            old = self.env.get(ret_key)
            self.env[ret_key] = value if mask is None or old is None else self.merge_value(mask, value, old)
        self._set_flag(returned_key)

    def _frame_keys(self) -> tuple:
        # the innermost call's frame: the newest, so the largest number of those in env
        frame = self._frame_ids[-1] if self._frame_ids else None
        if ("frame", frame) not in self.env:  # (a lowering tried and undone left the stack behind)
            frame = max(k[1] for k in self.env if isinstance(k, tuple) and k[0] == "frame")
        return ("ret", frame), ("returned", frame)

    def _Discard(self, s: ir.Discard) -> None:
        self.kill((-1.0,))  # what runs after it cannot bring the pixel back: nothing else to do

    def _For(self, s: ir.For) -> None:
        for init in s.init:
            self.stmt(init)
        self.loop(s, s.condition, s.body, s.step, test_first=True)

    def _While(self, s: ir.While) -> None:
        self.loop(s, s.condition, s.body, [], test_first=True)

    def _DoWhile(self, s: ir.DoWhile) -> None:
        self.loop(s, s.condition, s.body, [], test_first=False)

    def loop(self, s: ir.Stmt, condition: ir.Expr | None, body: ir.Stmt, step: list[ir.Expr],
             test_first: bool) -> None:
        trips = self.bounds.get(s)
        if trips is None and condition is not None:
            trips = MAX_REP  # no static count: its condition ends it, within rep's most (as fxc's loops)
        forced = "unroll" in getattr(s, "attributes", ())  # [unroll]: unrolled as fxc must, or X5608
        if self.real_loops and not forced and trips is not None and 0 < trips <= MAX_REP:
            saved = self._snapshot()
            try:
                changed = self._changed_by(condition, body, step, test_first, trips)
                self._restore(saved)
                self.real_loop(condition, body, step, test_first, trips, changed)
                return
            except _Unrollable:
                self._restore(saved)
        self.unrolled_loop(s, condition, body, step, test_first)

    # ------------------------------------------------------------------ real loops (ps_3_0)
    def _snapshot(self) -> tuple:
        b = self.b
        return (dict(self.env), len(b.code), dict(b._cse), list(b._scopes), dict(b._generation),
                dict(self.known_bool), self.guard, dict(self.samplers), dict(self.inputs), list(self.defis),
                self.loop_depth)

    def _restore(self, saved: tuple) -> None:
        b = self.b
        (self.env, n, b._cse, b._scopes, b._generation, self.known_bool, self.guard, self.samplers,
         self.inputs, self.defis, self.loop_depth) = saved
        del b.code[n:]

    def _numeric_keys(self) -> list:
        return [k for k, v in self.env.items() if isinstance(k, int) and _is_num(v)]

    def _changed_by(self, condition: ir.Expr | None, body: ir.Stmt, step: list[ir.Expr], test_first: bool,
                    trips: int) -> list:
        """The variables one iteration changes, found by lowering it once with every numeric
        variable in a register (so that nothing folds away); the code is thrown away after."""
        keys = self._numeric_keys()
        self._into_homes(keys)
        before = dict(self.env)
        self._iteration(condition, body, step, test_first, trips)
        return [k for k in keys if self.env.get(k) != before[k]]

    def _into_homes(self, keys: list) -> dict:
        """Each variable's value copied into a home register of its own (no CSE: a home changes)."""
        homes = {}
        for key in keys:
            value = self.env[key]
            home = self.b.vreg(len(value), home=True)
            for k, c in enumerate(value):
                self._mov_comp(home, k, c)
            homes[key] = home
            self.env[key] = tuple(RegComp(home, k) for k in range(len(value)))
        return homes

    def _write_back(self, homes: dict) -> None:
        """The changed variables' values into their homes. A value read from a home goes through a
        temporary first, so that no home is overwritten before it is read (a swap)."""
        staged = {}
        for key, home in homes.items():
            value = self.env[key]
            if not _is_num(value) or len(value) != home.size:
                raise _Unrollable
            comps = []
            for k, c in enumerate(value):
                if isinstance(c, RegComp) and isinstance(c.reg, VReg) and c.reg.home and c != RegComp(home, k):
                    temp = self.b.vreg(1)
                    self._mov_comp(temp, 0, c)
                    c = RegComp(temp, 0)
                comps.append(c)
            staged[key] = comps
        for key, home in homes.items():
            for k, c in enumerate(staged[key]):
                if c != RegComp(home, k):
                    self._mov_comp(home, k, c)

    def _mov_comp(self, reg: VReg, k: int, c: Comp) -> None:
        self.b.emit(Inst(Op.MOV, Dst(reg, 1 << k), [self.b.source((c,) * 4, [k])]))

    def _iteration(self, condition: ir.Expr | None, body: ir.Stmt, step: list[ir.Expr], test_first: bool,
                   trips: int, homes: dict | None = None) -> None:
        """One iteration inside `rep`: the condition first (breakc where it fails), the body, the
        step (kept from pixels a `break` stopped, as unrolled), the changed variables back into
        their homes, then breakc where a `break` ran (or a do-while's condition fails)."""
        self.b.emit(Inst(Op.REP, None, [Src(Fixed(File.CONSTINT, len(self.defis)))]))
        self.defis.append((len(self.defis), (trips, 0, 0, 0)))
        self.b.push_scope()
        self.loop_depth += 1
        broken = self.new_flag("broken")
        if condition is not None and test_first:
            self._break_unless(self.cond(condition))
        continued = self.new_flag("continued")
        self.stmt(body)
        self.drop_flag(continued)
        for e in step:
            self.ex(e)
        flag = self.drop_flag(broken)
        stays = [] if flag is False else [self.cond_not(_as_cond(flag))]
        if condition is not None and not test_first:
            stays.append(self.cond(condition))
        if homes is not None:
            stays = [self._off_homes(c) for c in stays]
            self._write_back(homes)
        for c in stays:
            self._break_unless(c)
        self.loop_depth -= 1

    def _off_homes(self, c: Cond) -> Cond:
        """The condition with a value read from a home register copied out first (the write-back
        is about to change the homes)."""
        cc = c.comps[0]
        if isinstance(cc, CondComp) and isinstance(cc.value, RegComp) and isinstance(cc.value.reg, VReg) \
                and cc.value.reg.home:
            temp = self.b.vreg(1)
            self._mov_comp(temp, 0, cc.value)
            return Cond((CondComp(RegComp(temp, 0), cc.test),))
        return Cond((cc,))

    def _break_unless(self, c: Cond) -> None:
        cc = c.comps[0]
        known = cond_literal(cc)
        if known is True:
            return
        if known is False:
            self.b.emit(Inst(Op.BREAK))
            return
        assert isinstance(cc, CondComp)
        comparison = {"ge": bc.Comparison.LT, "lt": bc.Comparison.GE, "eq": bc.Comparison.NE,
                      "ne": bc.Comparison.EQ}[cc.test]  # break where the test fails
        self.b.emit(Inst(Op.BREAKC, None, [self.b.source((cc.value,), [0]), Src(Lit((0.0, 0.0, 0.0, 0.0)))],
                         controls=int(comparison)))

    def real_loop(self, condition: ir.Expr | None, body: ir.Stmt, step: list[ir.Expr], test_first: bool,
                  trips: int, changed: list) -> None:
        outside = {k: v for k, v in self.env.items() if k not in changed}
        homes = self._into_homes(changed)
        self._iteration(condition, body, step, test_first, trips, homes)
        for key, value in outside.items():
            if key in self.env and self.env[key] != value:
                raise _Unrollable  # a flag, bool, struct or array changed in the loop
        self.b.emit(Inst(Op.ENDREP))
        self.b.pop_scope()
        for key, home in homes.items():
            self.b.touch(home)
            self.env[key] = tuple(RegComp(home, k) for k in range(home.size))

    def unrolled_loop(self, s: ir.Stmt, condition: ir.Expr | None, body: ir.Stmt, step: list[ir.Expr],
                      test_first: bool) -> None:
        trips = self.bounds.get(s)
        cap = self.unroll_limit if trips is None else min(trips, self.unroll_limit)
        broken = self.new_flag("broken")
        iteration = 0
        while iteration <= cap:
            if condition is not None and (test_first or iteration > 0):
                c = self.cond(condition)
                known = cond_literal(c.comps[0])
                if known is False:
                    break
                if known is None:
                    if iteration >= cap:
                        break
                    self.env[broken] = self.cond_or(_as_cond(self.env[broken]), self.cond_not(c)) \
                        if self.env[broken] is not False else self.cond_not(c)
                    if self.dead():
                        break
            elif iteration >= max(cap, 1) and condition is not None:
                break
            if iteration >= cap and condition is None:
                break
            continued = self.new_flag("continued")
            self.stmt(body)
            self.drop_flag(continued)
            if self.env[broken] is True or self._returned_all():
                break
            for e in step:
                self.ex(e)
            iteration += 1
            if condition is None and trips is None and iteration >= cap:
                break
        else:
            if trips is None:
                raise BackendError("X3511", "unable to unroll loop, loop does not appear to terminate in a "
                                   f"timely manner ({self.unroll_limit} iterations)", s.span)
        self.drop_flag(broken)

    def _returned_all(self) -> bool:
        return any(self.env[k] is True for k in self.flag_keys() if k[0] == "returned")

    # ------------------------------------------------------------------ calls
    def call(self, fn: ir.Function, args: list[Value]) -> Value | None:
        """Inline `fn` with these parameter values; the out/inout values are left in env under the
        parameters (the caller copies them out)."""
        if fn.body is None:
            raise BackendError("X3080", f"'{fn.name}': function declared but never defined", fn.span)
        if fn in self.frames:
            raise BackendError("X3500", f"'{fn.name}': recursive functions not allowed", fn.span)
        self.frames.append(fn)
        self._flag_ids += 1
        frame = self._flag_ids
        self._frame_ids.append(frame)
        outer_flags = {k: self.env.pop(k) for k in self.flag_keys()}
        outer_guard = self.guard
        self.guard = self._side_effect_guard(outer_guard, outer_flags)
        self.env[("frame", frame)] = True
        self.env[("returned", frame)] = False
        self._flags.add(("returned", frame))
        for p, value in zip(fn.params, args, strict=True):
            self.env[id(p)] = value
        self.stmt(fn.body)
        result = self.env.pop(("ret", frame), None)
        self.drop_flag(("returned", frame))
        del self.env[("frame", frame)]
        self.env.update(outer_flags)
        self.guard = outer_guard
        self.frames.pop()
        self._frame_ids.pop()
        return result

    def _side_effect_guard(self, guard: Cond | None, flags: dict) -> Cond | None:
        for flag in flags.values():
            if flag is False:
                continue
            live = self.cond_not(_as_cond(flag))
            guard = live if guard is None else self.cond_and(guard, live)
        return guard

    # ------------------------------------------------------------------ side effects
    def kill(self, value: Num) -> None:
        """texkill: pixels where any component is negative are discarded (where code runs here)."""
        cond = self.guard
        running = self.running()
        if running is not None:
            cond = running if cond is None else self.cond_and(cond, running)
        if cond is not None:
            value = self.select(cond, value, (0.0,) * len(value))
        if all(isinstance(c, float) and c >= 0 for c in value):
            return
        comps = list(value)
        if len(comps) == 4:  # texkill tests x, y and z: w gets a second one
            self.kill_register(comps[:3])
            self.kill_register([comps[3]])
        else:
            self.kill_register(comps)

    def kill_register(self, comps: list[Comp]) -> None:
        comps = (comps + [comps[-1]] * 4)[:4]
        if all(isinstance(c, float) and c >= 0 for c in comps):
            return
        reg = self.b.gather(comps, aligned=True)
        self.b.raw(Op.TEXKILL, None, [Src(reg)])

    # ------------------------------------------------------------------ entry point
    def entry_input(self, p: ir.Variable) -> Value:
        if p.direction is ir.Direction.OUT:
            return self.zero(p.type)
        if isinstance(p.type, StructType):
            return Agg(tuple(self.input_value(f.semantic, f.type, p.span) for f in p.type.fields))
        return self.input_value(p.semantic, p.type, p.span)

    def input_value(self, semantic: str | None, t: Type, span: object) -> Value:
        sem = (semantic or "").upper()
        n = component_count(t) if not isinstance(t, (ArrayType, StructType)) else 0
        if n == 0 or n > 4:
            raise BackendError("X4502", f"an input of type {t} cannot be read from one register", span)
        base = sem.rstrip("0123456789")
        index = int(sem[len(base):] or 0)
        if base == "TEXCOORD":
            reg = self.declare_input("texcoord", index, n, span)
        elif base == "COLOR":
            reg = self.declare_input("color", index, n, span)
        elif base in ("VPOS", "SV_POSITION", "POSITION"):
            reg = self.declare_input("vpos", 0, min(n, 2), span)
            comps: list[Comp] = [RegComp(reg, k) for k in range(min(n, 2))] + [0.0, 1.0][: max(0, n - 2)]
            return _converted(tuple(comps), t)
        elif base == "VFACE":
            reg = self.declare_input("vface", 0, 1, span)
        else:  # the checker refuses a read of it (X4502) and leaves an unread one out, as fxc does
            return self.zero(t)
        return _converted(tuple(RegComp(reg, k) for k in range(n)), t)

    def declare_input(self, usage: str, index: int, n: int, span: object) -> Fixed:
        key = (usage, index)
        found = self.inputs.get(key)
        if found is None:
            if usage == "vpos":
                reg = Fixed(File.MISC, 0)
            elif usage == "vface":
                reg = Fixed(File.MISC, 1)
            elif self.sm3:
                used = [i.reg.number for i in self.inputs.values() if i.reg.file is File.INPUT]
                if len(used) >= 10:
                    raise BackendError("X4502", "more than the 10 input registers ps_3_0 has", span)
                reg = Fixed(File.INPUT, len(used))
            elif usage == "texcoord":
                if index > 7:
                    raise BackendError("X4502", f"invalid ps_2_0 input semantic 'TEXCOORD{index}'", span)
                reg = Fixed(File.TEXCOORD, index)
            else:
                if index > 1:
                    raise BackendError("X4502", f"invalid ps_2_0 input semantic 'COLOR{index}'", span)
                reg = Fixed(File.INPUT, index)
            found = Input(reg, 0, usage, index)
            self.inputs[key] = found
        found.mask |= (1 << n) - 1
        return found.reg

    def collect_outputs(self, semantic: str | None, t: Type, value: Value | None) -> None:
        if value is None:
            return
        if isinstance(t, StructType):
            for f, v in zip(t.fields, value.items, strict=True):  # type: ignore[union-attr]
                self.collect_outputs(f.semantic, f.type, v)
            return
        sem = (semantic or "").upper()
        num = self.bool_number(value) if isinstance(value, Cond) else value
        base = sem.rstrip("0123456789")
        if base in ("COLOR", "SV_TARGET"):
            index = int(sem[len(base):] or 0)
            comps = list(num)[:4]  # type: ignore[arg-type]
            comps += [0.0, 0.0, 0.0, 1.0][len(comps):]
            self.outputs.color[index] = tuple(comps)
        elif sem in ("DEPTH", "DEPTH0", "SV_DEPTH"):
            self.outputs.depth = num[0]  # type: ignore[index]

    def write_outputs(self) -> None:
        b = self.b
        if 0 not in self.outputs.color:
            raise BackendError("X4507", "the shader writes no COLOR0 output (oC0 must be written)")
        for index in sorted(self.outputs.color):
            # ps_2_0 writes an output once, with a mov of a whole register (no swizzle, no modifier)
            src = b.source(self.outputs.color[index], identity=not self.sm3)
            b.raw(Op.MOV, Dst(Fixed(File.COLOROUT, index), 0xF), [src])
        if self.outputs.depth is not None:
            src = b.source([self.outputs.depth])
            b.raw(Op.MOV, Dst(Fixed(File.DEPTHOUT, 0), 0x1), [src])


# --------------------------------------------------------------------------- helpers
def _leaf_pairs(old: Value | None, new: Value, path: tuple) -> list[tuple[tuple, Value | None, Value]] | None:
    """(path, old, new) for each leaf (a number vector or a bool) of a variable's value, struct
    and array members by their index path; old is None where the variable had no value (a first
    return). None where the two differ in shape."""
    if isinstance(new, Agg):
        if old is not None and not (isinstance(old, Agg) and len(old.items) == len(new.items)):
            return None
        out: list = []
        for i, item in enumerate(new.items):
            inner = _leaf_pairs(old.items[i] if old is not None else None, item, path + (i,))  # type: ignore[union-attr]
            if inner is None:
                return None
            out += inner
        return out
    if isinstance(old, Agg):
        return None
    return [(path, old, new)]


def _member(value: Value, path: tuple) -> Value:
    for i in path:
        value = value.items[i]  # type: ignore[union-attr]
    return value


def _leaf(value: Value, path: tuple) -> Value:
    """The member at `path`, a flag's True / False as a Cond."""
    leaf = _member(value, path)
    return _as_cond(leaf) if isinstance(leaf, bool) else leaf


def _with_members(value: Value, replaced: dict[tuple, Value], path: tuple) -> Value:
    """`value` with the members at these paths replaced (path (): the whole value)."""
    if path in replaced:
        return replaced[path]
    if isinstance(value, Agg):
        return Agg(tuple(_with_members(item, replaced, path + (i,)) for i, item in enumerate(value.items)))
    return value


def _hoist_gradients(code: list[Inst], at: int) -> bool:
    """Move the gradient instructions (texld, texldb, texldp, dsx, dsy) of the real if at `code[at]`
    and the arithmetic they read out of it, before the `if`, as fxc moves gradients out of flow
    control: derivatives are undefined where neighbouring pixels take different sides. Possible
    where that slice is pure instructions writing registers nothing else in the if writes, reading
    no home register (a variable's register changes across flow control); False (the code left
    alone) where it is not."""
    region = range(at + 1, len(code))
    writers: dict[int, list[int]] = {}
    for i in region:
        dst = code[i].dst
        if dst is not None and isinstance(dst.reg, VReg):
            writers.setdefault(dst.reg.id, []).append(i)
    wanted = [i for i in region if code[i].op in _GRADIENT_OPS]
    if not wanted:
        return True
    moving: set[int] = set()
    todo = list(wanted)
    while todo:
        i = todo.pop()
        if i in moving:
            continue
        inst = code[i]
        dst = inst.dst
        if inst.op in FLOW_OPS or inst.op is Op.TEXKILL or dst is None or not isinstance(dst.reg, VReg) \
                or dst.reg.home:
            return False
        moving.add(i)
        todo += writers[dst.reg.id]  # every piece of a register written piece by piece
        for src in inst.srcs:
            reg = src.reg
            if isinstance(reg, VReg):
                if reg.home:
                    return False
                todo += writers.get(reg.id, [])
    moved = [code[i] for i in sorted(moving)]
    kept = [code[i] for i in region if i not in moving]
    code[at:] = moved + [code[at]] + kept
    return True


def _returns(s: ir.Stmt | None) -> bool:
    """`s` returns on every path (as written: a loop or switch counts as maybe not)."""
    if isinstance(s, ir.Return):
        return True
    if isinstance(s, ir.Block):
        return any(_returns(x) for x in s.body)
    if isinstance(s, ir.If):
        return _returns(s.then) and _returns(s.otherwise)
    return False


def _early_return(s: ir.If, rest: list[ir.Stmt]) -> ir.If | None:
    """`if (c) { ...; return x; } rest...` (rest returning too) as `if (c) { ... } else { rest }`,
    so that a real if needs no return flag (what fxc's branches look like: the result is written
    after the endif, where ps_3_0 allows it); None where it does not have that shape."""
    then, otherwise = _returns(s.then), _returns(s.otherwise)
    if then == otherwise or not _returns(ir.Block(s.span, list(rest))):
        return None
    if then:
        side = [s.otherwise] if s.otherwise is not None else []
        return ir.If(s.span, s.condition, s.then, ir.Block(s.span, side + list(rest)), s.attributes)
    return ir.If(s.span, s.condition, ir.Block(s.span, [s.then] + list(rest)), s.otherwise, s.attributes)


def _subclasses(base: type) -> list[type]:
    return [base] + [t for sub in base.__subclasses__() for t in _subclasses(sub)]


_NODE_TYPES = tuple(_subclasses(ir.Expr) + _subclasses(ir.Stmt))


@functools.cache
def _handlers(cls: type) -> dict[type, Callable]:
    """The lowering method of each IR node type `cls` has one for (shared, never changed)."""
    return {t: getattr(cls, "_" + t.__name__) for t in _NODE_TYPES if hasattr(cls, "_" + t.__name__)}


def _as_cond(v: object) -> Cond:
    if isinstance(v, Cond):
        return v
    if isinstance(v, bool):
        return Cond((v,))
    raise TypeError(v)


def _bools_as_numbers(code: list[Inst], vreg: Callable[..., VReg]) -> list[Inst]:
    """The code with every read of a b register outside `if` reading a temporary that holds it as
    1.0 / 0.0, set at the top by static flow control (the module docstring says why); a b
    register whose only such read is one `cmp` gets a static if there instead."""
    readers: dict[Fixed, list[Inst]] = {}
    for inst in code:
        if inst.op is not Op.IF:
            for s in inst.srcs:
                if isinstance(s.reg, Fixed) and s.reg.file is File.CONSTBOOL:
                    readers.setdefault(s.reg, []).append(inst)
    if not readers:
        return code
    selects = {reg: insts[0] for reg, insts in readers.items() if len(insts) == 1 and _static_select(insts[0])}
    if selects:
        code = _selects_as_static_ifs(code, selects)
    temps: dict[Fixed, VReg] = {}
    for inst in code:
        if inst.op is Op.IF:
            continue
        for i, s in enumerate(inst.srcs):
            reg = s.reg
            if isinstance(reg, Fixed) and reg.file is File.CONSTBOOL and reg not in selects:
                if reg not in temps:
                    temps[reg] = vreg(1, home=True)  # a home: written on two paths, never moved or dropped
                inst.srcs[i] = Src(temps[reg], s.swz, s.neg, s.abs)
    if not temps:
        return code
    top: list[Inst] = []
    for reg, temp in temps.items():
        top += [Inst(Op.IF, None, [Src(reg)]), Inst(Op.MOV, Dst(temp, 1), [Src(Lit((1.0, 1.0, 1.0, 1.0)))]),
                Inst(Op.ELSE), Inst(Op.MOV, Dst(temp, 1), [Src(Lit((0.0, 0.0, 0.0, 0.0)))]), Inst(Op.ENDIF)]
    span = code[0].span if code else None
    for inst in top:
        inst.span = span
    return top + code


def _static_select(inst: Inst) -> bool:
    """Whether `inst` is a `cmp` choosing by a b register alone (its condition, nothing else)."""
    return inst.op is Op.CMP and isinstance(inst.dst.reg, VReg) and inst.dst.reg.size == len(_mask_lanes(inst)) \
        and all(not (isinstance(s.reg, Fixed) and s.reg.file is File.CONSTBOOL) for s in inst.srcs[1:])  # type: ignore[union-attr]


def _mask_lanes(inst: Inst) -> list[int]:
    return [k for k in range(4) if inst.dst.mask >> k & 1]  # type: ignore[union-attr]


def _selects_as_static_ifs(code: list[Inst], selects: dict[Fixed, Inst]) -> list[Inst]:
    """A b register's only read as a value, a `cmp d, ±|b|, x, y`, becomes `mov d, x / if b /
    mov d, y / endif`: 6 slots, where the 0/1 temporary (`if / mov / else / mov / endif`, 7)
    and the cmp (1) would take 8. The cmp's operand is b's 0/1 with its modifiers: false (0)
    always picks x, true (1) picks y only when negated."""
    out: list[Inst] = []
    chosen = {id(inst): reg for reg, inst in selects.items()}
    for inst in code:
        reg = chosen.get(id(inst))
        if reg is None:
            out.append(inst)
            continue
        dst = inst.dst
        assert dst is not None and isinstance(dst.reg, VReg)
        cond, when_false, when_true = inst.srcs
        dst.reg.home = True  # written on two paths: dead code and retargeting leave it whole
        out.append(Inst(Op.MOV, Dst(dst.reg, dst.mask), [when_false], span=inst.span))
        if cond.neg:
            out += [Inst(Op.IF, None, [Src(reg)], span=inst.span),
                    Inst(Op.MOV, Dst(dst.reg, dst.mask), [when_true], span=inst.span),
                    Inst(Op.ENDIF, span=inst.span)]
    return out


def _array_length(t: Type) -> int:
    n = 1
    while isinstance(t, ArrayType):
        n *= t.length
        t = t.element
    return n


def _converted(comps: Num, t: Type) -> Value:
    if isinstance(t, (ScalarType, VectorType)) and t.kind is ScalarKind.BOOL:
        # a bool in a float register holds 0 or 1, so "true" is "-b < 0": `cmp d, -c0.x, ...`
        # with no `abs` for ps_2_0's missing modifier, as fxc writes it (the DirectX SDK's MeshFromOBJ)
        return Cond(tuple(CondComp(negate(c), "lt") if isinstance(c, RegComp) and c.reg.file is File.CONST
                          else CondComp(c, "ne") for c in comps))
    return comps


def _registers(t: Type, bank: str, index: int, name: str, span: object) -> Value:
    """A uniform's value: the components of its registers (column k of a matrix in register k)."""
    if isinstance(t, ArrayType):
        step = register_count(t.element, bank)
        return Agg(tuple(_registers(t.element, bank, index + i * step, name, span) for i in range(t.length)))
    if isinstance(t, StructType):
        items = []
        for f in t.fields:
            items.append(_registers(f.type, bank, index, name, span))
            index += register_count(f.type, bank)
        return Agg(tuple(items))
    file = _BANKS[bank]
    if isinstance(t, MatrixType):
        rows, cols = shape(t)
        columns = [Fixed(file, index + c) for c in range(cols)]
        comps: Num = tuple([RegComp(columns[c], r) for r in range(rows) for c in range(cols)])
    else:
        reg = Fixed(file, index)  # one register object for its components (equal keys, found by identity)
        comps = tuple([RegComp(reg, k) for k in range(component_count(t))])
    return _converted(comps, t)


_BANKS = {"c": File.CONST, "i": File.CONSTINT, "b": File.CONSTBOOL}
