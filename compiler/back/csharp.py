"""The C# wrapper of an effect, shaped like Shazzam's: a ShaderEffect with one dependency property
per sampler and constant, a constructor that loads the .ps file, and CLR property wrappers.

Generated from metadata alone; byte-stable (same metadata and options, same text).
"""

from __future__ import annotations

from collections.abc import Callable

from ..metadata import ConstantInfo, EffectMetadata
from . import dotnet
from .dotnet import DotNetOptions, Resolved

TypeNamer = Callable[[str], str]  # framework type name -> how the code spells it

_CS_TYPES = {"Double": "double", "Single": "float", "Int32": "int", "Boolean": "bool"}


def generate_csharp(meta: EffectMetadata, options: DotNetOptions | None = None) -> str:
    """C# source for `meta`; dotnet.UnsafeNameError when a name or value cannot be written safely."""
    r = dotnet.resolve(meta, options or DotNetOptions())
    hidden = dotnet.hidden_types(meta)

    def t(name: str) -> str:  # a framework type, spelt in full where a property hides it
        return f"global::{dotnet.FRAMEWORK_TYPES[name]}.{name}" if name in hidden else name

    cls = meta.class_name
    out: list[tuple[int, str]] = [(0, line) for line in dotnet.header("//", meta.source_file)]
    out += [(0, ""), (0, f"namespace {r.namespace}"), (0, "{")]
    out += [(1, f"using {ns};") for ns in r.imports]
    out += [(0, "")]
    out += [(1, line) for line in dotnet.doc_comment("///", meta.description)]
    out += [(1, f"public class {cls} : {t('ShaderEffect')}"), (1, "{")]

    dp = t("DependencyProperty")
    for s in meta.samplers:
        out += [
            (2, f"public static readonly {dp} {s.property_name}Property = "
                f'{t("ShaderEffect")}.RegisterPixelShaderSamplerProperty("{s.property_name}", typeof({cls}), {s.register});'),
            (0, ""),
        ]  # fmt: skip
    metadata_type = t("UIPropertyMetadata" if r.target == "wpf" else "PropertyMetadata")
    for c in meta.constants:
        out += [
            (2, f"public static readonly {dp} {c.property_name}Property = "
                f'{dp}.Register("{c.property_name}", typeof({_type(c, t)}), typeof({cls}), '
                f"new {metadata_type}({_default(c, t)}, PixelShaderConstantCallback({c.register})));"),
            (0, ""),
        ]  # fmt: skip

    out += _constructor(r, t)
    for s in meta.samplers:
        out += [(0, "")] + _property(s.property_name, t("Brush"), dotnet.doc_comment("///", s.summary))
    for c in meta.constants:
        out += [(0, "")] + _property(c.property_name, _type(c, t), dotnet.doc_comment("///", c.summary))
    out += [(1, "}"), (0, "}")]
    return "".join((r.indent * level + text).rstrip() + "\n" for level, text in out)


def _constructor(r: Resolved, t: TypeNamer) -> list[tuple[int, str]]:
    uri = dotnet.string_literal(r.uri, '\\"')
    lines = [
        (2, f"public {r.meta.class_name}()"),
        (2, "{"),
        (3, f"{t('PixelShader')} pixelShader = new {t('PixelShader')}();"),
        (3, f"pixelShader.UriSource = new {t('Uri')}({uri}, {t('UriKind')}.{r.uri_kind});"),
        (3, "this.PixelShader = pixelShader;"),
        (0, ""),
    ]
    names = [s.property_name for s in r.meta.samplers] + [c.property_name for c in r.meta.constants]
    lines += [(3, f"this.UpdateShaderValue({name}Property);") for name in names]
    return lines + [(2, "}")]


def _property(name: str, type_name: str, doc: list[str]) -> list[tuple[int, str]]:
    return [(2, line) for line in doc] + [
        (2, f"public {type_name} {dotnet.csharp_identifier(name)}"),
        (2, "{"),
        (3, "get"),
        (3, "{"),
        (4, f"return (({type_name})(this.GetValue({name}Property)));"),
        (3, "}"),
        (3, "set"),
        (3, "{"),
        (4, f"this.SetValue({name}Property, value);"),
        (3, "}"),
        (2, "}"),
    ]


def _type(c: ConstantInfo, t: TypeNamer) -> str:
    return _CS_TYPES.get(c.dotnet_type) or t(c.dotnet_type)


def _default(c: ConstantInfo, t: TypeNamer) -> str:
    v = c.default
    kind = c.dotnet_type
    if kind == "Double":
        return f"((double)({dotnet.double_text(v[0])}D))"
    if kind == "Single":
        return f"((float)({dotnet.single_text(v[0])}F))"
    if kind == "Int32":
        return f"((int)({int(v[0])}))"
    if kind == "Boolean":
        return "true" if v[0] else "false"
    if kind == "Color":
        return f"{t('Color')}.FromArgb({', '.join(str(b) for b in dotnet.argb_bytes(v))})"
    return f"new {t(kind)}({', '.join(dotnet.double_text(x) + 'D' for x in v)})"
