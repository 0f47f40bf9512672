"""A validator of ps_2_0 / ps_3_0 token streams: the rules Direct3D 9 checks when it creates a
pixel shader (and some wined3d does not check), from Microsoft's D3D9 assembly reference.

It reads bytes, not the writer's IR, so it checks what ships. Rules (each problem names the
instruction, counted from 0, and the rule):
- the stream: a pixel version token, whole instructions (lengths as the opcodes take), comments,
  the end token last; every opcode exists in the profile (no flow control in ps_2_0);
- setup: `def`/`defi`/`dcl` before the other instructions, each register declared once; inputs
  (t#, v#, vPos, vFace) and samplers declared before use, input components read inside the
  declared mask;
- registers: types per operand (texld writes r#, in ps_3_0 also oC# as fxc's listings do, reads
  its coordinate from r#/t# (ps_2_0) or r#/v# (ps_3_0), texkill takes r# or t#, outputs only as
  destinations, b# only as the condition of `if`/`callnz`, i# only as the count of `rep`/`loop`:
  no arithmetic reads them), numbers within the profile (r: 12 / 32, c: 32 / 224, t: 8, v: 2 / 10,
  s: 16, oC: 4, i and b: 16 in ps_3_0); temporaries read only where written before;
- modifiers: ps_2_0 sources take only negation, ps_3_0 also abs; no modifiers on texture-read
  and texkill operands; no shift modifiers; `_sat` only on arithmetic;
- swizzles: ps_2_0 allows .xyzw, .xxxx-.wwww, .yzxw, .zxyw, .wzyx only; rcp, rsq, exp, log, pow,
  dp2add's third and sincos's first source need a replicate; ps_2_0 texture reads take none;
- read ports: one constant register per instruction (ps_2_0: read at most twice; sincos's two
  constants excepted), ps_2_0 one input register (t# or v#, once), ps_3_0 one v#, three r#;
- special instructions: sincos writes .x, .y or .xy of a temporary (ps_2_0: its constants are
  D3DSINCOSCONST1/2 in two distinct registers); nrm and crs do not write a register they read;
  ps_2_0 texld writes .xyzw;
- outputs: ps_2_0 writes oC# only with a mov of a whole unswizzled, unmodified register, once
  each, oC0 always, oC1..3 only after the lower ones; ps_3_0 writes them outside dynamic flow
  control;
- flow control (ps_3_0): if/else/endif, rep/endrep, loop/endloop and break nest properly (loops
  at most 4 deep); no gradient instruction (texld, texldb, texldp, dsx, dsy) inside dynamic flow
  control (if_comp / break_comp on shader values);
- limits: ps_2_0 64 arithmetic and 32 texture instruction slots and at most third-order
  dependent texture reads (a read is first-order when its coordinate is an r#, or it writes an r#
  already written; order n + 1 when the coordinate components it reads, or any component of the
  register it writes, depend on an order-n read);
  ps_3_0 512 slots.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

from ... import d3d9_bytecode as bc
from .builder import PS2_SWIZZLES

RT = bc.RegType
SCALAR_SOURCE_OPS = {bc.Op.RCP, bc.Op.RSQ, bc.Op.EXP, bc.Op.LOG, bc.Op.POW}
TEXTURE_OPS = {bc.Op.TEX, bc.Op.TEXLDL, bc.Op.TEXLDD}
GRADIENT_OPS = {bc.Op.TEX, bc.Op.DSX, bc.Op.DSY}
SETUP_OPS = {bc.Op.DEF, bc.Op.DEFI, bc.Op.DEFB, bc.Op.DCL}
NO_SAT_OPS = TEXTURE_OPS | {bc.Op.TEXKILL} | SETUP_OPS
FLOW_OPS = {op for op, info in bc.OPS.items() if info.flow}
MAX_IF_DEPTH = 24  # ps_3_0's static and dynamic nesting limits (if b#; if_comp and if pred)
# Register-type sets, built once: every operand of every shader is checked against them.
READABLE = frozenset({RT.TEMP, RT.CONST, RT.TEXTURE, RT.INPUT, RT.SAMPLER, RT.CONSTINT, RT.CONSTBOOL, RT.MISCTYPE,
                      RT.LOOP})
WRITABLE = frozenset({RT.TEMP, RT.COLOROUT, RT.DEPTHOUT})
DECLARED_INPUTS = frozenset({RT.TEXTURE, RT.INPUT, RT.MISCTYPE})
KILLABLE = frozenset({RT.TEMP, RT.TEXTURE})
COORDINATES = {True: frozenset({RT.TEMP, RT.INPUT}), False: frozenset({RT.TEMP, RT.TEXTURE})}  # by sm3
REPLICATE_SOURCES = frozenset({(bc.Op.DP2ADD, 2), (bc.Op.SINCOS, 0)})  # besides every source of SCALAR_SOURCE_OPS
# The only readers of the bool and integer constants: flow control (the D3D9 reference's source
# register tables; an arithmetic instruction reading b0 is refused by the runtime and our reader).
FLOW_READERS = {RT.CONSTBOOL: (bc.Op.IF, bc.Op.CALLNZ), RT.CONSTINT: (bc.Op.REP, bc.Op.LOOP)}
SPECIAL_OPS = TEXTURE_OPS | {bc.Op.SINCOS, bc.Op.NRM, bc.Op.CRS}  # those `special` has rules for
_PS2_SWIZZLE_SET = frozenset(PS2_SWIZZLES)
_IDENTITY = (0, 1, 2, 3)
# Bound once for the checks of every instruction: an enum member read off its class is an attribute call.
_TEMP, _SAMPLER, _TEXKILL = RT.TEMP, RT.SAMPLER, bc.Op.TEXKILL
SATURATE = int(bc.ResultModifier.SATURATE)
CENTROID = int(bc.ResultModifier.CENTROID)


@dataclass
class Report:
    profile: str | None
    problems: list[str] = field(default_factory=list)
    arithmetic: int = 0
    texture: int = 0
    temporaries: int = 0
    dependent_order: int = -1  # highest texture-read order; -1 when the shader reads no texture

    @property
    def ok(self) -> bool:
        return not self.problems


# An instruction as _decode finds it: (its index, counted from 0; its opcode; its tokens, instruction
# token first). A plain tuple, not an object: the tokens are all the checks need (the plans,
# _plan, decode and check them once for any shader), and one is made for every instruction.
_Inst = tuple  # tuple[int, bc.Op, tuple[int, ...]]


def validate(data: bytes) -> Report:
    tokens = bc.unpack_tokens(data)
    report = Report(bc.profile_of(tokens[0]) if tokens else None)
    if len(data) % 4:
        report.problems.append("the data is not a whole number of DWORDs")
    if report.profile not in ("ps_2_0", "ps_3_0"):
        report.problems.append(f"version token {tokens[0]:#010x} is not ps_2_0 or ps_3_0" if tokens else "empty")
        return report
    insts = _decode(tuple(tokens), report)  # a tuple: its slices, each instruction's key, are tuples
    if insts is not None:
        _Checker(report, insts).run()
    return report


def _decode(tokens: tuple[int, ...], report: Report) -> list[_Inst] | None:
    out: list[_Inst] = []
    at = 1
    ended = False
    while at < len(tokens):
        token = tokens[at]
        op = token & 0xFFFF
        if op == 0xFFFF:
            ended = at == len(tokens) - 1
            if not ended:
                report.problems.append("tokens after the end token")
            break
        if op == bc.COMMENT_OPCODE:
            at += 1 + ((token >> 16) & 0x7FFF)
            continue
        # the instruction token's fields (bc.decode_instruction's), without an object per instruction
        length = (token >> 24) & 0xF
        end = at + 1 + length
        if end > len(tokens):
            report.problems.append(f"instruction at token {at} runs past the end")
            return None
        code = _OPCODES.get(op)
        if code is None:
            report.problems.append(f"#{len(out)}: unknown opcode {op}")
            return None
        info = bc.OPS.get(code)
        if info is None:
            report.problems.append(f"#{len(out)}: opcode {code.name} is not a pixel shader 2/3 instruction")
            return None
        index = len(out)
        out.append((index, code, tokens[at:end]))
        if token & bc.INSTRUCTION_PREDICATED:
            report.problems.append(f"#{index}: predication is not used by this writer")
        at += 1 + length
    if not ended:
        report.problems.append("no end token")
    return out


_OPCODES = {int(op): op for op in bc.Op}  # an enum call per instruction is slow
_MASK_COMPS = tuple(tuple(k for k in range(4) if mask >> k & 1) for mask in range(16))


def _mask_comps(mask: int) -> tuple[int, ...]:
    return _MASK_COMPS[mask & 0xF]


def _register_limits(sm3: bool) -> dict[int, int]:
    return {RT.TEMP: 32 if sm3 else 12, RT.CONST: 224 if sm3 else 32, RT.TEXTURE: 0 if sm3 else 8,
            RT.INPUT: 10 if sm3 else 2, RT.SAMPLER: 16, RT.COLOROUT: 4, RT.CONSTINT: 16 if sm3 else 0,
            RT.CONSTBOOL: 16 if sm3 else 0, RT.MISCTYPE: 2 if sm3 else 0, RT.DEPTHOUT: 1,
            RT.LOOP: 1 if sm3 else 0}


_LIMITS = {sm3: _register_limits(sm3) for sm3 in (False, True)}
_MODIFIERS = {False: frozenset({0, bc.SourceModifier.NEG}),
              True: frozenset({0, bc.SourceModifier.NEG, bc.SourceModifier.ABS, bc.SourceModifier.ABSNEG})}
# The lanes each source of an instruction reads, where they depend on the opcode alone (texture
# reads depend on the sampler; component-wise instructions on the write mask): opcode -> per source.
_FIXED_LANES: dict[bc.Op, tuple[tuple[int, ...], ...]] = {
    **{op: ((0,), (0,)) for op in SCALAR_SOURCE_OPS},
    bc.Op.DP3: ((0, 1, 2),) * 2, bc.Op.CRS: ((0, 1, 2),) * 2, bc.Op.DP4: ((0, 1, 2, 3),) * 2,
    bc.Op.DP2ADD: ((0, 1), (0, 1), (0,)), bc.Op.SINCOS: ((0,), (0, 1, 2, 3), (0, 1, 2, 3)),
    bc.Op.NRM: ((0, 1, 2),), bc.Op.TEXKILL: ((0, 1, 2),),
    **{op: ((0,), (0,)) for op in (bc.Op.IFC, bc.Op.BREAKC, bc.Op.IF, bc.Op.REP, bc.Op.LOOP, bc.Op.BREAKP)},
}


class _Checker:
    def __init__(self, report: Report, insts: list[_Inst]) -> None:
        self.r = report
        self.insts = insts
        self.sm3 = report.profile == "ps_3_0"
        self.declared: dict[tuple[int, int], int] = {}  # (type, number) -> mask / texture type
        self.defined: set[tuple[int, int]] = set()
        self.const_values: dict[int, tuple[int, ...]] = {}
        self.written: dict[int, int] = {}  # temp -> components written so far (mask)
        self.max_temp = -1
        self.limits = _LIMITS[self.sm3]

    def problem(self, inst: _Inst, text: str) -> None:
        self.r.problems.append(f"#{inst[0]} {bc.OPS[inst[1]].mnemonic}: {text}")

    # ------------------------------------------------------------------ limits per profile
    def limit(self, kind: int) -> int:
        return self.limits.get(kind, 0)

    def run(self) -> None:
        setup_done = False
        flow: list[tuple[bc.Op, bool]] = []  # open blocks: (opcode, dynamic)
        outputs: dict[int, int] = {}
        deps: dict[tuple[int, int], int] = {}  # (temp, component) -> order of the texture reads it depends on
        profile = "ps_3_0" if self.sm3 else "ps_2_0"
        report = self.r
        for inst in self.insts:
            op = inst[1]
            info = bc.OPS[op]
            if profile not in info.profiles:
                self.problem(inst, f"not available in {profile}")
                continue
            if op in SETUP_OPS:
                if setup_done:
                    self.problem(inst, "declarations and definitions must come before the instructions")
                self.setup(inst)
                continue
            setup_done = True
            if info.texture:  # the slots it takes (inline: once per instruction of every shader)
                report.texture += info.slots
            else:
                report.arithmetic += info.slots
            key = inst[2]
            # a texture read's lanes depend on its sampler's declared type: part of what its plan is for
            texture = (self.declared.get((_SAMPLER, key[3] & 0x7FF), 2)  # the sampler's number
                       if op in TEXTURE_OPS and len(key) > 3 else 2)
            plan = _plan(key, self.sm3, texture)
            dynamic = bool(flow) and any(d for _, d in flow)
            if op in FLOW_OPS:
                self.flow(inst, plan.srcs, flow, dynamic)
            if op in GRADIENT_OPS and dynamic:
                self.problem(inst, "a gradient instruction inside dynamic flow control")
            dst = plan.dst
            rewrites = dst is not None and dst.kind == _TEMP and dst.number in self.written
            self.steps(inst, plan, outputs, dynamic)
            if op in TEXTURE_OPS or report.dependent_order >= 0:
                # before the first texture read every value is of order -1, what `deps` holds for
                # anything it has no entry for: nothing to track
                self.dependency(op, plan, deps, rewrites)
        if flow:
            self.r.problems.append("flow control left open at the end")
        if not self.sm3:
            if 0 not in outputs:
                self.r.problems.append("oC0 is never written (ps_2_0 must write it)")
            for k in outputs:
                if any(j not in outputs for j in range(k)):
                    self.r.problems.append(f"oC{k} is written but a lower oC# is not")
        self.r.temporaries = self.max_temp + 1
        if not self.sm3:
            if self.r.arithmetic > 64:
                self.r.problems.append(f"{self.r.arithmetic} arithmetic instruction slots, more than ps_2_0's 64")
            if self.r.texture > 32:
                self.r.problems.append(f"{self.r.texture} texture instruction slots, more than ps_2_0's 32")
            if self.r.dependent_order > 3:
                self.r.problems.append(f"texture reads of dependency order {self.r.dependent_order}, "
                                       "more than ps_2_0's third order")
        elif self.r.arithmetic + self.r.texture > 512:
            self.r.problems.append(f"{self.r.arithmetic + self.r.texture} instruction slots, more than ps_3_0's 512")

    # ------------------------------------------------------------------ setup
    def setup(self, inst: _Inst) -> None:
        params = inst[2][1:]
        if inst[1] is bc.Op.DCL:  # dcl usage-or-texture, register
            reg, extra = bc.decode_destination(params[1]), params[:1]
        else:  # def register, values
            reg, extra = bc.decode_destination(params[0]), params[1:]
        key = (reg.kind, reg.number)
        if inst[1] is bc.Op.DCL:
            if key in self.declared:
                self.problem(inst, f"{bc.register_name(*key)} declared twice")
            if reg.number >= self.limit(reg.kind):
                self.problem(inst, f"{bc.register_name(*key)} does not exist in this profile")
            if reg.kind == RT.SAMPLER:
                texture = bc.decode_sampler_texture(extra[0])
                if texture not in (2, 3, 4):
                    self.problem(inst, f"sampler texture type {texture}")
                self.declared[key] = texture
            elif reg.kind in (RT.TEXTURE, RT.INPUT, RT.MISCTYPE):
                self.declared[key] = reg.mask
                usage, _ = bc.decode_usage(extra[0])
                if not self.sm3 and usage != 0:
                    self.problem(inst, "ps_2_0 declarations carry no usage")
                if reg.kind == RT.MISCTYPE and reg.number == bc.MISC_VPOS and reg.mask not in (1, 2, 3):
                    self.problem(inst, "vPos must be declared .x, .y or .xy")
            else:
                self.problem(inst, f"{bc.register_name(*key)} cannot be declared")
            return
        if key in self.defined:
            self.problem(inst, f"{bc.register_name(*key)} defined twice")
        self.defined.add(key)
        if reg.number >= self.limit(reg.kind):
            self.problem(inst, f"{bc.register_name(*key)} does not exist in this profile")
        if reg.kind == RT.CONST:
            self.const_values[reg.number] = tuple(extra)

    # ------------------------------------------------------------------ flow control
    def flow(self, inst: _Inst, srcs: tuple[bc.Parameter, ...], flow: list, dynamic: bool) -> None:
        op = inst[1]
        if op in (bc.Op.IF, bc.Op.IFC):
            if sum(1 for o, _ in flow if o in (bc.Op.IF, bc.Op.IFC)) >= MAX_IF_DEPTH:
                self.problem(inst, f"if blocks nested deeper than {MAX_IF_DEPTH}")
            flow.append((op, op is bc.Op.IFC or (bool(srcs) and srcs[0].kind != RT.CONSTBOOL)))
        elif op is bc.Op.ELSE:
            if not flow or flow[-1][0] not in (bc.Op.IF, bc.Op.IFC):
                self.problem(inst, "else without if")
        elif op is bc.Op.ENDIF:
            if not flow or flow[-1][0] not in (bc.Op.IF, bc.Op.IFC):
                self.problem(inst, "endif without if")
            else:
                flow.pop()
        elif op in (bc.Op.REP, bc.Op.LOOP):
            if sum(1 for o, _ in flow if o in (bc.Op.REP, bc.Op.LOOP)) >= 4:
                self.problem(inst, "loops nested deeper than 4")
            flow.append((op, False))
        elif op in (bc.Op.ENDREP, bc.Op.ENDLOOP):
            want = bc.Op.REP if op is bc.Op.ENDREP else bc.Op.LOOP
            if not flow or flow[-1][0] is not want:
                self.problem(inst, f"{bc.OPS[op].mnemonic} without {bc.OPS[want].mnemonic}")
            else:
                flow.pop()
        elif op in (bc.Op.BREAK, bc.Op.BREAKC, bc.Op.BREAKP):
            loops = [i for i, (o, _) in enumerate(flow) if o in (bc.Op.REP, bc.Op.LOOP)]
            if not loops:
                self.problem(inst, "break outside a loop")
            elif op is not bc.Op.BREAK:
                index = loops[-1]
                flow[index] = (flow[index][0], True)  # a data-dependent break makes the loop dynamic

    # ------------------------------------------------------------------ operands
    def steps(self, inst: _Inst, plan: _Plan, outputs: dict[int, int], dynamic: bool) -> None:
        """An instruction's plan (_plan): its problems found from its tokens alone, in their order
        among the checks of what came before (declarations, writes, outputs), which run here."""
        for step in plan.steps:
            if step.__class__ is str:
                self.problem(inst, step)
                continue
            what = step[0]
            if what is _READ:
                src = plan.srcs[step[1]]
                if src.kind == _TEMP:  # a temporary (most reads) is checked here, without a call
                    number = src.number
                    if number > self.max_temp:
                        self.max_temp = number
                    if step[2] & ~self.written.get(number, 0):
                        self.problem(inst, f"{bc.register_name(src.kind, number)}: reads a component never written before")
                else:
                    self.source(inst, plan.srcs, step[1], step[2])
            elif what is _WRITE_TEMP:
                number = step[1]
                if number > self.max_temp:
                    self.max_temp = number
                self.written[number] = self.written.get(number, 0) | step[2]
            elif what is _WRITE_OUTSIDE:
                if dynamic:
                    self.problem(inst, f"{step[1]} written inside dynamic flow control")
            else:  # _WRITE_OUTPUT: (what, name, number, mask)
                _, name, number, mask = step
                if not self.sm3 and number in outputs:
                    self.problem(inst, f"{name} written twice")
                outputs[number] = outputs.get(number, 0) | mask

    def source(self, inst: _Inst, srcs: tuple[bc.Parameter, ...], index: int, comps: int) -> None:
        """The rules of a source operand that depend on what came before it (`comps`: the
        components it reads, as a mask); _operand_rules has the others, and `steps` those of a
        temporary (read before it is written)."""
        src = srcs[index]
        kind = src.kind
        number = src.number
        if kind == _SAMPLER:
            if (kind, number) not in self.declared:
                self.problem(inst, f"{bc.register_name(kind, number)} is not declared")
        elif kind in DECLARED_INPUTS:
            mask = self.declared.get((kind, number))
            if mask is None:
                self.problem(inst, f"{bc.register_name(kind, number)} is not declared")
            elif comps & ~mask:
                self.problem(inst, f"{bc.register_name(kind, number)}: reads components it was not declared with")
        else:  # ps_2_0 sincos's constants (_plan asks only for them)
            want = _SINCOS_CONST1 if index == 1 else _SINCOS_CONST2
            have_values = self.const_values.get(number)
            if have_values is None or tuple(bc.token_float(t) for t in have_values) != want or src.swizzle != _IDENTITY:
                self.problem(inst, f"{bc.register_name(kind, number)} does not hold D3DSINCOSCONST{index}")

    def dependency(self, op: bc.Op, plan: _Plan, deps: dict[tuple[int, int], int], rewrites: bool) -> None:
        """Dependent texture read orders, by texld's definition in the D3D9 reference, tracked per
        component of each temporary: a read's order comes from the components its coordinate
        lanes read, and a destination register written before counts whole."""
        if op is _TEXKILL:
            return
        dst, srcs, lanes = plan.dst, plan.srcs, plan.lanes
        if op in TEXTURE_OPS:
            order = 0
            if srcs[0].kind == _TEMP:
                order = max(1, _level(deps, srcs[0], lanes[0]) + 1)
            if rewrites:  # the texld writes a temporary written before
                order = max(order, 1, max(deps.get((dst.number, k), -1) for k in range(4)) + 1)
            self.r.dependent_order = max(self.r.dependent_order, order)
            if dst is not None and dst.kind == _TEMP:
                for k in _mask_comps(dst.mask):
                    deps[(dst.number, k)] = order
            return
        if dst is not None and dst.kind == _TEMP:  # (run calls this only after a texture read)
            value = -1
            for src, reads in zip(srcs, lanes, strict=True):
                value = max(value, _level(deps, src, reads))
            for k in _mask_comps(dst.mask):
                deps[(dst.number, k)] = value


# D3DSINCOSCONST1/2 as the float32 values a def must hold (made once, not at each read of a sincos)
_SINCOS_CONST1 = tuple(bc.token_float(bc.float_token(v)) for v in bc.SINCOS_CONST1)
_SINCOS_CONST2 = tuple(bc.token_float(bc.float_token(v)) for v in bc.SINCOS_CONST2)
_READ, _WRITE_TEMP, _WRITE_OUTSIDE, _WRITE_OUTPUT = "read", "write a temporary", "write outside", "write an output"
_STATEFUL_READS = frozenset({RT.SAMPLER, RT.TEMP}) | DECLARED_INPUTS  # (and ps_2_0 sincos's constants)


@dataclass(frozen=True, slots=True)
class _Plan:
    """An instruction decoded and checked from its tokens alone (the same in any shader): its
    operands, the lanes it reads of each source, and `steps`, in the order of the checks: the
    problems found (strings) and, between them, the checks of what came before it that
    _Checker.steps runs: (_READ, source index, components read as a mask), (_WRITE_TEMP,
    number, mask), (_WRITE_OUTSIDE, name), (_WRITE_OUTPUT, name, number, mask)."""

    dst: bc.Parameter | None
    srcs: tuple[bc.Parameter, ...]
    lanes: tuple[tuple[int, ...], ...]
    steps: tuple


# Remembered: a shader is mostly instructions met before (over the library in order, three in four
# are), and the plan is most of the validator's work; the parts that depend on the shader so far
# stay in _Checker.
@functools.lru_cache(maxsize=8192)
def _plan(key: tuple[int, ...], sm3: bool, texture: int) -> _Plan:
    """The plan of an instruction of these tokens (instruction token first) in this profile;
    `texture`: the declared texture type of a texture read's sampler."""
    token, params = key[0], key[1:]
    op = _OPCODES[token & 0xFFFF]
    controls = (token >> 16) & 0xFF
    if op is bc.Op.TEXKILL:
        dst, srcs = None, (bc.decode_destination(params[0]),)
    else:
        has_dst = bc.OPS[op].dst
        dst = bc.decode_destination(params[0]) if has_dst else None
        srcs = tuple(bc.decode_source(p) for p in params[has_dst:])
    lanes = _read_lanes(op, controls, dst, len(srcs), texture)
    steps: list = []
    for i, src in enumerate(srcs):
        before, comps, after = _operand_rules(op, i, src, lanes[i], sm3)
        steps += before
        if comps is not None and (src.kind in _STATEFUL_READS
                                  or (i > 0 and op is bc.Op.SINCOS and src.kind == RT.CONST and not sm3)):
            steps.append((_READ, i, comps))
        steps += after
    if len(srcs) > 1:  # every read-port rule needs two sources or more
        steps += _port_rules(op, srcs, sm3)
    if op in SPECIAL_OPS:
        steps += _special_rules(op, dst, srcs, sm3)
    if dst is not None:
        steps += _destination_steps(op, dst, srcs, sm3)
    return _Plan(dst, srcs, lanes, tuple(steps))


def _operand_rules(op: bc.Op, index: int, src: bc.Parameter, reads: tuple[int, ...],
                   sm3: bool) -> tuple[list[str], int | None, list[str]]:
    """The rules of a source operand that depend on it, the opcode, its place and the profile
    alone: (problems before the rules that depend on the shader so far, the components it reads
    as a mask or None where the checks stop there, problems after them)."""
    kind = src.kind
    number = src.number
    name = bc.register_name(kind, number)
    before: list[str] = []
    if kind not in READABLE:
        return [f"{name} cannot be read"], None, []
    if number >= _LIMITS[sm3].get(kind, 0):
        before.append(f"{name} does not exist in this profile")
    readers = FLOW_READERS.get(kind)
    if readers is not None and op not in readers:
        names = ", ".join(bc.OPS[o].mnemonic for o in readers)
        before.append(f"{name} is read only by flow control ({names})")
        return before, None, []
    if src.relative:
        before.append(f"{name}: relative addressing is not used by pixel shaders here")
    mod = src.modifier
    texkill = op is bc.Op.TEXKILL
    texture = op in TEXTURE_OPS
    if texkill:
        if kind not in KILLABLE:
            before.append("texkill takes r# or t#")
    elif mod not in _MODIFIERS[sm3]:
        before.append(f"{name}: source modifier {mod} is not allowed in this profile")
    if texture and mod != 0:
        before.append(f"{name}: texture reads take no source modifier")
    swz = src.swizzle if not texkill else _IDENTITY
    after: list[str] = []
    if kind == RT.SAMPLER:
        if not (texture and index == 1):
            before.append("a sampler read outside a texture instruction")
        if not sm3 and swz != _IDENTITY:
            after.append(f"{name}: ps_2_0 texture reads take no swizzle")
        return before, 0, after
    comps = 0  # the components read, as a mask
    for lane in reads:
        comps |= 1 << swz[lane]
    # swizzles
    if op in SCALAR_SOURCE_OPS or (op, index) in REPLICATE_SOURCES:
        if not swz[0] == swz[1] == swz[2] == swz[3]:
            after.append(f"{name}: needs a replicate swizzle")
    elif not sm3:
        if texture and index == 0 and swz != _IDENTITY:
            after.append(f"{name}: ps_2_0 texture reads take no swizzle")
        elif swz not in _PS2_SWIZZLE_SET:
            after.append(f"{name}: swizzle .{''.join('xyzw'[c] for c in swz)} is not a ps_2_0 swizzle")
    if op is bc.Op.CRS and swz != _IDENTITY:
        after.append("crs takes unswizzled sources")
    if texture and index == 0 and kind not in COORDINATES[sm3]:
        after.append(f"{name}: texture coordinates come from r# or {'v#' if sm3 else 't#'}")
    return before, comps, after


def _read_lanes(op: bc.Op, controls: int, dst: bc.Parameter | None, count: int,
                texture: int) -> tuple[tuple[int, ...], ...]:
    """The lanes an instruction reads of each of its `count` sources (`texture`: a texture
    read's sampler's declared type)."""
    fixed = _FIXED_LANES.get(op)
    if fixed is not None:
        return tuple(fixed[index] if index < len(fixed) else fixed[-1] for index in range(count))
    if op in TEXTURE_OPS:
        lanes = (0, 1) if texture == 2 else (0, 1, 2)
        if op is bc.Op.TEXLDL or (op is bc.Op.TEX and controls in (bc.TEXLD_PROJECT, bc.TEXLD_BIAS)):
            lanes = lanes + (3,)
        return tuple(lanes if index != 1 else _IDENTITY for index in range(count))
    # component-wise: every source is read in the lanes the destination writes
    return (_mask_comps(dst.mask) if dst is not None else _IDENTITY,) * count


def _port_rules(op: bc.Op, srcs: tuple[bc.Parameter, ...], sm3: bool) -> list[str]:
    srcs = srcs if not (op is bc.Op.SINCOS and not sm3) else srcs[:1]
    const, temp, texture, v = RT.CONST, RT.TEMP, RT.TEXTURE, RT.INPUT
    # one pass over the sources gathers what every read-port rule counts
    consts: list[int] = []
    inputs: list[tuple[int, int]] = []
    temps: set[int] = set()
    for s in srcs:
        kind = s.kind
        if kind == const:
            consts.append(s.number)
        elif kind == temp:
            temps.add(s.number)
        elif kind in (texture, v):
            inputs.append((kind, s.number))
    out = []
    if len(consts) > 1 and len(set(consts)) > 1:
        out.append("reads more than one constant register")
    if not sm3 and len(consts) > 2:
        out.append("reads a constant register more than twice")
    if not sm3 and len(inputs) > 1:
        out.append("reads more than one input register")
    if sm3 and len(inputs) > 1 and len(set(i for i in inputs if i[0] == v)) > 1:
        out.append("reads more than one v# register")
    if len(temps) > 3:
        out.append("reads more than three temporaries")
    return out


def _special_rules(op: bc.Op, dst: bc.Parameter | None, srcs: tuple[bc.Parameter, ...], sm3: bool) -> list[str]:
    out = []
    if op is bc.Op.SINCOS and dst is not None:
        if dst.kind != RT.TEMP or dst.mask not in (1, 2, 3):
            out.append("sincos writes .x, .y or .xy of a temporary")
        if not sm3 and len({(s.kind, s.number) for s in srcs[1:]}) != 2:
            out.append("sincos needs two different constant registers")
        if any(s.kind == RT.TEMP and s.number == dst.number for s in srcs[:1]):
            out.append("sincos writes the register it reads")
    if op in (bc.Op.NRM, bc.Op.CRS) and dst is not None:
        if dst.kind != RT.TEMP:
            out.append(f"{bc.OPS[op].mnemonic} writes a temporary")
        if any(s.kind == RT.TEMP and s.number == dst.number for s in srcs):
            out.append(f"{bc.OPS[op].mnemonic} writes the register it reads")
        if op is bc.Op.CRS and dst.mask not in (1, 2, 4, 3, 5, 6, 7):
            out.append("crs writes a subset of .xyz")
    if op in TEXTURE_OPS and dst is not None:
        # ps_3_0 texld may write an output: fxc's own listings do (`texld oC0, v0, s0`)
        if dst.kind != RT.TEMP and not (sm3 and dst.kind == RT.COLOROUT):
            out.append("texture reads write a temporary" + (" or oC#" if sm3 else ""))
        if not sm3 and dst.mask != 0xF:
            out.append("ps_2_0 texture reads write .xyzw")
    if op is bc.Op.SINCOS and sm3 and len(srcs) != 1:
        out.append("ps_3_0 sincos takes one source")
    return out


def _destination_steps(op: bc.Op, dst: bc.Parameter, srcs: tuple[bc.Parameter, ...], sm3: bool) -> list:
    """The destination's part of a plan (see _Plan)."""
    name = bc.register_name(dst.kind, dst.number)
    if dst.kind not in WRITABLE:
        return [f"{name} cannot be written"]
    out: list = []
    if dst.number >= _LIMITS[sm3].get(dst.kind, 0):
        out.append(f"{name} does not exist in this profile")
    if dst.shift:
        out.append("shift modifiers do not exist in ps_2_0 and up")
    if dst.modifiers & SATURATE and op in NO_SAT_OPS:
        out.append("_sat on a texture instruction")
    if dst.modifiers & CENTROID:
        out.append("centroid on an instruction result")
    if dst.mask == 0:
        out.append("an empty write mask")
    if dst.kind == RT.TEMP:
        out.append((_WRITE_TEMP, dst.number, dst.mask))
        return out
    out.append((_WRITE_OUTSIDE, name))
    if not sm3:
        src = srcs[0] if srcs else None
        if op is not bc.Op.MOV:
            out.append(f"ps_2_0 writes {name} only with mov")
        elif dst.kind == RT.COLOROUT and (dst.mask != 0xF or dst.modifiers or src is None
                                          or src.swizzle != (0, 1, 2, 3) or src.modifier):
            out.append(f"ps_2_0 writes {name} whole, from an unswizzled, unmodified register")
    if dst.kind == RT.COLOROUT:
        out.append((_WRITE_OUTPUT, name, dst.number, dst.mask))
    return out


def _level(deps: dict[tuple[int, int], int], src: bc.Parameter, lanes: tuple[int, ...]) -> int:
    """The highest texture-read order among the components `src` reads in `lanes`; -1 for none."""
    if src.kind != _TEMP:
        return -1
    number, swizzle = src.number, src.swizzle
    best = -1
    for lane in lanes:
        order = deps.get((number, swizzle[lane]), -1)
        if order > best:
            best = order
    return best
