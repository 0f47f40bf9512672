"""The D3D9 builder's sharing and folding: what each of its paths (one lane, distinct lanes, shared
lanes, fixed-lane and scalar instructions) writes, and that they find each other's results."""

from __future__ import annotations

from shazzam.compiler.back.d3d9.asm import File, Fixed, Lit, Op
from shazzam.compiler.back.d3d9.builder import Builder
from shazzam.compiler.back.d3d9.values import RegComp


def _vector(b: Builder, n: int = 4) -> tuple[RegComp, ...]:
    reg = b.vreg(n)
    return tuple(RegComp(reg, k) for k in range(n))


def test_distinct_lanes_are_one_instruction_reading_the_operands_as_they_are() -> None:
    b = Builder(sm3=True)
    x, y = _vector(b), _vector(b)
    out = b.componentwise(Op.ADD, [x, y])
    assert len(b.code) == 1
    inst = b.code[0]
    assert inst.dst.mask == 0xF and [s.swz for s in inst.srcs] == [(0, 1, 2, 3), (0, 1, 2, 3)]
    assert out == tuple(RegComp(inst.dst.reg, k) for k in range(4))


def test_equal_lanes_are_computed_once() -> None:
    b = Builder(sm3=True)
    x, y = _vector(b), _vector(b)
    out = b.componentwise(Op.MUL, [(x[0], x[1], x[0]), (y[2], y[3], y[2])])
    assert len(b.code) == 1 and b.code[0].dst.mask == 0b11
    assert out[0] == out[2] != out[1]


def test_lanes_that_all_compute_the_same_are_one_replicated_lane() -> None:
    b = Builder(sm3=True)
    x, y = _vector(b), _vector(b)
    out = b.componentwise(Op.ADD, [(x[1],) * 3, (y[2],) * 3])
    assert len(b.code) == 1 and b.code[0].dst.mask == 0b1
    assert [s.swz for s in b.code[0].srcs] == [(1, 1, 1, 1), (2, 2, 2, 2)]
    assert out == (RegComp(b.code[0].dst.reg, 0),) * 3


def test_a_vector_lane_finds_the_one_lane_instruction_made_before() -> None:
    b = Builder(sm3=True)
    x, y = _vector(b), _vector(b)
    (first,) = b.componentwise(Op.MUL, [(x[0],), (y[1],)])
    again = b.componentwise(Op.MUL, [(x[0], x[0]), (y[1], y[1])])
    assert again == (first, first) and len(b.code) == 1


def test_lanes_with_literal_operands_fold_or_simplify_without_instructions() -> None:
    b = Builder(sm3=True)
    x = _vector(b, 2)
    assert b.componentwise(Op.MUL, [x, (1.0, 0.0)]) == (x[0], 0.0)
    assert b.componentwise(Op.ADD, [(0.0, 2.0), (x[1], 3.0)]) == (x[1], 5.0)
    assert b.code == []


def test_a_literal_vector_operand_reads_zero_past_its_components() -> None:
    b = Builder(sm3=True)
    x = _vector(b, 3)
    b.componentwise(Op.MAD, [x, (2.0, 3.0, 4.0), x])
    assert b.code[0].srcs[1].reg == Lit((2.0, 3.0, 4.0, 0.0))


def test_a_fixed_lane_instruction_is_written_once_for_the_same_operands() -> None:
    b = Builder(sm3=True)
    coords = _vector(b, 2)
    sampler = tuple(RegComp(Fixed(File.SAMPLER, 0), k) for k in range(4))
    first = b.fixed(Op.TEX, [list(coords), list(sampler)], 4, aligned=True, read=(0, 1))
    again = b.fixed(Op.TEX, [list(coords), list(sampler)], 4, aligned=True, read=(0, 1))
    assert first is again and len(b.code) == 1


def test_a_scalar_of_one_component_is_the_scalar_instruction() -> None:
    b = Builder(sm3=True)
    x = _vector(b, 1)
    assert b.scalars(Op.RCP, x) == (b.scalar(Op.RCP, x),)
    assert len(b.code) == 1 and b.code[0].op is Op.RCP
    assert b.scalars(Op.RCP, (4.0,)) == (0.25,)
