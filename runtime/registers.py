"""WPF's rules for turning a dependency property's value into shader registers.

From dotnet/wpf ShaderEffect.cs (`ConvertValueToMilColorF`, `ConvertValueToMilColorI`,
`DetermineShaderConstantType`): every float register gets four components, empty slots are 1
"to avoid division by zero"; a scalar fills all four; Color is R/255 .. A/255 from its bytes, straight
alpha (values here are in shader units, 0..1, and are quantized to bytes as a WPF Color is); an int fills all four components of an i
register; a bool is one 0/1 on a b register.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from shazzam.compiler.metadata import DOTNET_COMPONENTS, ConstantInfo

_INT32_MIN, _INT32_MAX = -(2**31), 2**31 - 1


def components(name: str, dotnet_type: str, value: object) -> tuple[float, ...]:
    """Validate a value in shader units for a .NET type: a number, a sequence or a numpy array with
    exactly the type's component count. Raises ValueError naming the parameter."""
    expected = DOTNET_COMPONENTS.get(dotnet_type)
    if expected is None:
        raise ValueError(f"parameter {name!r}: unsupported .NET type {dotnet_type!r}")
    if isinstance(value, bool | int | float | np.number | np.bool_):
        items: Sequence[object] = (value,)
    elif isinstance(value, np.ndarray):
        items = tuple(value.reshape(-1).tolist())
    elif isinstance(value, Sequence) and not isinstance(value, str | bytes):
        items = tuple(value)
    else:
        raise ValueError(f"parameter {name!r} ({dotnet_type}) takes {_arity(expected)}, got {value!r}")
    if len(items) != expected:
        raise ValueError(f"parameter {name!r} ({dotnet_type}) takes {_arity(expected)}, got {len(items)}")
    out: list[float] = []
    for item in items:
        if not isinstance(item, bool | int | float | np.number | np.bool_):
            raise ValueError(f"parameter {name!r} ({dotnet_type}) takes numbers, got {item!r}")
        try:
            number = float(item)
        except OverflowError:  # an int past 1e308: no double holds it
            raise ValueError(f"parameter {name!r} ({dotnet_type}) takes numbers a double can hold, got {item!r}") from None
        if dotnet_type in ("Int32", "Boolean"):
            if not math.isfinite(number) or number != int(number):
                raise ValueError(f"parameter {name!r} ({dotnet_type}) takes a whole number, got {item!r}")
            if dotnet_type == "Boolean" and number not in (0.0, 1.0):
                raise ValueError(f"parameter {name!r} (Boolean) takes 0 or 1 (or a bool), got {item!r}")
            if not _INT32_MIN <= number <= _INT32_MAX:
                raise ValueError(f"parameter {name!r} (Int32) is out of the 32-bit range: {item!r}")
        if dotnet_type == "Color":
            if not 0.0 <= number <= 1.0:
                raise ValueError(f"parameter {name!r} (Color) takes components in 0..1, got {item!r}")
            # A WPF Color holds bytes and its register gets byte / 255: quantize the same way.
            number = math.floor(number * 255.0 + 0.5) / 255.0
        out.append(number)
    return tuple(out)


def float_register(dotnet_type: str, value: tuple[float, ...]) -> tuple[float, float, float, float]:
    """The vec4 WPF puts in a float (c) register for a value of this .NET type."""
    if len(value) == 1:  # Double, Single (and an int or bool a ps_2_0 shader reads as float)
        v = value[0]
        return (v, v, v, v)
    padded = tuple(value) + (1.0,) * (4 - len(value))
    return (padded[0], padded[1], padded[2], padded[3])


def int_register(value: tuple[float, ...]) -> tuple[int, int, int, int]:
    """The ivec4 WPF puts in an int (i) register: the value in all four components."""
    v = int(value[0])
    return (v, v, v, v)


def bool_register(value: tuple[float, ...]) -> int:
    return 1 if value[0] else 0


def register_values(constant: ConstantInfo, value: tuple[float, ...]) -> tuple[float | int, ...]:
    """The register contents for a constant: 4 floats (c), 4 ints (i) or one 0/1 (b)."""
    if constant.register_kind == "i":
        return int_register(value)
    if constant.register_kind == "b":
        return (bool_register(value),)
    return float_register(constant.dotnet_type, value)


def _arity(n: int) -> str:
    return "1 value" if n == 1 else f"{n} values"
