"""Effect metadata from a checked module and its Shazzam tags: what becomes a dependency property.

The rules are Shazzam's (the book's chapter 6) and WPF's (chapter 4):
- float -> Double (`<type>` Single), float2 -> Point (Size, Vector), float3 -> Point3D (Vector3D),
  float4 -> Color (Point4D); on ps_3_0 an int on an i register -> Int32, a bool on a b register ->
  Boolean. Silverlight has Double, Single, Point, Size and Color only.
- Without tags a number runs 0..1 from 0, a vector (0,..)..(1,..) from (0,..), a colour
  #00000000..#FFFFFFFF from black. Tags override that; an HLSL initializer overrides `<defaultValue>`.
- Matrices, arrays and structs cannot be set by a dependency property: warned about, left out.
- The class is `<class>` or the file's stem + "Effect"; the namespace `<namespace>` or the
  caller's default; the target `<target>` or the caller's.
- Property names are Shazzam's: the s0 sampler is `Input` whatever the HLSL calls it (XAML written
  against Shazzam's wrappers sets `Input`), every other parameter its name with a capital first
  letter; a `<property>` tag names one explicitly. A name that would break the wrapper (hide a
  method or the PixelShader it sets, meet the class's or another property's name in any case) is
  renamed Name2, Name3, ... with a warning (SZ3107) that names the new name; one that merely
  hides an inherited property (`ImplicitInput`) is kept, and the wrappers declare it `new` /
  `Shadows`, with a warning (SZ3109). docs/wrappers.md has the rules.
"""

from __future__ import annotations

import math
import re
from dataclasses import replace
from itertools import count
from pathlib import PurePath
from typing import Any

from . import ir
from .back import dotnet
from .diagnostics import Diagnostics
from .metadata import DOTNET_COMPONENTS, ConstantInfo, EffectMetadata, Location, SamplerInfo, capitalised
from .source import SourceFile, Span
from .tags import FileTags, TagSet, read_tags
from .types import (
    ArrayType,
    MatrixType,
    SamplerType,
    ScalarKind,
    ScalarType,
    StructType,
    TextureType,
    VectorType,
)
from .values import color_byte, format_number, format_value, parse_value

W_NOT_SETTABLE = "SZ3101"  # a uniform no dependency property can set
W_BAD_VALUE = "SZ3102"  # a tag value that does not parse for the parameter's type
W_BAD_TYPE_TAG = "SZ3103"  # a <type> not allowed for the HLSL type / target
W_REGISTER_RANGE = "SZ3104"  # a register WPF does not accept
W_IMPLICIT_REGISTER = "SZ3105"  # no `: register(...)`
W_TARGET = "SZ3106"  # what Silverlight lacks, an unknown <target>
W_RENAMED = "SZ3107"  # a class, namespace or property renamed so that the wrappers compile
# SZ3108 (a property name the wrappers could not carry, an error) is no longer issued: such names are renamed.
W_HIDES = "SZ3109"  # a property hides an inherited member: the wrappers declare it `new` / `Shadows`
INPUT = "Input"  # Shazzam's name for the s0 sampler's property

ALTERNATIVES: dict[str, tuple[str, ...]] = {  # book Table 6-4: default type -> allowed <type>s
    "Double": ("Double", "Single"),
    "Point": ("Point", "Size", "Vector"),
    "Point3D": ("Point3D", "Vector3D"),
    "Color": ("Color", "Point4D"),
    "Int32": ("Int32",),
    "Boolean": ("Boolean",),
}
_BY_SIZE = {1: "Double", 2: "Point", 3: "Point3D", 4: "Color"}
_TYPE_ALIASES = {"float": "Single", "double": "Double", "int": "Int32", "bool": "Boolean"}
_SINGLE_MAX = 3.4028234663852886e38  # the largest finite 32-bit float
# WPF's register limits (ShaderEffect): ps_2_0 c0..c31 s0..s3; ps_3_0 c0..c223 s0..s7 i0..i15 b0..b15.
_LIMITS = {"ps_2_0": {"c": 32, "s": 4}, "ps_3_0": {"c": 224, "s": 8, "i": 16, "b": 16}}


def effect_metadata(
    compilation: Any,
    *,
    target: str = "wpf",
    namespace: str | None = None,
    class_name: str | None = None,
    diags: Diagnostics,
) -> EffectMetadata:
    """Metadata of a checked shader: a `Compilation` (its .module and .source) or a (module, source) pair.

    `namespace` and `target` are defaults that `<namespace>` and `<target>` tags override;
    `class_name`, when given, overrides `<class>`. Warnings and errors go to `diags`.
    """
    module, source = _unpack(compilation)
    # Declarations the checker already warned about (WPF's register limits): not said twice.
    said = {(id(d.span.file), d.span.start) for d in getattr(compilation, "diagnostics", ()) if d.span}
    cache: dict[int, FileTags] = {}
    early = getattr(compilation, "tags", None)  # the driver's reading of the main file's tags, if any
    if early is not None and early.tags.source is source.origin:
        cache[id(source.origin)] = early.tags
        diags.extend(early.warnings)  # what read_tags would have said here
    header = _file_tags(source, cache, diags).class_tags
    profile = module.profile

    target = _target(header, target, diags)
    if target == "silverlight" and profile != "ps_2_0":
        where = header.get("target")
        diags.warning(W_TARGET, f"Silverlight runs ps_2_0 shaders only, not {profile}", where.span if where else None)
    name = _class_name(header, class_name, source, diags)
    ns = _namespace(header, namespace, diags)

    samplers: list[SamplerInfo] = []
    constants: list[ConstantInfo] = []
    fixed: list[ConstantInfo] = []
    spans: dict[str, Span | None] = {}
    parameters = {id(v) for v in module.uniform_parameters}
    for var in module.uniforms:
        tags = _declaration_tags(var, cache, diags)
        if id(var) in parameters and not isinstance(var.type, SamplerType):
            info = _uniform_parameter(var, module, target, diags)
            if info is not None:
                fixed.append(info)
        elif isinstance(var.type, SamplerType):
            info = _sampler(var, tags, profile, said, diags)
            if info:
                samplers.append(info)
                spans[info.name] = var.span
        elif not isinstance(var.type, TextureType):  # effect-file textures have no value
            const = _constant(var, tags, profile, target, said, diags)
            if const:
                constants.append(const)
                spans[const.name] = var.span

    samplers, constants = _settle_names(name, target, samplers, constants, spans, diags)
    return EffectMetadata(
        class_name=name,
        namespace=ns,
        description=header.value("description") or "",
        target=target,
        profile=profile,
        entry=module.entry.name if module.entry else "main",
        source_file=source.name,
        samplers=tuple(samplers),
        constants=tuple(constants),
        uniform_parameters=tuple(fixed),
    )


def default_values(dotnet_type: str) -> tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]]:
    """(minimum, maximum, default) when no tag says otherwise, as Shazzam seeds its tester."""
    n = DOTNET_COMPONENTS[dotnet_type]
    if dotnet_type == "Color":
        return (0.0, 0.0, 0.0, 0.0), (1.0, 1.0, 1.0, 1.0), (0.0, 0.0, 0.0, 1.0)
    if dotnet_type == "Int32":
        return (0.0,), (10.0,), (0.0,)
    return (0.0,) * n, (1.0,) * n, (0.0,) * n


# --------------------------------------------------------------------------- pieces
def _unpack(compilation: Any) -> tuple[ir.Module, SourceFile]:
    if isinstance(compilation, tuple):
        module, source = compilation
    else:
        module, source = compilation.module, compilation.source
    if module is None:
        raise ValueError("effect_metadata needs a checked module (the compilation had errors)")
    return module, source


def _file_tags(file: SourceFile, cache: dict[int, FileTags], diags: Diagnostics) -> FileTags:
    origin = file.origin  # a #line view shares its file's text: read that once
    if id(origin) not in cache:
        cache[id(origin)] = read_tags(origin, diags)
    return cache[id(origin)]


def _declaration_tags(var: ir.Variable, cache: dict[int, FileTags], diags: Diagnostics) -> TagSet:
    if var.span is None:
        return TagSet()
    origin = var.span.file.origin
    return _file_tags(origin, cache, diags).for_declaration(origin.line_col(var.span.start)[0])


def _target(header: TagSet, default: str, diags: Diagnostics) -> str:
    if default.lower() not in ("wpf", "silverlight"):
        diags.warning(W_TARGET, f"unknown target {default!r} (WPF or Silverlight); using WPF", None)
        default = "wpf"
    tag = header.get("target")
    if tag is None:
        return default.lower()
    value = tag.value.strip().lower()
    if value in ("wpf", "silverlight"):
        return value
    diags.warning(W_TARGET, f"<target>{tag.value}</target>: expected WPF or Silverlight; using {default}", tag.span)
    return default.lower()


_NOT_IDENTIFIER = re.compile(r"[^A-Za-z0-9_]")  # compiled once: every compile names a class and a namespace


def _identifier(text: str) -> str:
    """Shazzam's GetValidId, ASCII only: every other character becomes '_', a leading digit gets one."""
    ident = _NOT_IDENTIFIER.sub("_", text.strip())
    return "_" + ident if not ident or ident[0].isdigit() else ident


def _class_name(header: TagSet, explicit: str | None, source: SourceFile, diags: Diagnostics) -> str:
    tag = header.get("class")
    if explicit:
        text, span = explicit, None
    elif tag and tag.value:
        text, span = tag.value, tag.span
    else:
        stem = PurePath(source.name).stem or "Shader"
        text, span = _identifier(stem[:1].upper() + stem[1:] + "Effect"), None  # `Shader.fx` makes `ShaderEffect`
    name = _identifier(text)
    why = "is not an identifier"
    if reason := dotnet.unusable_type_name(name):
        name, why = name + "Effect", f"is {reason}"
    if name != text:
        diags.warning(W_RENAMED, f"class name {text!r} {why}; using {name!r}", span)
    return name


def _namespace(header: TagSet, default: str | None, diags: Diagnostics) -> str:
    tag = header.get("namespace")
    text, span = (tag.value, tag.span) if tag and tag.value else (default or dotnet.DEFAULT_NAMESPACE, None)
    segments = [_identifier(seg) for seg in text.split(".")]
    ns = ".".join(seg + "_" if dotnet.unusable_type_name(seg) else seg for seg in segments)
    if ns != text:
        diags.warning(W_RENAMED, f"namespace {text!r} is not a dotted name of usable identifiers; using {ns!r}", span)
    return ns


def _settle_names(class_name: str, target: str, samplers: list[SamplerInfo], constants: list[ConstantInfo],
                  spans: dict[str, Span | None], diags: Diagnostics) -> tuple[tuple[SamplerInfo, ...], tuple[ConstantInfo, ...]]:
    """The property names the wrappers can carry: each that would break the class renamed (the
    first free of Name2, Name3, ...), each that hides an inherited member warned about."""
    taken = dotnet.taken_by_class(class_name)

    def settle(info: Any) -> Any:
        name, span = info.property_name, spans.get(info.name)
        why = dotnet.property_problem(name, taken, target)
        if why is not None:
            # no digit makes a non-identifier one (a .ps constant table names a sampler
            # `theSampler+theTexture`): its identifier first, then the first free Name2, Name3, ...
            base = name if dotnet.IDENTIFIER.match(name) else _identifier(name)
            new = base if dotnet.property_problem(base, taken, target) is None else next(
                f"{base}{n}" for n in count(2) if dotnet.property_problem(f"{base}{n}", taken, target) is None)
            diags.warning(W_RENAMED, f"property {name!r} {why}: the wrappers call it {new!r}", span)
            info = replace(info, property_name=new)
        for member in (info.property_name, info.property_name + "Property"):
            found = dotnet.inherited_member(member, target, ignore_case=True)
            if found is not None:
                diags.warning(W_HIDES, f"property {member!r} hides the inherited {found[2]}.{found[0]}: "
                              "the wrappers declare it `new` (C#) and `Shadows` (Visual Basic)", span)  # fmt: skip
        dotnet.take(taken, info.property_name)
        return info

    return tuple(settle(s) for s in samplers), tuple(settle(c) for c in constants)


def _property_name(var: ir.Variable, tags: TagSet, default: str, diags: Diagnostics) -> str:
    """`<property>` when it names an identifier, else `default`."""
    tag = tags.get("property")
    if tag is None:
        return default
    if dotnet.IDENTIFIER.match(tag.value):
        return tag.value
    diags.warning(W_BAD_VALUE, f"<property>{tag.value}</property> is not an identifier ([A-Za-z_][A-Za-z0-9_]*); using {default!r}", tag.span)
    return default


def _location(span: Span | None) -> Location | None:
    if not span:
        return None
    line, column = span.file.line_col(span.start)  # one look-up for both (span.line, span.column)
    return Location(span.file.name, line, column)


def _register_ok(var: ir.Variable, profile: str, said: set, diags: Diagnostics) -> bool:
    reg = var.register
    if reg is None:
        diags.warning(W_NOT_SETTABLE, f"'{var.name}' has no register; it gets no property", var.span)
        return False
    limit = _LIMITS.get(profile, _LIMITS["ps_3_0"]).get(reg.kind)
    if var.span is not None and (id(var.span.file), var.span.start) in said:
        limit = -1  # the checker has said it
    if limit is None:
        diags.warning(W_REGISTER_RANGE, f"'{var.name}' is on {reg}: WPF has no {reg.kind} registers for {profile}", var.span)
    elif reg.index >= limit >= 0:
        diags.warning(
            W_REGISTER_RANGE,
            f"'{var.name}' is on {reg}: WPF accepts {reg.kind}0..{reg.kind}{limit - 1} for {profile}",
            var.span,
        )
    if not var.register_explicit:
        diags.warning(
            W_IMPLICIT_REGISTER,
            f"'{var.name}' has no explicit register; it was given {reg} (write ': register({reg})' so the wrapper and the shader agree)",
            var.span,
        )
    return True


def _sampler(var: ir.Variable, tags: TagSet, profile: str, said: set, diags: Diagnostics) -> SamplerInfo | None:
    if not _register_ok(var, profile, said, diags):
        return None
    assert var.register is not None
    default = INPUT if var.register.index == 0 else capitalised(var.name)
    name = _property_name(var, tags, default, diags)
    return SamplerInfo(var.name, var.register.index, var.type.hlsl_name, tags.value("summary") or "", _location(var.span), name)


def _constant(var: ir.Variable, tags: TagSet, profile: str, target: str, said: set, diags: Diagnostics) -> ConstantInfo | None:
    t = var.type
    if isinstance(t, MatrixType | ArrayType | StructType):
        what = "a matrix" if isinstance(t, MatrixType) else "an array" if isinstance(t, ArrayType) else "a struct"
        diags.warning(W_NOT_SETTABLE, f"'{var.name}' is {what} ({t}): no dependency property can set it, so it gets none", var.span)
        return None
    if not isinstance(t, ScalarType | VectorType):
        diags.warning(W_NOT_SETTABLE, f"'{var.name}' ({t}) gets no property", var.span)
        return None
    if not _register_ok(var, profile, said, diags):
        return None
    assert var.register is not None
    default_type = _default_type(var, t, var.register.kind, target, diags)
    if default_type is None:
        return None
    dtype = _chosen_type(var, default_type, tags, target, diags)
    minimum, maximum, default = default_values(dtype)
    minimum = _tag_value(tags, "minValue", dtype, minimum, diags)
    maximum = _tag_value(tags, "maxValue", dtype, maximum, diags)
    default = _tag_value(tags, "defaultValue", dtype, default, diags)
    initial = _initializer_value(var, dtype, diags)
    if initial is not None:
        default = initial
    return ConstantInfo(
        name=var.name,
        hlsl_type=t.hlsl_name,
        register_kind=var.register.kind,
        register=var.register.index,
        register_count=1,
        dotnet_type=dtype,
        minimum=minimum,
        maximum=maximum,
        default=default,
        summary=tags.value("summary") or "",
        location=_location(var.span),
        property_name=_property_name(var, tags, capitalised(var.name), diags),
    )


def _uniform_parameter(var: ir.Variable, module: ir.Module, target: str, diags: Diagnostics) -> ConstantInfo | None:
    """A `uniform` parameter of the entry point: a constant in a register that no property sets.
    Samplers are not here: WPF binds a sampler by its register, parameter or global alike."""
    t = var.type
    entry = module.entry.name if module.entry else "main"
    if not isinstance(t, ScalarType | VectorType) or var.register is None:
        diags.warning(W_NOT_SETTABLE, f"'{var.name}' is a uniform parameter of '{entry}' ({t}): nothing sets it", var.span)
        return None
    dtype = _default_type(var, t, var.register.kind, target, diags)
    if dtype is None:
        return None
    diags.warning(W_NOT_SETTABLE, f"'{var.name}' is a uniform parameter of '{entry}', not a global: no property of the "
                  f"wrapper can set it, so it reads 0 in WPF (and in the previews); declare it as a global "
                  f"('{t} {var.name} : register({var.register});') to get a property", var.span)
    minimum, maximum, _default = default_values(dtype)
    n = DOTNET_COMPONENTS[dtype]
    return ConstantInfo(
        name=var.name,
        hlsl_type=t.hlsl_name,
        register_kind=var.register.kind,
        register=var.register.index,
        register_count=1,
        dotnet_type=dtype,
        minimum=minimum,
        maximum=maximum,
        default=(0.0,) * n,  # what the register holds: nothing writes it
        location=_location(var.span),
    )


def _default_type(var: ir.Variable, t: ScalarType | VectorType, reg_kind: str, target: str, diags) -> str | None:
    size = 1 if isinstance(t, ScalarType) else t.size
    if reg_kind in ("i", "b") and target == "silverlight":
        diags.warning(W_TARGET, f"Silverlight has no {reg_kind} registers (nor Int32 or Boolean properties): '{var.name}' gets no property", var.span)
        return None
    if reg_kind in ("i", "b"):
        wanted = {"i": (ScalarKind.INT, ScalarKind.UINT), "b": (ScalarKind.BOOL,)}[reg_kind]
        if size == 1 and t.kind in wanted:
            return "Int32" if reg_kind == "i" else "Boolean"
        diags.warning(W_NOT_SETTABLE, f"'{var.name}' ({t}) on an {reg_kind} register: WPF sets only a scalar there", var.span)
        return None
    if reg_kind != "c":
        diags.warning(W_NOT_SETTABLE, f"'{var.name}' ({t}) is on register {var.register}, not a constant register", var.span)
        return None
    if size == 3 and target == "silverlight":
        diags.warning(W_TARGET, f"Silverlight has no .NET type for {t}: '{var.name}' gets no property", var.span)
        return None
    return _BY_SIZE[size]


def _chosen_type(var: ir.Variable, default_type: str, tags: TagSet, target: str, diags: Diagnostics) -> str:
    tag = tags.get("type")
    if tag is None:
        return default_type
    allowed = ALTERNATIVES[default_type]
    wanted = _TYPE_ALIASES.get(tag.value, tag.value)
    match = next((a for a in allowed if a.lower() == wanted.lower()), None)
    if match is None:
        diags.warning(
            W_BAD_TYPE_TAG,
            f"<type>{tag.value}</type> is not allowed for {var.type} (one of {', '.join(allowed)}); using {default_type}",
            tag.span,
        )
        return default_type
    if target == "silverlight" and match not in dotnet.SILVERLIGHT_TYPES:
        diags.warning(W_TARGET, f"<type>{tag.value}</type>: Silverlight has no {match}; using {default_type}", tag.span)
        return default_type
    return match


def _tag_value(tags: TagSet, name: str, dtype: str, fallback: tuple[float, ...], diags: Diagnostics) -> tuple[float, ...]:
    tag = tags.get(name)
    if tag is None:
        return fallback
    try:
        value = parse_value(tag.value, dtype)
        if not _representable(dtype, value):
            raise ValueError(f"{tag.value.strip()!r} is out of {dtype}'s range")
        return value
    except ValueError as e:
        diags.warning(W_BAD_VALUE, f"<{name}>: {e}; using {format_value(fallback, dtype)}", tag.span)
        return fallback


def _representable(dtype: str, values: tuple[float, ...] | list[float]) -> bool:
    """Whether the wrappers can write these as a literal of `dtype` (a Single overflows at 3.4e38)."""
    if not all(map(math.isfinite, values)):  # (in C: asked of every tag value)
        return False
    if dtype == "Single":
        return all(abs(v) <= _SINGLE_MAX for v in values)
    if dtype in ("Int32", "Boolean"):
        return all(-(2**31) <= v < 2**31 for v in values)
    return True


def _initializer_value(var: ir.Variable, dtype: str, diags: Diagnostics) -> tuple[float, ...] | None:
    if var.initializer is None:
        return None
    from .consteval import fold

    folded = fold(var.initializer)
    n = DOTNET_COMPONENTS[dtype]
    if folded is None or (len(folded) != 1 and len(folded) < n):
        diags.warning(W_BAD_VALUE, f"'{var.name}': the initializer is not a constant the property can take", var.initializer.span or var.span)
        return None
    comps = [float(x) for x in (folded * n if len(folded) == 1 else folded[:n])]
    if not _representable(dtype, comps):
        shown = ", ".join(format_number(v) if math.isfinite(v) else str(v) for v in comps)
        diags.warning(W_BAD_VALUE, f"'{var.name}': the initializer ({shown}) is no {dtype} value; the property starts at its default",
                      var.initializer.span or var.span)  # fmt: skip
        return None
    if dtype == "Color":  # a WPF Color holds bytes
        return tuple(color_byte(v) / 255 for v in comps)
    if dtype == "Size":  # and a Size cannot be negative
        return tuple(max(0.0, v) for v in comps)
    if dtype == "Int32":
        return tuple(float(int(v)) for v in comps)
    if dtype == "Boolean":
        return tuple(1.0 if v else 0.0 for v in comps)
    return tuple(comps)
