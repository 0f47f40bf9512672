"""The Direct3D 9 back end: a checked module becomes the `.ps` bytecode WPF and Silverlight load.

    shader = emit_d3d9(module, diags)      # D3D9Shader, or None after errors in diags
    shader.bytecode                        # the .ps file's bytes (ps_2_0 or ps_3_0)

Stages (one module each): lower*.py walks the IR into D3D9 instructions over virtual registers
(functions inlined, flow control flattened or kept, fxc's expansions of operators and
intrinsics); peephole.py cleans up; literals.py gives literals `def` registers; legalize.py
applies the read-port rules; regalloc.py assigns temporaries; ctab.py and encode.py write the
constant table and the tokens (through compiler/d3d9_bytecode.py, the one module that knows the
format); validate.py checks the result against the profile's rules. docs/d3d9-bytecode.md
describes all of it, with fxc's error messages for shaders that do not fit the profile.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

from ... import d3d9_bytecode as bc
from ... import ir
from ...diagnostics import Diagnostics
from ...front.check import register_count
from ...loops import UNROLL_LIMIT, loop_bounds
from .asm import File, Fixed, Inst, Op, VReg
from .builder import MAX_CODE, CodeTooLong
from .ctab import constant_table
from .encode import Declarations, encode, is_noop, physical_listing
from .legalize import legalize
from .literals import ConstantsExhausted, place_literals
from .lower import BackendError, Lowering
from .peephole import optimize
from .regalloc import AllocationError, allocate
from .validate import Report, validate

CREATOR = "Shazzam HLSL compiler (D3D9 back end)"
TEMPORARIES = {"ps_2_0": 12, "ps_3_0": 32}
CONSTANTS = {"ps_2_0": 32, "ps_3_0": 224}
LIMITS = {"ps_2_0": (64, 32), "ps_3_0": (512, None)}  # (arithmetic or all slots, texture slots)
E_INVALID_CODE = "SZ5614"  # the validator refuses what this back end wrote (a bug here, not the shader's)
UNROLLED_CODE = 4 * 512  # instructions before optimization past which unrolling cannot fit ps_3_0


@dataclass(frozen=True)
class D3D9Shader:
    """A compiled pixel shader and what it uses (`report`: the validator's counts and verdict)."""

    profile: str
    bytecode: bytes
    report: Report
    constants: int  # float constant registers used: uniforms read plus literal defs
    spans: tuple  # (span, instruction slots) for each instruction: where the slots come from
    _code: tuple = field(repr=False, compare=False)
    _defs: tuple = field(repr=False, compare=False)

    @cached_property
    def listing(self) -> str:
        """The instructions, allocated, in this back end's notation (for tests and debugging);
        written on demand: most compiles never read it."""
        return physical_listing(list(self._code), self.profile == "ps_3_0", list(self._defs))

    @property
    def arithmetic(self) -> int:
        return self.report.arithmetic

    @property
    def texture(self) -> int:
        return self.report.texture

    @property
    def temporaries(self) -> int:
        return self.report.temporaries


def emit_d3d9(module: ir.Module, diags: Diagnostics | None = None, creator: str = CREATOR,
              bounds: dict | None = None) -> D3D9Shader | None:
    """The module's pixel shader as D3D9 bytecode, or None (with the reason in `diags`) when the
    profile cannot express it: fxc's error where fxc has one (X5608 too many arithmetic slots,
    X5609 texture slots, X5426 dependent reads, X4505 temporaries, X5589 constants, X3535
    bitwise operators, X3511 loops that cannot unroll, ...). `bounds`: `loops.loop_bounds(module)`
    where the caller has it (the driver's `Compilation.bounds`), else searched here."""
    diags = diags if diags is not None else Diagnostics()
    bounds = loop_bounds(module) if bounds is None else bounds
    profile = "ps_3_0" if module.profile.startswith("ps_3") else "ps_2_0"
    sm3 = profile == "ps_3_0"
    span = module.entry.span if module.entry is not None else None
    if sm3:
        # Unrolled and flattened first (fxc's choice where it fits); past 512 slots, real loops.
        tried = Diagnostics()
        shader = _emit(module, bounds, tried, creator, profile, span, real_loops=False)
        if shader is not None or not any(d.code == "X5608" for d in tried):
            for d in tried:
                diags.add(d)
            return shader
        return _emit(module, bounds, diags, creator, profile, span, real_loops=True)
    return _emit(module, bounds, diags, creator, profile, span, real_loops=False)


def _emit(module: ir.Module, bounds: dict, diags: Diagnostics, creator: str, profile: str, span: object,
          real_loops: bool) -> D3D9Shader | None:
    sm3 = profile == "ps_3_0"
    try:
        # ps_3_0's unrolled try gives up at UNROLLED_CODE instructions: the peephole removes at most
        # 1.7x of them over the library, so this far past 512 real loops are the only way to fit,
        # and the rest of the unrolling (hundreds of milliseconds) is wasted.
        max_code = UNROLLED_CODE if sm3 and not real_loops else MAX_CODE
        # the retry past 512 slots is one "real flow control" lowering: rep loops and real ifs
        lowering = Lowering(module, bounds, UNROLL_LIMIT, real_loops, max_code, real_ifs=real_loops)
        try:
            lowering.run()
        except CodeTooLong:
            raise BackendError("X5608", f"compiled shader code uses too many instruction slots (more than {max_code} "
                               f"before optimization). Max. allowed by the target ({profile}) is "
                               f"{LIMITS[profile][0]}", span) from None
        for code, message, where in lowering.warnings:
            diags.warning(code, message, where if where is not None else span)  # type: ignore[arg-type]
        code = optimize(lowering.b.code, sm3)
        taken = _uniform_registers(module)
        limit = CONSTANTS[profile]
        top = max(taken, default=-1)
        # Above every uniform first, then the holes between them; last, as fxc (which gives
        # registers only to what the code reads, and trims an array to its last element read),
        # the registers of uniforms or array tails the code never reads: a `def` there hides
        # nothing the shader uses (the DirectX SDK's HDRLighting: a 16-offset array read to 9).
        read = _constants_read(code)
        free = ([r for r in range(top + 1, limit)] + [r for r in range(top + 1) if r not in taken]
                + [r for r in sorted(taken) if r not in read and r < limit])
        try:
            defs = place_literals(code, free, sm3)
        except ConstantsExhausted:
            raise BackendError("X5589", f"Invalid const register num: {limit}. Max allowed is {limit - 1}",
                               span) from None
        if sm3 and not real_loops and _least_slots(code) > LIMITS[profile][0]:
            # Past ps_3_0's slots already: legalize only adds copies and allocation only removes
            # movs, so the unrolled code cannot fit; emit_d3d9 lowers again with real loops.
            # Saves allocating, encoding and validating thousands of instructions.
            raise BackendError("X5608", f"compiled shader code uses too many instruction slots (at least "
                               f"{_least_slots(code)}). Max. allowed by the target ({profile}) is "
                               f"{LIMITS[profile][0]}", span)
        code = legalize(code, sm3, lambda size, aligned: lowering.b.vreg(size, aligned=aligned))
        try:
            allocate(code, sm3, TEMPORARIES[profile])
        except AllocationError:
            raise BackendError("X4505", "maximum temp register index exceeded", span) from None
        mov = Op.MOV
        code = [inst for inst in code if inst.op is not mov or not is_noop(inst, sm3)]  # (only a mov may be one)
        # the numbered registers the finished code reads, found once for the declarations, the
        # constant table and the count of constants, as (file, number): a Fixed's own hash is a
        # Python call, a pair's is not
        read = {(s.reg.file, s.reg.number) for inst in code for s in inst.srcs if s.reg.__class__ is Fixed}
        inputs = _read_inputs(read, list(lowering.inputs.values()), sm3, span)
    except BackendError as e:
        diags.error(e.code, e.message, e.span if e.span is not None else span)  # type: ignore[arg-type]
        return None
    decls = Declarations(defs=defs, defis=lowering.defis, inputs=inputs, samplers=dict(lowering.samplers))
    ctab = constant_table(module, profile, code, creator, defined={number for number, _ in defs},
                          read=read)
    tokens = encode(profile, code, decls, ctab)
    data = bc.pack_tokens(tokens)
    report = validate(data)
    refused = refusals(report, profile)
    if refused:
        for code, message in refused:
            diags.error(code, message, span)  # type: ignore[arg-type]
        return None
    constants = len({number for file, number in read if file is File.CONST} | {n for n, _ in defs})
    ops = bc.OPS
    spans = tuple([(inst.span, ops[inst.op].slots) for inst in code])  # (a list: a generator is slower)
    return D3D9Shader(profile, data, report, constants, spans, tuple(code), tuple(defs))


def _read_inputs(read: set[tuple[File, int]], inputs: list, sm3: bool, span: object) -> list:
    """The inputs the finished code reads (`read`: the numbered registers it reads), the ones to
    declare: an entry's input it never reads (a vertex shader's POSITION beside the texture
    coordinate, which the front end leaves out with SZ0503) gets no `dcl`, as in fxc's listings;
    ps_2_0 has no vPos or vFace to declare at all."""
    kept = [i for i in inputs if (i.reg.file, i.reg.number) in read]
    misc = next((i for i in kept if i.reg.file is File.MISC), None)
    if misc is not None and not sm3:  # the front end refuses such a read first (fxc's X4502)
        raise BackendError("X4502", f"invalid ps_2_0 input semantic '{misc.usage.upper()}'", span)
    return kept


def _least_slots(code: list[Inst]) -> int:
    """Slots the finished code will take at least: every instruction but a plain mov, which
    allocation may find to be a no-op (encode.is_noop)."""
    return sum(bc.OPS[inst.op].slots for inst in code if inst.op is not Op.MOV or inst.sat)


def refusals(report: Report, profile: str) -> list[tuple[str, str]]:
    """(code, message) for each reason not to ship the validated bytes: fxc's errors past the
    profile's limits, else the validator's first problem (E_INVALID_CODE), a bug of this back end:
    no .ps rather than one that Direct3D 9 and our reader refuse (a build warns: fxc may well compile
    the shader)."""
    refused = _over_limits(report, profile)
    if refused or report.ok:
        return refused
    return [(E_INVALID_CODE, f"the D3D9 back end wrote {profile} code that breaks the profile's rules "
                             f"({report.problems[0]}); no .ps written, use fxc")]


def _over_limits(report: Report, profile: str) -> list[tuple[str, str]]:
    """fxc's errors for a shader past the profile's instruction slots or dependent-read levels."""
    arithmetic_limit, texture_limit = LIMITS[profile]
    errors = []
    target = f"Max. allowed by the target ({profile}) is"
    if texture_limit is None:
        if report.arithmetic + report.texture > arithmetic_limit:
            errors.append(("X5608", "compiled shader code uses too many instruction slots "
                                    f"({report.arithmetic + report.texture}). {target} {arithmetic_limit}"))
        return errors
    if report.arithmetic > arithmetic_limit:
        errors.append(("X5608", f"compiled shader code uses too many arithmetic instruction slots "
                                f"({report.arithmetic}). {target} {arithmetic_limit}"))
    if report.texture > texture_limit:
        errors.append(("X5609", f"compiled shader code uses too many texture instruction slots "
                                f"({report.texture}). {target} {texture_limit}"))
    if report.dependent_order > 3:
        errors.append(("X5426", "Shader uses texture addressing operations in a dependency chain that is too "
                                f"complex for the target shader model ({profile}) to handle."))
    return errors


def _constants_read(code: list[Inst]) -> set[int]:
    """The float constant registers the code reads (no operand is relatively addressed here)."""
    const = File.CONST
    return {src.reg.number for inst in code for src in inst.srcs
            if src.reg.__class__ is Fixed and src.reg.file is const}  # (no isinstance call per operand)


def _uniform_registers(module: ir.Module) -> set[int]:
    taken: set[int] = set()
    for var in module.uniforms:
        reg = var.register
        if reg is None or reg.kind != "c":
            continue
        taken.update(range(reg.index, reg.index + register_count(var.type, "c")))
    return taken


__all__ = ["D3D9Shader", "emit_d3d9", "refusals", "CREATOR", "E_INVALID_CODE", "Inst", "VReg"]
