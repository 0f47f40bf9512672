"""Shazzam's value formats: the text of `<minValue>`, `<maxValue>`, `<defaultValue>` tags and of the
renderer's `--set NAME=VALUE`, parsed into shader units (see compiler.metadata) and written back.

The formats are WPF's own, in the invariant culture: `Point.Parse` ("60,40" or "60 40"),
`Point3D.Parse`, `Point4D.Parse`, `ColorConverter` (a `Colors` name, `#RGB`, `#ARGB`, `#RRGGBB`,
`#AARRGGBB`, `sc#a,r,g,b`), `Int32.Parse` and `Boolean.Parse` (plus 1/0).
"""

from __future__ import annotations

import math
import re

from .metadata import DOTNET_COMPONENTS

# WPF's `System.Windows.Media.Colors`, name -> 0xAARRGGBB. Names are matched case-insensitively.
WPF_COLORS: dict[str, int] = {
    "AliceBlue": 0xFFF0F8FF, "AntiqueWhite": 0xFFFAEBD7, "Aqua": 0xFF00FFFF, "Aquamarine": 0xFF7FFFD4,
    "Azure": 0xFFF0FFFF, "Beige": 0xFFF5F5DC, "Bisque": 0xFFFFE4C4, "Black": 0xFF000000,
    "BlanchedAlmond": 0xFFFFEBCD, "Blue": 0xFF0000FF, "BlueViolet": 0xFF8A2BE2, "Brown": 0xFFA52A2A,
    "BurlyWood": 0xFFDEB887, "CadetBlue": 0xFF5F9EA0, "Chartreuse": 0xFF7FFF00, "Chocolate": 0xFFD2691E,
    "Coral": 0xFFFF7F50, "CornflowerBlue": 0xFF6495ED, "Cornsilk": 0xFFFFF8DC, "Crimson": 0xFFDC143C,
    "Cyan": 0xFF00FFFF, "DarkBlue": 0xFF00008B, "DarkCyan": 0xFF008B8B, "DarkGoldenrod": 0xFFB8860B,
    "DarkGray": 0xFFA9A9A9, "DarkGreen": 0xFF006400, "DarkKhaki": 0xFFBDB76B, "DarkMagenta": 0xFF8B008B,
    "DarkOliveGreen": 0xFF556B2F, "DarkOrange": 0xFFFF8C00, "DarkOrchid": 0xFF9932CC, "DarkRed": 0xFF8B0000,
    "DarkSalmon": 0xFFE9967A, "DarkSeaGreen": 0xFF8FBC8F, "DarkSlateBlue": 0xFF483D8B,
    "DarkSlateGray": 0xFF2F4F4F, "DarkTurquoise": 0xFF00CED1, "DarkViolet": 0xFF9400D3,
    "DeepPink": 0xFFFF1493, "DeepSkyBlue": 0xFF00BFFF, "DimGray": 0xFF696969, "DodgerBlue": 0xFF1E90FF,
    "Firebrick": 0xFFB22222, "FloralWhite": 0xFFFFFAF0, "ForestGreen": 0xFF228B22, "Fuchsia": 0xFFFF00FF,
    "Gainsboro": 0xFFDCDCDC, "GhostWhite": 0xFFF8F8FF, "Gold": 0xFFFFD700, "Goldenrod": 0xFFDAA520,
    "Gray": 0xFF808080, "Green": 0xFF008000, "GreenYellow": 0xFFADFF2F, "Honeydew": 0xFFF0FFF0,
    "HotPink": 0xFFFF69B4, "IndianRed": 0xFFCD5C5C, "Indigo": 0xFF4B0082, "Ivory": 0xFFFFFFF0,
    "Khaki": 0xFFF0E68C, "Lavender": 0xFFE6E6FA, "LavenderBlush": 0xFFFFF0F5, "LawnGreen": 0xFF7CFC00,
    "LemonChiffon": 0xFFFFFACD, "LightBlue": 0xFFADD8E6, "LightCoral": 0xFFF08080, "LightCyan": 0xFFE0FFFF,
    "LightGoldenrodYellow": 0xFFFAFAD2, "LightGray": 0xFFD3D3D3, "LightGreen": 0xFF90EE90,
    "LightPink": 0xFFFFB6C1, "LightSalmon": 0xFFFFA07A, "LightSeaGreen": 0xFF20B2AA,
    "LightSkyBlue": 0xFF87CEFA, "LightSlateGray": 0xFF778899, "LightSteelBlue": 0xFFB0C4DE,
    "LightYellow": 0xFFFFFFE0, "Lime": 0xFF00FF00, "LimeGreen": 0xFF32CD32, "Linen": 0xFFFAF0E6,
    "Magenta": 0xFFFF00FF, "Maroon": 0xFF800000, "MediumAquamarine": 0xFF66CDAA, "MediumBlue": 0xFF0000CD,
    "MediumOrchid": 0xFFBA55D3, "MediumPurple": 0xFF9370DB, "MediumSeaGreen": 0xFF3CB371,
    "MediumSlateBlue": 0xFF7B68EE, "MediumSpringGreen": 0xFF00FA9A, "MediumTurquoise": 0xFF48D1CC,
    "MediumVioletRed": 0xFFC71585, "MidnightBlue": 0xFF191970, "MintCream": 0xFFF5FFFA,
    "MistyRose": 0xFFFFE4E1, "Moccasin": 0xFFFFE4B5, "NavajoWhite": 0xFFFFDEAD, "Navy": 0xFF000080,
    "OldLace": 0xFFFDF5E6, "Olive": 0xFF808000, "OliveDrab": 0xFF6B8E23, "Orange": 0xFFFFA500,
    "OrangeRed": 0xFFFF4500, "Orchid": 0xFFDA70D6, "PaleGoldenrod": 0xFFEEE8AA, "PaleGreen": 0xFF98FB98,
    "PaleTurquoise": 0xFFAFEEEE, "PaleVioletRed": 0xFFDB7093, "PapayaWhip": 0xFFFFEFD5,
    "PeachPuff": 0xFFFFDAB9, "Peru": 0xFFCD853F, "Pink": 0xFFFFC0CB, "Plum": 0xFFDDA0DD,
    "PowderBlue": 0xFFB0E0E6, "Purple": 0xFF800080, "Red": 0xFFFF0000, "RosyBrown": 0xFFBC8F8F,
    "RoyalBlue": 0xFF4169E1, "SaddleBrown": 0xFF8B4513, "Salmon": 0xFFFA8072, "SandyBrown": 0xFFF4A460,
    "SeaGreen": 0xFF2E8B57, "SeaShell": 0xFFFFF5EE, "Sienna": 0xFFA0522D, "Silver": 0xFFC0C0C0,
    "SkyBlue": 0xFF87CEEB, "SlateBlue": 0xFF6A5ACD, "SlateGray": 0xFF708090, "Snow": 0xFFFFFAFA,
    "SpringGreen": 0xFF00FF7F, "SteelBlue": 0xFF4682B4, "Tan": 0xFFD2B48C, "Teal": 0xFF008080,
    "Thistle": 0xFFD8BFD8, "Tomato": 0xFFFF6347, "Transparent": 0x00FFFFFF, "Turquoise": 0xFF40E0D0,
    "Violet": 0xFFEE82EE, "Wheat": 0xFFF5DEB3, "White": 0xFFFFFFFF, "WhiteSmoke": 0xFFF5F5F5,
    "Yellow": 0xFFFFFF00, "YellowGreen": 0xFF9ACD32,
}  # fmt: skip

_COLORS_BY_LOWER = {name.lower(): argb for name, argb in WPF_COLORS.items()}
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")
_INTEGER = re.compile(r"[+-]?\d+\Z")
_SEPARATOR = re.compile(r"\s*,\s*|\s+")
_HEX_LENGTHS = {3: "RGB", 4: "ARGB", 6: "RRGGBB", 8: "AARRGGBB"}


def parse_value(text: str, dotnet_type: str) -> tuple[float, ...]:
    """Parse Shazzam/WPF text for a value of `dotnet_type` into shader units; ValueError if it is not one."""
    kind = _check_type(dotnet_type)
    s = text.strip()
    if kind == "Color":
        return _parse_color(s)
    if kind == "Int32":
        if not _INTEGER.match(s):
            raise ValueError(f"{text!r} is not an Int32 (a whole number such as 3 or -2)")
        n = int(s)
        if not -(2**31) <= n < 2**31:
            raise ValueError(f"{text!r} is out of Int32's range")
        return (float(n),)
    if kind == "Boolean":
        low = s.lower()
        if low in ("true", "1"):
            return (1.0,)
        if low in ("false", "0"):
            return (0.0,)
        raise ValueError(f"{text!r} is not a Boolean (true, false, 1 or 0)")
    values = _numbers(s, DOTNET_COMPONENTS[kind], kind, text)
    if kind == "Size" and any(v < 0 for v in values):
        raise ValueError(f"{text!r}: a Size cannot be negative")
    return values


def parse_user_value(text: str, dotnet_type: str) -> tuple[float, ...]:
    """`parse_value`, or plain comma/space separated numbers in shader units for any value.

    For a Color that is `r,g,b,a` (or `r,g,b` with alpha 1), each 0..1, so `0.2,0.4,0.6,1` works
    where WPF would want `#FF336699`.
    """
    try:
        return parse_value(text, dotnet_type)
    except ValueError as first:
        if dotnet_type != "Color":
            raise
        s = text.strip()
        parts = _SEPARATOR.split(s) if s else []
        if len(parts) not in (3, 4) or not all(_NUMBER.match(p) for p in parts):
            raise first from None
        values = tuple(float(p) for p in parts) + ((1.0,) if len(parts) == 3 else ())
        if not all(0.0 <= v <= 1.0 for v in values):
            raise ValueError(f"{text!r}: colour components in shader units must lie in 0..1") from None
        return values


def format_value(value: tuple[float, ...], dotnet_type: str) -> str:
    """The text `parse_value` reads back as the same value; colours as `#AARRGGBB`."""
    kind = _check_type(dotnet_type)
    n = DOTNET_COMPONENTS[kind]
    if len(value) != n:
        raise ValueError(f"a {kind} has {n} component(s), got {len(value)}")
    if kind == "Color":
        r, g, b, a = (color_byte(v) for v in value)
        return f"#{a:02X}{r:02X}{g:02X}{b:02X}"
    if kind == "Int32":
        return str(int(value[0]))
    if kind == "Boolean":
        return "true" if value[0] else "false"
    return ",".join(format_number(v) for v in value)


def format_number(v: float) -> str:
    """Shortest text that reads back as the same float: 0.5, 3, -1e-05."""
    if not math.isfinite(v):
        raise ValueError(f"{v} is not a finite number")
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(float(v))


def color_byte(v: float) -> int:
    """A colour component in shader units (0..1) as WPF's byte."""
    return max(0, min(255, round(v * 255)))


def _check_type(dotnet_type: str) -> str:
    if dotnet_type not in DOTNET_COMPONENTS:
        raise ValueError(f"unknown .NET type {dotnet_type!r} (one of {', '.join(DOTNET_COMPONENTS)})")
    return dotnet_type


def _numbers(s: str, count: int, kind: str, original: str) -> tuple[float, ...]:
    # (map over C functions, not generator expressions: a compile reads a dozen tag values)
    parts = _SEPARATOR.split(s) if s else []
    if len(parts) != count or not all(map(_NUMBER.match, parts)):
        what = "a number" if count == 1 else f"{count} numbers separated by ',' or spaces"
        raise ValueError(f"{original!r} is not a {kind} value (expected {what}, e.g. {_EXAMPLES[count]})")
    values = tuple(map(float, parts))
    if not all(map(math.isfinite, values)):
        raise ValueError(f"{original!r} is too large a number")
    return values


_EXAMPLES = {1: "0.5", 2: "0.5,0.5", 3: "0,0.5,1", 4: "0,0.5,1,1"}


def _parse_color(s: str) -> tuple[float, ...]:
    if s.lower().startswith("sc#"):
        return _parse_scrgb(s)
    if s.startswith("#"):
        digits = s[1:]
        if len(digits) not in _HEX_LENGTHS or not re.fullmatch(r"[0-9A-Fa-f]+", digits):
            raise ValueError(f"{s!r} is not a colour: use #RGB, #ARGB, #RRGGBB or #AARRGGBB hex digits")
        if len(digits) <= 4:  # #RGB / #ARGB: each digit doubled, as WPF does
            digits = "".join(d * 2 for d in digits)
        if len(digits) == 6:
            digits = "FF" + digits
        argb = int(digits, 16)
    else:
        argb_or_none = _COLORS_BY_LOWER.get(s.lower())
        if argb_or_none is None:
            raise ValueError(f"{s!r} is not a colour: use a Colors name (Black, CornflowerBlue...), #AARRGGBB or sc#a,r,g,b")
        argb = argb_or_none
    a, r, g, b = ((argb >> shift) & 0xFF for shift in (24, 16, 8, 0))
    return (r / 255, g / 255, b / 255, a / 255)


def _parse_scrgb(s: str) -> tuple[float, ...]:
    """`sc#a,r,g,b` (or `sc#r,g,b`, alpha 1) in linear scRGB; WPF keeps sRGB bytes, so convert."""
    body = s[3:].strip()
    parts = _SEPARATOR.split(body) if body else []
    if len(parts) not in (3, 4) or not all(_NUMBER.match(p) for p in parts):
        raise ValueError(f"{s!r} is not an scRGB colour: use sc#a,r,g,b with numbers, e.g. sc#1,0.5,0.2,0")
    nums = [float(p) for p in parts]
    a, r, g, b = nums if len(nums) == 4 else [1.0, *nums]
    alpha = max(0, min(255, int(max(0.0, min(1.0, a)) * 255 + 0.5)))
    return (_sc_to_srgb(r) / 255, _sc_to_srgb(g) / 255, _sc_to_srgb(b) / 255, alpha / 255)


def _sc_to_srgb(v: float) -> int:
    """WPF's Color.ScRgbTosRgb: the sRGB transfer function, rounded to a byte."""
    if not v > 0.0:
        return 0
    if v <= 0.0031308:
        return int(255 * v * 12.92 + 0.5)
    if v < 1.0:
        return int(255 * (1.055 * v ** (1 / 2.4) - 0.055) + 0.5)
    return 255
