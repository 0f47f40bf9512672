"""What lowering knows of an HLSL value: its scalar components, each a literal or a register component.

A numeric value is a tuple of components in row-major order. A component is a Python float (a
literal, already rounded to float32) or a `RegComp` (component `comp` of a register, with the
negate / absolute-value source modifiers). Swizzles, constructors, splats and assignments to parts
of a variable only rearrange components, so they cost nothing; instructions are written only when
a value is computed, and sources are gathered into one register only when an instruction reads
components from several.

Booleans from comparisons stay symbolic (`Cond`: "value >= 0", "value < 0", "== 0", "!= 0") until
something needs them as numbers, so `a > b ? x : y` is one subtraction and one `cmp`.
Structs and arrays are `Agg`s: a tuple of their fields' or elements' values.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass, field

from .asm import Fixed, VReg

# VALUE_CLASSES: the value classes here and in asm.py (RegComp, Cond, Src, Lit, Fixed, ...) are
# hashable dataclasses that nothing assigns to after construction. They are not `frozen`: a frozen
# dataclass's __init__ goes through object.__setattr__ per field, four times slower, and lowering
# builds hundreds of thousands of them over the sample library.


@dataclass(slots=True, eq=True)  # immutable: see VALUE_CLASSES
class RegComp:
    reg: VReg | Fixed
    comp: int
    neg: bool = False
    abs: bool = False
    _hash: int = field(default=0, init=False, repr=False, compare=False)

    def __hash__(self) -> int:
        # remembered: every CSE key holds register components, and a key is hashed on each lookup
        h = self._hash
        if not h:
            h = self._hash = hash((self.reg, self.comp, self.neg, self.abs)) or 1
        return h

    def negated(self) -> RegComp:
        return RegComp(self.reg, self.comp, not self.neg, self.abs)

    def absolute(self) -> RegComp:
        return RegComp(self.reg, self.comp, False, True)


Comp = float | RegComp
Num = tuple[Comp, ...]

TESTS = ("ge", "lt", "eq", "ne")  # value >= 0, value < 0, value == 0, value != 0
NOT_TEST = {"ge": "lt", "lt": "ge", "eq": "ne", "ne": "eq"}


@dataclass(slots=True, unsafe_hash=True)  # immutable: see VALUE_CLASSES
class CondComp:
    value: Comp
    test: str

    def inverted(self) -> CondComp:
        return CondComp(self.value, NOT_TEST[self.test])


@dataclass(slots=True, unsafe_hash=True)  # immutable: see VALUE_CLASSES
class Cond:
    """A bool value kept as comparisons against zero, one per component."""

    comps: tuple[CondComp | bool, ...]


@dataclass(slots=True, unsafe_hash=True)  # immutable: see VALUE_CLASSES
class Agg:
    """A struct or array value: one value per field or element."""

    items: tuple


Value = Num | Cond | Agg


def is_literal(c: Comp) -> bool:
    return isinstance(c, float)


_FLOAT32 = struct.Struct("<f")


def f32(x: float) -> float:
    """`x` rounded to float32, as the GPU holds it (overflow to infinity, NaN kept)."""
    try:
        y = _FLOAT32.unpack(_FLOAT32.pack(x))[0]  # (infinities pass through unchanged)
    except OverflowError:
        return math.copysign(math.inf, x)
    return x if y != y else y  # NaN: the very object, so that keys holding it still match


def test_literal(value: float, test: str) -> bool:
    if test == "ge":
        return value >= 0
    if test == "lt":
        return value < 0
    if test == "eq":
        return value == 0
    return value != 0  # NaN != 0


def cond_literal(c: CondComp | bool) -> bool | None:
    """The truth of a condition component known at compile time, or None."""
    if isinstance(c, bool):
        return c
    if isinstance(c.value, float):
        return test_literal(c.value, c.test)
    return None


def negate(c: Comp) -> Comp:
    return -c if isinstance(c, float) else c.negated()


def absolute(c: Comp) -> Comp:
    return abs(c) if isinstance(c, float) else c.absolute()
