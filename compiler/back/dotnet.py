"""What the C# and VB wrapper generators share: options, names, keywords, literals, doc text.

A shader file is input from strangers, and so is a metadata JSON file. Everything the generators
write that came from them goes through this module: identifiers are checked against
`[A-Za-z_][A-Za-z0-9_]*` and both languages' keywords, doc text is XML-escaped and cut at every
line terminator either language knows, numbers must be finite, and the one string literal (the
shader's URI) is built from checked parts only. What cannot be made safe raises `UnsafeNameError`.
"""

from __future__ import annotations

import math
import re
import struct
import unicodedata
from collections.abc import Callable
from dataclasses import dataclass

from ..metadata import DOTNET_COMPONENTS, ConstantInfo, EffectMetadata, SamplerInfo
from ..values import color_byte, format_number

IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_ASSEMBLY = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*\Z")
_FOLDER_SEGMENT = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*\Z")



def _words(text: str, *, lower: bool = False) -> frozenset[str]:
    return frozenset(w.lower() if lower else w for w in text.split())


CSHARP_KEYWORDS = _words(
    """abstract as base bool break byte case catch char checked class const continue decimal default
    delegate do double else enum event explicit extern false finally fixed float for foreach goto if
    implicit in int interface internal is lock long namespace new null object operator out override
    params private protected public readonly ref return sbyte sealed short sizeof stackalloc static
    string struct switch this throw true try typeof uint ulong unchecked unsafe ushort using virtual
    void volatile while __arglist __makeref __reftype __refvalue"""
)
# Contextual keywords: legal names, but not for a class or namespace we generate.
CSHARP_CONTEXTUAL = _words("add alias async await dynamic get global nameof partial record remove set value var when where yield")
VB_KEYWORDS = _words(
    """AddHandler AddressOf Alias And AndAlso As Boolean ByRef Byte ByVal Call Case Catch CBool
    CByte CChar CDate CDbl CDec Char CInt Class CLng CObj Const Continue CSByte CShort CSng CStr CType
    CUInt CULng CUShort Date Decimal Declare Default Delegate Dim DirectCast Do Double Each Else ElseIf
    End EndIf Enum Erase Error Event Exit False Finally For Friend Function Get GetType GetXMLNamespace
    Global GoSub GoTo Handles If Implements Imports In Inherits Integer Interface Is IsNot Let Lib Like
    Long Loop Me Mod Module MustInherit MustOverride MyBase MyClass NameOf Namespace Narrowing New Next
    Not Nothing NotInheritable NotOverridable Object Of On Operator Option Optional Or OrElse Out
    Overloads Overridable Overrides ParamArray Partial Private Property Protected Public RaiseEvent
    ReadOnly ReDim REM RemoveHandler Resume Return SByte Select Set Shadows Shared Short Single Static
    Step Stop String Structure Sub SyncLock Then Throw To True Try TryCast TypeOf UInteger ULong UShort
    Using Variant Wend When While Widening With WithEvents WriteOnly Xor""",
    lower=True,
)
# What a class deriving ShaderEffect inherits (the public and protected members the frameworks
# document), by target: member -> (what it is, the class that declares it). WPF's chain is Object,
# DispatcherObject, DependencyObject, Freezable, Animatable, Effect, ShaderEffect; Silverlight's
# Object, DependencyObject, Effect, ShaderEffect. tests/compiler/dotnet_stubs/ declares the same.
def _members(owner: str, kind: str, names: str) -> dict[str, tuple[str, str]]:
    return {name: (kind, owner) for name in names.split()}


_OBJECT = _members("Object", "method", "Equals Finalize GetHashCode GetType MemberwiseClone ReferenceEquals ToString")
_EFFECT = _members("Effect", "property", "EffectMapping ImplicitInput")
_SHADER_EFFECT = {
    **_members("ShaderEffect", "property", "DdxUvDdyUvRegisterIndex PaddingBottom PaddingLeft PaddingRight PaddingTop PixelShader"),
    **_members("ShaderEffect", "field", "PixelShaderProperty"),
    **_members("ShaderEffect", "method", "PixelShaderConstantCallback PixelShaderSamplerCallback RegisterPixelShaderSamplerProperty UpdateShaderValue"),
}
INHERITED: dict[str, dict[str, tuple[str, str]]] = {
    "wpf": {
        **_OBJECT,
        **_members("DispatcherObject", "property", "Dispatcher"),
        **_members("DispatcherObject", "method", "CheckAccess VerifyAccess"),
        **_members("DependencyObject", "property", "DependencyObjectType IsSealed"),
        **_members("DependencyObject", "method", "ClearValue CoerceValue GetLocalValueEnumerator GetValue InvalidateProperty "
                   "OnPropertyChanged ReadLocalValue SetCurrentValue SetValue ShouldSerializeProperty"),  # fmt: skip
        **_members("Freezable", "property", "CanFreeze IsFrozen"),
        **_members("Freezable", "event", "Changed"),
        **_members("Freezable", "method", "Clone CloneCore CloneCurrentValue CloneCurrentValueCore CreateInstance CreateInstanceCore "
                   "Freeze FreezeCore GetAsFrozen GetAsFrozenCore GetCurrentValueAsFrozen GetCurrentValueAsFrozenCore OnChanged "
                   "OnFreezablePropertyChanged ReadPreamble WritePostscript WritePreamble"),  # fmt: skip
        **_members("Animatable", "property", "HasAnimatedProperties"),
        **_members("Animatable", "method", "ApplyAnimationClock BeginAnimation GetAnimationBaseValue ShouldSerializeStoredWeakReferencePropertyValue"),
        **_EFFECT,
        **_SHADER_EFFECT,
    },
    "silverlight": {
        **_OBJECT,
        **_members("DependencyObject", "property", "Dispatcher"),
        **_members("DependencyObject", "method", "CheckAccess ClearValue GetAnimationBaseValue GetValue ReadLocalValue SetValue"),
        **_EFFECT,
        **_SHADER_EFFECT,
    },
}
# Inherited members a property may not hide even with `new`: the wrapper sets PixelShader itself,
# and a property hiding a method breaks every call of it (the wrapper's own GetValue included).
_NEEDED = frozenset({"pixelshader", "pixelshaderproperty"})
_INHERITED_BY_CASE = {t: {name.lower(): (name, *what) for name, what in members.items()} for t, members in INHERITED.items()}


def inherited_member(name: str, target: str, *, ignore_case: bool) -> tuple[str, str, str] | None:
    """(its exact name, what it is, the declaring class) of the member `name` names on `target`, or None."""
    found = _INHERITED_BY_CASE.get(target, _INHERITED_BY_CASE["wpf"]).get(name.lower())
    return found if found is not None and (ignore_case or found[0] == name) else None


def hides(name: str, target: str, *, ignore_case: bool) -> bool:
    """Whether a member called `name` hides an inherited one (C#: exact case; VB ignores it)."""
    return inherited_member(name, target, ignore_case=ignore_case) is not None


Taken = dict[str, tuple[str, str]]  # lower-cased name -> (the name, what it names)


def property_problem(name: str, taken: Taken, target: str) -> str | None:
    """Why a dependency property called `name` (its field `name`Property) would break the wrapper,
    or None. `taken` holds the names already used (the class, earlier properties and their
    fields), lower-cased: Visual Basic ignores case, so both languages do here."""
    if not IDENTIFIER.match(name):
        return "is not an identifier ([A-Za-z_][A-Za-z0-9_]*)"
    for member in (name, name + "Property"):
        found = inherited_member(member, target, ignore_case=True)
        if found is not None and (found[1] == "method" or member.lower() in _NEEDED):
            what = "method" if found[1] == "method" else "property the wrapper sets"
            return f"would hide {found[2]}.{found[0]}, a {what}"
        if member.lower() in taken:
            exact, what = taken[member.lower()]
            return f"clashes with {what}" + ("" if exact == member else " (Visual Basic ignores case)")
    return None


def take(taken: Taken, name: str) -> None:
    """Record the property `name` and its field as used (see property_problem)."""
    taken.setdefault(name.lower(), (name, f"the property {name!r}"))
    taken.setdefault((name + "Property").lower(), (name + "Property", f"the field {name + 'Property'!r} of {name!r}"))


def taken_by_class(class_name: str) -> Taken:
    return {class_name.lower(): (class_name, f"the class {class_name!r}")}


# Framework types the generated code names, with their namespaces (to qualify one a property hides).
FRAMEWORK_TYPES: dict[str, str] = {
    "Uri": "System",
    "UriKind": "System",
    "DependencyProperty": "System.Windows",
    "UIPropertyMetadata": "System.Windows",
    "PropertyMetadata": "System.Windows",
    "Point": "System.Windows",
    "Size": "System.Windows",
    "Vector": "System.Windows",
    "Brush": "System.Windows.Media",
    "Color": "System.Windows.Media",
    "ShaderEffect": "System.Windows.Media.Effects",
    "PixelShader": "System.Windows.Media.Effects",
    "Point3D": "System.Windows.Media.Media3D",
    "Vector3D": "System.Windows.Media.Media3D",
    "Point4D": "System.Windows.Media.Media3D",
}
# A class or namespace segment of one of these names would capture the wrapper's own references
# (C# resolves `using System...` inside `namespace X.System` against X.System first).
_USED_NAMES = frozenset(n.lower() for n in (*FRAMEWORK_TYPES, "System", "Global"))
WPF_IMPORTS = ("System", "System.Windows", "System.Windows.Media", "System.Windows.Media.Effects", "System.Windows.Media.Media3D")
SILVERLIGHT_IMPORTS = WPF_IMPORTS[:4]
SILVERLIGHT_TYPES = frozenset({"Double", "Single", "Point", "Size", "Color"})  # the book's Table 4-1
DEFAULT_NAMESPACE = "Shazzam.Shaders"


class UnsafeNameError(ValueError):
    """Metadata the generators refuse: a name or value that cannot be written safely."""


@dataclass(frozen=True)
class DotNetOptions:
    namespace: str | None = None  # overrides the metadata's namespace
    indent: str = "    "  # a tab or N spaces
    assembly: str | None = None  # of the pack URI; default: the namespace, as Shazzam does
    folder: str = ""  # project folder of the .ps file, e.g. "Shaders" or "Effects/Ps"
    target: str | None = None  # 'wpf' or 'silverlight'; default: the metadata's

    @staticmethod
    def indent_from(text: str) -> str:
        """`tabs` or a number of spaces (0..16), as the CLI and settings write it."""
        if text in ("tab", "tabs", "\t"):
            return "\t"
        if text.isdigit() and int(text) <= 16:
            return " " * int(text)
        raise ValueError(f"indentation must be 'tabs' or a number of spaces, not {text!r}")


@dataclass(frozen=True)
class Resolved:
    """Options and metadata checked and combined: what a generator writes from."""

    meta: EffectMetadata
    namespace: str
    indent: str
    target: str
    uri: str
    uri_kind: str  # 'Absolute' or 'Relative'
    imports: tuple[str, ...]


def resolve(meta: EffectMetadata, options: DotNetOptions) -> Resolved:
    """Check everything a generator will write; UnsafeNameError for the first thing that is not safe."""
    target = (options.target or meta.target).lower()
    if target not in ("wpf", "silverlight"):
        raise UnsafeNameError(f"unknown target {target!r} (wpf or silverlight)")
    if options.indent != "\t" and options.indent.strip(" "):
        raise UnsafeNameError("indentation must be a tab or spaces")
    namespace = options.namespace or meta.namespace or DEFAULT_NAMESPACE
    if not all(isinstance(x, str) for x in (meta.class_name, namespace, *(c.name for c in meta.constants), *(s.name for s in meta.samplers))):
        raise UnsafeNameError("a class, namespace or property name is not text")
    problems = name_problems(meta.class_name, namespace, [c.property_name for c in meta.constants], [s.property_name for s in meta.samplers], target)
    if problems:
        raise UnsafeNameError(problems[0][1])
    for c in meta.constants:
        if c.dotnet_type not in DOTNET_COMPONENTS:
            raise UnsafeNameError(f"{c.property_name}: unknown .NET type {c.dotnet_type!r}")
        if target == "silverlight" and c.dotnet_type not in SILVERLIGHT_TYPES:
            raise UnsafeNameError(f"{c.property_name}: Silverlight has no {c.dotnet_type}")
        if len(c.default) != DOTNET_COMPONENTS[c.dotnet_type] or not all(math.isfinite(v) for v in c.default):
            raise UnsafeNameError(f"{c.property_name}: bad default value {c.default!r}")
        if c.dotnet_type in ("Int32", "Boolean") and not -(2**31) <= c.default[0] < 2**31:
            raise UnsafeNameError(f"{c.property_name}: default out of range")
        if c.dotnet_type == "Size" and min(c.default) < 0:  # WPF's Size constructor would throw
            raise UnsafeNameError(f"{c.property_name}: a Size cannot be negative")
    for r in (*meta.constants, *meta.samplers):
        if type(r.register) is not int or not 0 <= r.register < 4096:
            raise UnsafeNameError(f"{r.property_name}: bad register {r.register!r}")
        if not isinstance(r.summary, str):
            raise UnsafeNameError(f"{r.property_name}: the summary is not text")
    if not isinstance(meta.description, str):
        raise UnsafeNameError("the description is not text")
    assembly = checked_assembly(options.assembly or namespace)
    path = "/".join([*folder_segments(options.folder), f"{meta.class_name}.ps"])
    if target == "wpf":
        uri, kind, imports = f"pack://application:,,,/{assembly};component/{path}", "Absolute", WPF_IMPORTS
    else:  # Silverlight knows no pack URIs: a relative resource URI
        uri, kind, imports = f"/{assembly};component/{path}", "Relative", SILVERLIGHT_IMPORTS
    return Resolved(meta, namespace, options.indent, target, uri, kind, imports)


def checked_assembly(name: str) -> str:
    """An assembly name for the pack URI, or UnsafeNameError."""
    if not isinstance(name, str) or not _ASSEMBLY.match(name):
        raise UnsafeNameError(f"assembly name {name!r} may hold only letters, digits, '_', '.' and '-'")
    return name


def folder_segments(folder: str) -> list[str]:
    """The project folder of the .ps as URI segments ('/' or '\\' between them), or UnsafeNameError."""
    segments = [s for s in str(folder).replace("\\", "/").split("/") if s]
    bad = next((s for s in segments if not _FOLDER_SEGMENT.match(s) or set(s) == {"."}), None)
    if bad is not None:
        raise UnsafeNameError(f"folder segment {bad!r} may hold only letters, digits, '_', '.' and '-'")
    return segments


def name_problems(class_name: str, namespace: str, constants: list[str], samplers: list[str], target: str = "wpf") -> list[tuple[str, str]]:
    """(name, message) for every class, namespace or property name that would break or hijack the code.

    compiler.effect renames what it finds here; metadata from elsewhere that has one is refused."""
    problems: list[tuple[str, str]] = []
    if not IDENTIFIER.match(class_name):
        problems.append((class_name, f"class name {class_name!r} is not an identifier ([A-Za-z_][A-Za-z0-9_]*)"))
    elif reason := unusable_type_name(class_name):
        problems.append((class_name, f"class name {class_name!r} is {reason}"))
    for seg in namespace.split("."):
        if not IDENTIFIER.match(seg):
            problems.append((namespace, f"namespace {namespace!r} is not a dotted name of identifiers"))
            break
        if reason := unusable_type_name(seg):
            problems.append((namespace, f"namespace {namespace!r}: {seg!r} is {reason}"))
            break
    taken = taken_by_class(class_name)
    for name in [*samplers, *constants]:
        if why := property_problem(name, taken, target):
            problems.append((name, f"property {name!r} {why}"))
        elif IDENTIFIER.match(name):
            take(taken, name)
    return problems


def unusable_type_name(name: str) -> str | None:
    """Why `name` cannot name the class or a namespace segment, or None when it can."""
    if _is_keyword(name, contextual=True):
        return "a C# or Visual Basic keyword"
    if name.lower() in _USED_NAMES:
        return "a framework name the wrapper itself uses"
    return None


def _is_keyword(name: str, *, contextual: bool = False) -> bool:
    return name in CSHARP_KEYWORDS or name.lower() in VB_KEYWORDS or (contextual and name in CSHARP_CONTEXTUAL)


def csharp_identifier(name: str) -> str:
    return "@" + name if name in CSHARP_KEYWORDS else name


def vb_identifier(name: str) -> str:
    return f"[{name}]" if name.lower() in VB_KEYWORDS else name


def hidden_types(meta: EffectMetadata) -> frozenset[str]:
    """Framework type names a property of the effect hides, so the code must spell them in full.

    A property of the very type it is named after (`Color Color`) hides nothing: both languages
    resolve `Color.FromArgb` to the type then.
    """
    types_by_name: dict[str, set[str]] = {}  # a property's name, lower-cased -> the types it has
    props = [(c.property_name, c.dotnet_type) for c in meta.constants] + [(s.property_name, "Brush") for s in meta.samplers]
    for p, t in props:
        types_by_name.setdefault(p.lower(), set()).add(t)
    return frozenset(name for name in FRAMEWORK_TYPES if types_by_name.get(name.lower(), {name}) - {name})


# --------------------------------------------------------------------------- literals and text
def double_text(v: float) -> str:
    """.NET's round-trip text for a double: 0, 3.5, 1E-05."""
    return format_number(_finite(v)).replace("e", "E")


def single_text(v: float) -> str:
    """The shortest text that reads back as the same 32-bit float."""
    f32 = _finite(struct.unpack("f", struct.pack("f", _finite(v)))[0])  # beyond 3.4e38 a Single is infinite
    for digits in range(1, 10):
        text = f"{f32:.{digits}g}"
        if struct.unpack("f", struct.pack("f", float(text)))[0] == f32:
            break
    return format_number(float(text)).replace("e", "E")


def argb_bytes(value: tuple[float, ...]) -> tuple[int, int, int, int]:
    r, g, b, a = (color_byte(_finite(v)) for v in value)
    return a, r, g, b


def _finite(v: float) -> float:
    if not isinstance(v, int | float) or not math.isfinite(v):
        raise UnsafeNameError(f"{v!r} is not a finite number")
    return float(v)


_LINE_BREAKS = re.compile(r"[\r\n\x0b\x0c\x85\u2028\u2029]")


def doc_lines(text: str) -> list[str]:
    """Text for XML doc comments: escaped, one entry per line, no character that ends a comment line.

    Control and format characters (bidi overrides included) become spaces, so a summary can
    neither end the comment nor make the code read differently from what compiles.
    """
    lines = []
    for raw in _LINE_BREAKS.split(text):
        # printable ASCII (nearly every summary) has none of those characters: no per-character look
        clean = raw if raw.isascii() and raw.isprintable() else "".join(
            " " if unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp", "Cs") else ch for ch in raw)
        clean = " ".join(clean.split())
        if clean:
            lines.append(clean.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;"))
    return lines


def doc_comment(prefix: str, text: str) -> list[str]:
    """`/// <summary>...</summary>` (or `'''`), one line or several; nothing for empty text."""
    lines = doc_lines(text)
    if not lines:
        return []
    if len(lines) == 1:
        return [f"{prefix} <summary>{lines[0]}</summary>"]
    return [f"{prefix} <summary>", *(f"{prefix} {ln}" for ln in lines), f"{prefix} </summary>"]


def string_literal(text: str, quote_escape: str) -> str:
    """A string literal of checked ASCII text; refuses anything else rather than trusting escapes."""
    if not (text.isascii() and text.isprintable()) or "\\" in text:  # printable ASCII: " " to "~"
        raise UnsafeNameError(f"{text!r} cannot be written as a string literal")
    return '"' + text.replace('"', quote_escape) + '"'


def header(prefix: str, source_file: object) -> list[str]:
    """The auto-generated banner, naming the shader file (its base name, with only safe characters)."""
    base = re.split(r"[\\/]", str(source_file))[-1]
    name = re.sub(r"[^A-Za-z0-9_.\- ]", "_", base)[:100] or "an HLSL pixel shader"
    rule = prefix + "-" * 78
    return [
        rule,
        f"{prefix} <auto-generated>",
        f"{prefix}     This code was generated by shazzam-compile from {name}.",
        f"{prefix}     Changes to this file are lost when the code is regenerated.",
        f"{prefix} </auto-generated>",
        rule,
    ]


# --------------------------------------------------------------------------- the class skeleton
Line = tuple[int, str]  # indentation level, text
TypeNamer = Callable[[str], str]  # framework type name -> how the code spells it


@dataclass(frozen=True)
class Language:
    """How one .NET language writes each part of the wrapper class; `generate` puts them in order.

    The parts get told whether a member hides an inherited one, and then declare it so (C#'s
    `new`, VB's `Shadows`): what both compilers ask for (CS0108, BC40004)."""

    comment: str  # line comment: "//" or "'"
    doc: str  # doc comment: "///" or "'''"
    qualifier: str  # before a framework type's namespace where a property hides its short name
    ignores_case: bool  # VB: a member hides whatever it names, in any case
    opening: Callable[[Resolved, TypeNamer], list[Line]]  # after the banner, up to the class body
    sampler_field: Callable[[SamplerInfo, Resolved, TypeNamer, bool], str]  # its dependency property; hiding?
    constant_field: Callable[[ConstantInfo, Resolved, TypeNamer, bool], str]
    constructor: Callable[[Resolved, TypeNamer], list[Line]]
    property: Callable[[str, str, list[str], bool], list[Line]]  # name, type, doc lines, hiding?: the CLR wrapper
    type_of: Callable[[ConstantInfo, TypeNamer], str]  # a constant's .NET type, as the language names it
    closing: tuple[Line, ...]


def generate(meta: EffectMetadata, options: DotNetOptions | None, lang: Language) -> str:
    """The wrapper class of `meta` in `lang`: banner, opening, one dependency property per sampler
    and constant, the constructor, the CLR properties, closing. UnsafeNameError when a name or
    value cannot be written safely."""
    r = resolve(meta, options or DotNetOptions())
    hidden = hidden_types(meta)

    def t(name: str) -> str:  # a framework type, spelt in full where a property hides it
        return f"{lang.qualifier}{FRAMEWORK_TYPES[name]}.{name}" if name in hidden else name

    def hiding(member: str) -> bool:
        return hides(member, r.target, ignore_case=lang.ignores_case)

    out: list[Line] = [(0, line) for line in header(lang.comment, meta.source_file)]
    out += lang.opening(r, t)
    for s in meta.samplers:
        out += [(2, lang.sampler_field(s, r, t, hiding(s.property_name + "Property"))), (0, "")]
    for c in meta.constants:
        out += [(2, lang.constant_field(c, r, t, hiding(c.property_name + "Property"))), (0, "")]
    out += lang.constructor(r, t)
    for s in meta.samplers:
        out += [(0, "")] + lang.property(s.property_name, t("Brush"), doc_comment(lang.doc, s.summary), hiding(s.property_name))
    for c in meta.constants:
        out += [(0, "")] + lang.property(c.property_name, lang.type_of(c, t), doc_comment(lang.doc, c.summary), hiding(c.property_name))
    out += lang.closing
    return "".join((r.indent * level + text).rstrip() + "\n" for level, text in out)


def property_names(meta: EffectMetadata) -> list[str]:
    """Every dependency property, samplers first: what the constructor updates."""
    return [s.property_name for s in meta.samplers] + [c.property_name for c in meta.constants]


def property_metadata_type(target: str) -> str:
    """WPF's constants take UIPropertyMetadata, Silverlight's (which lacks it) PropertyMetadata."""
    return "UIPropertyMetadata" if target == "wpf" else "PropertyMetadata"
