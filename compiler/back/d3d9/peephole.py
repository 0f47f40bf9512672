"""Clean-up passes over the virtual-register code, before registers are allocated.

- dead code: an instruction whose written components nobody reads goes (its operands' other
  readers stay); a write mask keeps only the components read later;
- retargeting: `op t; mov d.m, t` with t read nowhere else writes d.m directly (results land in
  the register that gathers them, `float4(rgb * 2, a)` needs no extra mov; in ps_3_0 the last
  instruction writes oC0 itself); in ps_3_0 an output copied from a temporary gathered piece by
  piece takes every piece directly (`mul oC0.xyz, ...; mov oC0.w, ...`, even `texld oC0`), as
  fxc writes it (ps_2_0 writes oC# only with a mov of a whole register: _output_pieces);
- mad fusion: `mul t, a, b; add d, t, c` with t read only there is `mad d, a, b, c`;
- saturation: `mov_sat d, t` after t's only computation puts _sat on it;
- literal mads: `mov d.a, v0.x; mov d.b, (1, 2)` (a vector of an input register's components and
  literals) is one `mad d.ab, v0.x, (1, 0, 0), (0, 1, 2)`, as fxc writes `float4(t.x, 0, 1, t.y)`.
Folding, simplification and common subexpressions happen as code is written (builder.py).
"""

from __future__ import annotations

from collections import Counter

from ... import d3d9_bytecode as bc
from .asm import (
    COMPONENTWISE_OPS,
    FLOW_OPS,
    INVERSE_COMPARISON,
    POSITIONAL_RESULT_OPS,
    SATURABLE_OPS,
    SCALAR_OPS,
    TEXTURE_READ_OPS,
    Dst,
    File,
    Fixed,
    Inst,
    Lanes,
    Lit,
    Op,
    Src,
    VReg,
    has_side_effect,
    lanes_of,
    lanes_reader,
    mask_components,
    read_components,
    src_lanes,
)
from .builder import PS2_SWIZZLES, legal_swizzle
from .regalloc import reads

_SHRINKABLE = COMPONENTWISE_OPS | SCALAR_OPS | {Op.DP3, Op.DP4, Op.DP2ADD, Op.SINCOS}
# Opcodes the passes test every instruction against, bound once: reading an enum member off its
# class (Op.ADD) is several times slower than reading a module name.
_ADD, _MUL, _MOV, _DP3, _NRM = Op.ADD, Op.MUL, Op.MOV, Op.DP3, Op.NRM


# What fuse_mad and retarget leave where they removed an instruction: positions stay put, so that
# one _index serves every round (see optimize); no pass sees it as anything (no operands, no flow).
_GONE = Inst(Op.NOP)


def optimize(code: list[Inst], sm3: bool) -> list[Inst]:
    code, trimmed = _dead_code(code)
    if sm3:  # only ps_3_0 has homes (its real loops and ifs, its bools)
        code = dead_homes(code)
    index = None
    flows = -1  # flow-control instructions: the passes here keep every one
    for _ in range(3):
        # fuse_mad and retarget merge an instruction into the single reader of its result, leaving
        # _GONE in its place: every other register keeps its writer's position and its readers'
        # count, and flow control stays where it was, so the index holds through both passes and
        # the next round (the registers it is stale for are read nowhere any more).
        if index is None:
            index = _index(code)
            flows = index[2][-1]
        changed = fuse_mad(code, sm3, index) + retarget(code, sm3, index)
        # Every component read stays read, every one written stays written. So dead code finds
        # something again only where its last pass trimmed a mask (a trimmed component-wise
        # instruction reads fewer lanes, which that pass's counts do not know yet); most shaders
        # skip this pass after the first.
        if trimmed:
            live = _present(code)
            code, trimmed = _dead_code(live)
            changed += len(live) - len(code)
            index = None  # positions moved
        if not changed:
            break
    code = _present(code)
    if flows:  # (most shaders have no flow control: no block to empty)
        emptied = empty_blocks(code)
        if len(emptied) != len(code):  # what fed a removed ifc's comparison is dead now
            code = dead_code(emptied)
    return literal_mads(merge_lanes(shared_dp3(code), sm3), sm3)


def _present(code: list[Inst]) -> list[Inst]:
    return [inst for inst in code if inst is not _GONE]


def empty_blocks(code: list[Inst]) -> list[Inst]:
    """A real if's side left empty (by dead code, or its gradients moved out) goes: `else` right
    before `endif`, `if`/`ifc` right before `endif` (5 slots doing nothing); an `ifc` right
    before `else` takes the else side with its comparison inverted."""
    out: list[Inst] = []
    for inst in code:
        op = inst.op
        if op is Op.ENDIF and out and out[-1].op is Op.ELSE:
            out.pop()
        if op is Op.ENDIF and out and out[-1].op in (Op.IF, Op.IFC):
            out.pop()
            continue
        if op is Op.ELSE and out and out[-1].op is Op.IFC:
            out[-1] = Inst(Op.IFC, None, out[-1].srcs, controls=int(INVERSE_COMPARISON[bc.Comparison(out[-1].controls)]), span=out[-1].span)
            continue
        out.append(inst)
    return out


def shared_dp3(code: list[Inst]) -> list[Inst]:
    """`nrm n, v` where `dp3 d, v, v` is computed too (`normalize(v)` beside `dot(v, v)` or
    `length(v)`) becomes `rsq n.x, d; mul n, v, n.x`, sharing the dp3 (2 slots for nrm's 3), as
    fxc writes the DirectX SDK's HDRCubeMap scene shader. A dp3 after the nrm moves up to it;
    its result must be a temporary nothing else touches in between."""
    dots: dict[tuple, int] = {}
    for at, inst in enumerate(code):
        if inst.op is _DP3 and not inst.sat and inst.dst is not None and _same_xyz(inst.srcs[0], inst.srcs[1]):
            dots.setdefault(_xyz_key(inst.srcs[0]), at)
    if not dots:
        return code
    flow = _index(code)[2]
    out = list(code)
    moved: set[int] = set()
    for at, nrm in enumerate(code):
        if nrm.op is not _NRM or nrm.dst is None or not isinstance(nrm.dst.reg, VReg) or nrm.dst.reg.home:
            continue
        d_at = dots.get(_xyz_key(nrm.srcs[0]))
        if d_at is None or d_at in moved:
            continue
        dp3 = code[d_at]
        d = dp3.dst
        if not isinstance(d.reg, VReg) or d.reg.home or _between_flow(flow, min(at, d_at), max(at, d_at)):  # type: ignore[union-attr]
            continue
        v = nrm.srcs[0]
        lo, hi = min(at, d_at), max(at, d_at)
        if isinstance(v.reg, VReg) and (v.reg.home or _written_between(code, v.reg, lo, hi, _read_mask(v))):
            continue
        if d_at > at and (_written_between(code, d.reg, at - 1, d_at, d.mask)  # type: ignore[union-attr]
                          or _read_between(code, d.reg, at, d_at, d.mask)):  # type: ignore[union-attr]
            continue
        if d_at < at and _written_between(code, d.reg, d_at, at, d.mask):  # type: ignore[union-attr]
            continue
        n = nrm.dst.reg
        c = mask_components(d.mask)[0]  # type: ignore[union-attr]
        pieces = [Inst(Op.RSQ, Dst(n, 1), [Src(d.reg, (c, c, c, c))], pp=nrm.pp, span=nrm.span),  # type: ignore[union-attr]
                  Inst(Op.MUL, Dst(n, nrm.dst.mask), [v, Src(n, (0, 0, 0, 0))], sat=nrm.sat, pp=nrm.pp,
                       span=nrm.span)]
        if d_at > at:
            pieces.insert(0, dp3)
            out[d_at] = None  # type: ignore[call-overload]
            moved.add(d_at)
        out[at] = pieces  # type: ignore[call-overload]
    result: list[Inst] = []
    for item in out:
        if isinstance(item, list):
            result += item
        elif item is not None:
            result.append(item)
    return result


def _xyz_key(src: Src) -> tuple:
    """What a dp3 or nrm reads of a source: its register and x, y, z components (the sign does
    not change dot(v, v), and the nrm's own sign goes with it into the mul)."""
    return (id(src.reg) if isinstance(src.reg, VReg) else src.reg, src.swz[:3], src.abs)


def _same_xyz(a: Src, b: Src) -> bool:
    return (a.reg is b.reg or a.reg == b.reg) and a.swz[:3] == b.swz[:3] and a.abs == b.abs and a.neg == b.neg


def _read_mask(src: Src) -> int:
    return (1 << src.swz[0]) | (1 << src.swz[1]) | (1 << src.swz[2])


def merge_lanes(code: list[Inst], sm3: bool) -> list[Inst]:
    """Neighbouring component-wise instructions of one kind that write other components of one
    register, each operand reading one register (or literals) in both, become one instruction:
    `mul oC0.x, v0.x, c0.x` and `mul oC0.y, v0.y, c0.x` are `mul oC0.xy, v0.xy, c0.x`, as fxc
    writes `float3(c.r * s, c.g * s, c.b * s)`."""
    out: list[Inst] = []
    for inst in code:
        # (_merged's first test here: most neighbours differ in opcode, and need no call)
        merged = _merged(out[-1], inst, sm3) if out and out[-1].op is inst.op else None
        if merged is None:
            out.append(inst)
        else:
            out[-1] = merged
    return out


def _merged(a: Inst, b: Inst, sm3: bool) -> Inst | None:
    if a.op is not b.op or a.op not in COMPONENTWISE_OPS or a.dst is None or b.dst is None:
        return None
    if a.sat != b.sat or a.pp != b.pp or a.controls != b.controls or a.dst.mask & b.dst.mask:
        return None
    reg = a.dst.reg
    if (b.dst.reg is not reg and b.dst.reg != reg) or any(src.reg == reg for src in b.srcs):
        return None  # another register, or b reads what a has just written
    lanes = mask_components(a.dst.mask | b.dst.mask)
    srcs = []
    for sa, sb in zip(a.srcs, b.srcs, strict=True):
        if sa.neg != sb.neg or sa.abs != sb.abs:
            return None
        if isinstance(sa.reg, Lit) and isinstance(sb.reg, Lit):
            values = tuple(sb.reg.values[k] if b.dst.mask >> k & 1 else sa.reg.values[k] for k in range(4))
            srcs.append(Src(Lit(values), sa.swz, sa.neg, sa.abs))
            continue
        if sa.reg != sb.reg:
            return None
        swz = tuple(sb.swz[k] if b.dst.mask >> k & 1 else sa.swz[k] for k in range(4))
        src = Src(sa.reg, swz, sa.neg, sa.abs)
        if not _legal(src, list(lanes), sm3):
            return None
        srcs.append(src)
    return Inst(a.op, Dst(reg, a.dst.mask | b.dst.mask), srcs, a.sat, a.pp, a.controls, span=a.span)


_INPUT_FILES = (File.TEXCOORD, File.INPUT)


def literal_mads(code: list[Inst], sm3: bool) -> list[Inst]:
    """Neighbouring writes of other components of one register, one a `mov` of literals and the
    other an affine function of an input register (`mov`, or `add`/`mul`/`mad` with literals),
    become one `mad d, v.s, scale, offset`, the literal lanes scaled by 0: `float4(t.x, 0, 1, t.y)`
    is `mad d, v0.xxxy, (1, 0, 0, 1), (0, 0, 1, 0)`, as fxc writes it. Only inputs (interpolated
    values, always finite): a temporary holding an infinity would give 0 * inf = NaN."""
    out: list[Inst] = []
    last = None  # the register the previous instruction wrote
    for inst in code:
        out.append(inst)
        dst = inst.dst
        reg, last = last, (dst.reg if dst is not None else None)
        if reg is None or dst is None or (reg is not dst.reg and reg != dst.reg):
            continue  # most instructions: not a run of writes of one register
        # the pair may be apart in a run of writes of the register's other components (a ps_2_0
        # gather is a mov per swizzle): the earlier one moves down to the later one's place, which
        # nothing in between may notice (reading the register or writing the same components)
        mask = 0
        for j in range(len(out) - 2, max(len(out) - 6, -1), -1):
            prev = out[j]
            if prev.dst is None or (prev.dst.reg is not dst.reg and prev.dst.reg != dst.reg):
                break
            fused = _literal_mad(prev, inst, sm3) if not mask & (prev.dst.mask | inst.dst.mask) else None
            if fused is not None:
                del out[j]
                out[-1] = fused
                break
            if any(src.reg is prev.dst.reg for src in prev.srcs):
                break
            mask |= prev.dst.mask
    return out


def _literal_mad(a: Inst, b: Inst, sm3: bool) -> Inst | None:
    if a.dst is None or b.dst is None or a.sat != b.sat or a.pp != b.pp or a.dst.mask & b.dst.mask:
        return None
    if b.dst.reg is not a.dst.reg and b.dst.reg != a.dst.reg:
        return None
    if a.op is Op.MOV and isinstance(a.srcs[0].reg, Lit):
        lit, other = a, b
    elif b.op is Op.MOV and isinstance(b.srcs[0].reg, Lit):
        lit, other = b, a
    else:
        return None
    affine = _affine(other)
    if affine is None:
        return None
    src, scale, offset = affine
    reg_lanes = mask_components(other.dst.mask)  # type: ignore[union-attr]
    mask = a.dst.mask | b.dst.mask
    swz = _mad_swizzle(src.swz, reg_lanes, mask_components(mask), sm3)
    if swz is None:
        return None
    lsrc = lit.srcs[0]
    for k in mask_components(lit.dst.mask):  # type: ignore[union-attr]
        v = lsrc.reg.values[k]  # type: ignore[union-attr]
        v = abs(v) if lsrc.abs else v
        scale[k], offset[k] = 0.0, -v if lsrc.neg else v
    if not _one_register([{k: scale[k] for k in mask_components(mask)},
                          {k: offset[k] for k in mask_components(mask)}], sm3):
        return None  # both not from one register (ps_2_0's swizzles, five values): a copy would undo it
    return Inst(Op.MAD, Dst(a.dst.reg, mask),
                [Src(src.reg, swz, src.neg, src.abs), Src(Lit(tuple(scale))), Src(Lit(tuple(offset)))],  # type: ignore[arg-type]
                a.sat, a.pp, span=a.span)


def _affine(inst: Inst) -> tuple[Src, list[float], list[float]] | None:
    """`inst` as input * scale + offset per lane (scale and offset literal), or None."""
    srcs = inst.srcs
    inputs = [i for i, s in enumerate(srcs) if isinstance(s.reg, Fixed) and s.reg.file in _INPUT_FILES]
    if len(inputs) != 1 or any(not isinstance(s.reg, Lit) for i, s in enumerate(srcs) if i != inputs[0]):
        return None
    src = srcs[inputs[0]]
    lits = [_lit_values(s) for i, s in enumerate(srcs) if i != inputs[0]]
    one, zero = [1.0] * 4, [0.0] * 4
    if inst.op is Op.MOV:
        return src, one, zero
    if inst.op is Op.ADD:
        return src, one, lits[0]
    if inst.op is Op.MUL:
        return src, lits[0], zero
    if inst.op is Op.MAD and inputs[0] < 2:
        return src, lits[0], lits[1]
    return None


def _lit_values(src: Src) -> list[float]:
    values = [abs(v) for v in src.reg.values] if src.abs else list(src.reg.values)  # type: ignore[union-attr]
    return [-v for v in values] if src.neg else values


def _mad_swizzle(swz: tuple[int, ...], reg_lanes: tuple[int, ...], lanes: tuple[int, ...],
                 sm3: bool) -> tuple[int, int, int, int] | None:
    """The input's swizzle over all the mad's lanes: its own lanes as the mov read them, the
    literal lanes (multiplied by 0) reading its first component, as fxc's listings show
    (`v0.xxxy` for `float4(t.x, 0, 1, t.y)`); in ps_2_0 one of the profile's swizzles that agrees."""
    first = swz[reg_lanes[0]]
    new = [first] * 4
    for k in reg_lanes:
        new[k] = swz[k]
    if legal_swizzle(new, lanes, sm3):
        return tuple(new)  # type: ignore[return-value]
    for p in PS2_SWIZZLES:
        if all(p[k] == swz[k] for k in reg_lanes):
            return p  # type: ignore[return-value]
    return None


def _one_register(needs: list[dict[int, float]], sm3: bool) -> bool:
    """Whether the profile can read these literal sources from one constant register."""
    from .literals import ConstantsExhausted, Pool, float32_bits

    try:
        Pool([0], sm3).place([{k: float32_bits(v) for k, v in n.items()} for n in needs], [False] * len(needs))
    except ConstantsExhausted:
        return False
    return True


def _uses(code: list[Inst]) -> Counter:
    every: list = []
    for inst in code:
        every += reads(inst)
    return Counter(every)  # counted in one C loop, not an update per instruction


def _all_read(code: list[Inst]) -> bool:
    """Whether every component that a candidate of dead-code elimination writes is read somewhere:
    then it removes and trims nothing. Most of its runs find that (over the library, four in
    five), and components read, as a mask per register, are cheaper to gather than the read
    counts it needs to remove instructions."""
    read: dict[VReg, int] = {}
    for inst in code:
        common = lanes_reader(inst)
        for i, src in enumerate(inst.srcs):
            reg = src.reg
            if reg.__class__ is VReg:
                swz = src.swz
                mask = 0
                for k in common if common is not None else src_lanes(inst, i):
                    mask |= 1 << swz[k]
                read[reg] = read.get(reg, 0) | mask  # type: ignore[index, call-overload]
    for inst in code:
        dst = inst.dst
        if (dst is not None and dst.mask & ~read.get(dst.reg, 0)  # type: ignore[call-overload]
                and not has_side_effect(inst) and not dst.reg.home):  # type: ignore[union-attr]
            return False
    return True


def dead_code(code: list[Inst]) -> list[Inst]:
    """Drop instructions nothing reads; trim write masks to what is read."""
    return _dead_code(code)[0]


def _dead_code(code: list[Inst]) -> tuple[list[Inst], bool]:
    """dead_code, and whether it trimmed a write mask (the read counts it worked from do not
    follow a trim: another pass may find more)."""
    if _all_read(code):
        return list(code), False
    uses = _uses(code)
    keep = [True] * len(code)
    # What may go: results in virtual registers that are not homes (a home is a variable's register
    # across flow control, read in later iterations: it stays whole). Trimming never changes this.
    candidates = [at for at, inst in enumerate(code)
                  if inst.dst is not None and not has_side_effect(inst) and not inst.dst.reg.home][::-1]  # type: ignore[union-attr]
    trimmed = False
    visit = candidates
    while visit:
        # A visit depends only on the read counts of what the instruction writes: after the first
        # pass, only the writers of registers whose counts fell since are visited again (the others'
        # visits would change nothing), in the same order; the passes end as before, after the
        # first that removes nothing.
        fell: set[VReg] = set()
        for at in visit:
            if not keep[at]:
                continue
            inst = code[at]
            dst = inst.dst
            reg = dst.reg  # type: ignore[union-attr]
            comps = mask_components(dst.mask)  # type: ignore[union-attr]
            live = [k for k in comps if uses.get((reg, k), 0) > 0]
            if live:
                if len(live) < len(comps) and inst.op in _SHRINKABLE:
                    mask = sum(1 << k for k in live)
                    if inst.op is not Op.SINCOS or mask in (1, 2, 3):
                        dst.mask = mask  # type: ignore[union-attr]
                        trimmed = True
                continue
            keep[at] = False
            for key in reads(inst):
                uses[key] -= 1
                fell.add(key[0])
        visit = [at for at in candidates if keep[at] and code[at].dst.reg in fell] if fell else []  # type: ignore[union-attr]
    return [inst for inst, k in zip(code, keep, strict=True) if k], trimmed


def dead_homes(code: list[Inst]) -> list[Inst]:
    """Drop the writes of home components nothing anywhere reads (a variable a real if changed,
    dead after it: the function returned on both sides), then what only they read. dead_code
    keeps every home write: a home is read across flow control, in later iterations too."""
    removed = False
    while True:
        writes = [at for at, inst in enumerate(code)
                  if inst.dst is not None and isinstance(inst.dst.reg, VReg) and inst.dst.reg.home]
        if not writes:
            break
        uses = _uses(code)
        dead = {at for at in writes if all(uses.get((code[at].dst.reg, k), 0) == 0  # type: ignore[union-attr]
                                           for k in mask_components(code[at].dst.mask))}  # type: ignore[union-attr]
        if not dead:
            break
        code = [inst for at, inst in enumerate(code) if at not in dead]
        removed = True
    return dead_code(code) if removed else code


def _index(code: list[Inst]) -> tuple[dict[int, int], dict[int, int], list[int]]:
    """One walk over the code for what fuse_mad and retarget look up: VReg id -> the index of the
    instruction writing it (-1 when several do); VReg id -> how many sources read it; and flow[i],
    the flow-control instructions before index i, so that whether there is one between two
    instructions is a subtraction, not a scan (the passes replace instructions in place but never
    add or remove flow control, so the counts hold through a pass)."""
    defs: dict[int, int] = {}
    readers: dict[int, int] = {}
    flow = [0]
    n = 0
    for at, inst in enumerate(code):
        dst = inst.dst
        # (class tests, not isinstance calls: this runs for every operand, and VReg has no subclass)
        if dst is not None and dst.reg.__class__ is VReg:
            vid = dst.reg.id
            defs[vid] = at if vid not in defs else -1
        for src in inst.srcs:
            if src.reg.__class__ is VReg:
                vid = src.reg.id
                readers[vid] = readers.get(vid, 0) + 1
        n += inst.op in FLOW_OPS
        flow.append(n)
    return defs, readers, flow


def _between_flow(counts: list[int], a: int, b: int) -> bool:
    return b > a + 1 and counts[b] - counts[a + 1] > 0


def retarget(code: list[Inst], sm3: bool, index: tuple) -> int:
    """`op t; ...; mov d.m, t.s` (t read only by the mov) becomes `op d.m` with remapped sources;
    a `mov_sat` puts _sat on the op (saturate() after the instruction that computes its argument).
    In place (_GONE where an instruction went); returns how many went. `index`: `_index(code)`."""
    defs, readers, flow = index
    removed: set[int] = set()
    for at, mov in enumerate(code):
        if mov.op is not _MOV or mov.dst is None:
            continue
        src = mov.srcs[0]
        t = src.reg
        if not isinstance(t, VReg) or t.home or src.neg or src.abs:
            continue
        d_at = defs.get(t.id, -1)  # t's only definition
        if d_at < 0 or readers.get(t.id, 0) != 1:
            only_reader = readers.get(t.id, 0) == 1
            pieces = _output_pieces(code, at, flow, removed) if sm3 and only_reader else None
            if pieces is not None:
                for d, new in pieces:
                    code[d] = new
                removed.add(at)
            continue
        op_inst = code[d_at]
        if d_at in removed or d_at > at or _between_flow(flow, d_at, at):
            continue
        if mov.sat and op_inst.op not in SATURABLE_OPS:  # _sat folds only into what may carry it
            continue
        target = mov.dst.reg
        if isinstance(target, Fixed) and (not sm3 or target.file not in (File.COLOROUT, File.DEPTHOUT)):
            continue
        if isinstance(target, VReg) and (_written_between(code, target, d_at, at, mov.dst.mask)
                                          or _read_between(code, target, d_at + 1, at, mov.dst.mask)):
            continue
        if isinstance(target, Fixed) and any(_writes_fixed(code[i], target) for i in range(d_at + 1, at)):
            continue
        new = _retargeted(op_inst, mov, sm3)
        if new is None:
            continue
        new.sat = new.sat or mov.sat
        code[d_at] = new
        code[at] = new
        removed.add(d_at)
    for at in removed:
        code[at] = _GONE
    return len(removed)


def _output_pieces(code: list[Inst], at: int, flow: list[int], removed: set[int]) -> list[tuple[int, Inst]] | None:
    """ps_3_0: for `op t.a; op t.b; ...; mov oC#, t` (t read only by the mov at `at`, no flow
    control from its first write on), the writes of t rewritten to land in the output, in order,
    so that a component written twice ends as the last write left it; None where it cannot be.
    The caller knows t has no other reader; t's writes are looked up here (skipping the places
    retarget emptied, `removed`): this runs for the few movs into outputs only."""
    mov = code[at]
    target, src = mov.dst.reg, mov.srcs[0]  # type: ignore[union-attr]
    if not isinstance(target, Fixed) or target.file not in (File.COLOROUT, File.DEPTHOUT):
        return None
    t = src.reg
    writes = [i for i in range(at) if (d := code[i].dst) is not None and d.reg is t and i not in removed]
    if not writes or _between_flow(flow, writes[0], at):
        return None
    if any(_writes_fixed(code[i], target) for i in range(writes[0] + 1, at)):
        return None
    if mov.sat and any(code[d].op not in SATURABLE_OPS for d in writes):
        return None
    pieces = []
    for d in writes:
        op_inst = code[d]
        # the output components this write feeds: those the mov copies from what it writes
        t_mask = op_inst.dst.mask  # type: ignore[union-attr]
        mask = sum(1 << k for k in mask_components(mov.dst.mask) if t_mask >> src.swz[k] & 1)  # type: ignore[union-attr]
        new = _retargeted(op_inst, Inst(Op.MOV, Dst(target, mask), [src]), True) if mask else None
        if new is None:
            return None
        new.sat = new.sat or mov.sat
        pieces.append((d, new))
    return pieces


def _written_between(code: list[Inst], reg: VReg, a: int, b: int, mask: int) -> bool:
    """Whether an instruction after a and before b writes any of `reg`'s components in `mask`
    (other components of a register gathered piece by piece may be written meanwhile)."""
    return any(code[i].dst is not None and code[i].dst.reg is reg and code[i].dst.mask & mask
               for i in range(a + 1, b))


def _read_between(code: list[Inst], reg: VReg, a: int, b: int, mask: int) -> bool:
    """Whether an instruction from a to before b reads any of `reg`'s components in `mask`."""
    for i in range(a, b):
        inst = code[i]
        for index, s in enumerate(inst.srcs):
            if s.reg is reg and (inst.op is Op.TEXKILL or any(mask >> c & 1 for c in read_components(inst, index))):
                return True
    return False


def _writes_fixed(inst: Inst, reg: Fixed) -> bool:
    return inst.dst is not None and inst.dst.reg == reg


def _retargeted(op_inst: Inst, mov: Inst, sm3: bool) -> Inst | None:
    """op_inst rewritten to write where `mov` copies its result to, or None if it cannot."""
    assert op_inst.dst is not None and mov.dst is not None
    t_mask = op_inst.dst.mask
    mapping: dict[int, int] = {}  # destination component of the mov -> component of t it copies
    for k in mask_components(mov.dst.mask):
        c = mapping[k] = mov.srcs[0].swz[k]
        if not t_mask >> c & 1:  # the mov copies a component op_inst does not write
            return None
    target = mov.dst.reg
    policy = lanes_of(op_inst.op)
    if op_inst.op in POSITIONAL_RESULT_OPS:
        # fxc's ps_3_0 listings write a texture read straight into oC# (`texld oC0, v0, s0`)
        into_output = isinstance(target, Fixed) and target.file is File.COLOROUT and op_inst.op in TEXTURE_READ_OPS
        if any(k != c for k, c in mapping.items()) or not (into_output or isinstance(target, VReg) and target.aligned):
            return None
        if not sm3 and op_inst.op in TEXTURE_READ_OPS and mov.dst.mask != 0xF:
            return None  # ps_2_0 texld writes .xyzw (HDRCubeMap.fx's `float4(texCUBE(a, t).xy, ...)`)
        return Inst(op_inst.op, Dst(target, mov.dst.mask), list(op_inst.srcs), op_inst.sat, op_inst.pp,
                    op_inst.controls, op_inst.span, op_inst.read)
    if policy is Lanes.COMPONENTWISE:
        lanes = sorted(mapping)
        srcs = []
        for s in op_inst.srcs:
            swz = list(s.swz)
            for k in lanes:
                swz[k] = s.swz[mapping[k]]
            swz = [swz[k] if k in mapping else swz[lanes[0]] for k in range(4)]
            new_src = Src(s.reg, tuple(swz), s.neg, s.abs)  # type: ignore[arg-type]
            if not _legal(new_src, lanes, sm3):
                return None
            if s.reg.__class__.__name__ == "Lit":
                values = list(s.reg.values)  # type: ignore[union-attr]
                for k in lanes:
                    values[k] = s.reg.values[mapping[k]]  # type: ignore[union-attr]
                new_src = Src(type(s.reg)(tuple(values)), (0, 1, 2, 3), s.neg, s.abs)  # type: ignore[call-arg]
            srcs.append(new_src)
        return Inst(op_inst.op, Dst(target, mov.dst.mask), srcs, op_inst.sat, op_inst.pp, op_inst.controls,
                    op_inst.span, op_inst.read)
    # a replicated scalar result (rcp, dp3, ...): any destination components
    if len(set(mapping.values())) != 1:
        return None
    return Inst(op_inst.op, Dst(target, mov.dst.mask), list(op_inst.srcs), op_inst.sat, op_inst.pp,
                op_inst.controls, op_inst.span, op_inst.read)


def _legal(src: Src, lanes: list[int], sm3: bool) -> bool:
    if src.reg.__class__.__name__ == "Lit":
        return True
    if isinstance(src.reg, VReg) and src.reg.size == 1:
        return True
    return legal_swizzle(src.swz, lanes, sm3)


def fuse_mad(code: list[Inst], sm3: bool, index: tuple) -> int:
    """mul t, a, b + add d, t, c (t read only by the add) -> mad d, a, b, c, in place (_GONE where
    the mul was); returns how many it fused. `index`: `_index(code)`."""
    defs, readers, flow = index
    removed: set[int] = set()
    for at, add in enumerate(code):
        if add.op is not _ADD or add.dst is None:
            continue
        for side in (0, 1):
            s = add.srcs[side]
            t = s.reg
            if not isinstance(t, VReg) or t.home or s.abs:
                continue
            d_at = defs.get(t.id, -1)  # t's only definition
            if d_at < 0 or readers.get(t.id, 0) != 1:
                continue
            mul = code[d_at]
            if mul.op is not _MUL or mul.sat or d_at in removed or _between_flow(flow, d_at, at):
                continue
            lanes = mask_components(add.dst.mask)
            read = 0  # the components of t the add reads, as a mask (no generator: once per add)
            for k in lanes:
                read |= 1 << s.swz[k]
            if read & ~mul.dst.mask:
                continue
            a, b = mul.srcs
            new_a = _compose(a, s, lanes, negate=s.neg)
            new_b = _compose(b, s, lanes)
            if new_a is None or new_b is None or not _legal(new_a, lanes, sm3) or not _legal(new_b, lanes, sm3):
                continue
            other = add.srcs[1 - side]
            code[at] = Inst(Op.MAD, Dst(add.dst.reg, add.dst.mask), [new_a, new_b, other], add.sat, add.pp and mul.pp,
                            span=add.span)
            removed.add(d_at)
            break
    for at in removed:
        code[at] = _GONE
    return len(removed)


def _compose(inner: Src, outer: Src, lanes: list[int], negate: bool = False) -> Src | None:
    """The source `inner` read through `outer`'s swizzle (lane k reads inner lane outer.swz[k])."""
    if inner.reg.__class__.__name__ == "Lit":
        values = [0.0] * 4
        for k in lanes:
            values[k] = inner.reg.values[outer.swz[k]]  # type: ignore[union-attr]
        return Src(type(inner.reg)(tuple(values)), (0, 1, 2, 3), inner.neg != negate, inner.abs)  # type: ignore[call-arg]
    swz = [inner.swz[outer.swz[lanes[0]]]] * 4
    for k in lanes:
        swz[k] = inner.swz[outer.swz[k]]
    return Src(inner.reg, tuple(swz), inner.neg != negate, inner.abs)  # type: ignore[arg-type]
