"""The Visual Basic wrapper of an effect: the same class as compiler.back.csharp writes, in VB.

Generated from metadata alone; byte-stable (same metadata and options, same text).
"""

from __future__ import annotations

from collections.abc import Callable

from ..metadata import ConstantInfo, EffectMetadata
from . import dotnet
from .dotnet import DotNetOptions, Resolved

TypeNamer = Callable[[str], str]  # framework type name -> how the code spells it

_VB_TYPES = {"Double": "Double", "Single": "Single", "Int32": "Integer", "Boolean": "Boolean"}


def generate_vb(meta: EffectMetadata, options: DotNetOptions | None = None) -> str:
    """VB source for `meta`; dotnet.UnsafeNameError when a name or value cannot be written safely."""
    r = dotnet.resolve(meta, options or DotNetOptions())
    hidden = dotnet.hidden_types(meta)

    def t(name: str) -> str:  # a framework type, spelt in full where a property hides it
        return f"Global.{dotnet.FRAMEWORK_TYPES[name]}.{name}" if name in hidden else name

    cls = meta.class_name
    out: list[tuple[int, str]] = [(0, line) for line in dotnet.header("'", meta.source_file)]
    out += [(0, "")] + [(0, f"Imports {ns}") for ns in r.imports]
    out += [(0, ""), (0, f"Namespace {r.namespace}"), (0, "")]
    out += [(1, line) for line in dotnet.doc_comment("'''", meta.description)]
    out += [(1, f"Public Class {cls}"), (2, f"Inherits {t('ShaderEffect')}"), (0, "")]

    dp = t("DependencyProperty")
    for s in meta.samplers:
        out += [
            (2, f"Public Shared ReadOnly {s.property_name}Property As {dp} = "
                f'{t("ShaderEffect")}.RegisterPixelShaderSamplerProperty("{s.property_name}", GetType({cls}), {s.register})'),
            (0, ""),
        ]  # fmt: skip
    metadata_type = t("UIPropertyMetadata" if r.target == "wpf" else "PropertyMetadata")
    for c in meta.constants:
        out += [
            (2, f"Public Shared ReadOnly {c.property_name}Property As {dp} = "
                f'{dp}.Register("{c.property_name}", GetType({_type(c, t)}), GetType({cls}), '
                f"New {metadata_type}({_default(c, t)}, PixelShaderConstantCallback({c.register})))"),
            (0, ""),
        ]  # fmt: skip

    out += _constructor(r, t)
    for s in meta.samplers:
        out += [(0, "")] + _property(s.property_name, t("Brush"), dotnet.doc_comment("'''", s.summary))
    for c in meta.constants:
        out += [(0, "")] + _property(c.property_name, _type(c, t), dotnet.doc_comment("'''", c.summary))
    out += [(1, "End Class"), (0, "End Namespace")]
    return "".join((r.indent * level + text).rstrip() + "\n" for level, text in out)


def _constructor(r: Resolved, t: TypeNamer) -> list[tuple[int, str]]:
    uri = dotnet.string_literal(r.uri, '""')
    # The local is not called `pixelShader`: VB ignores case, and that is the inherited property.
    lines = [
        (2, "Public Sub New()"),
        (3, "MyBase.New()"),
        (3, f"Dim shader As {t('PixelShader')} = New {t('PixelShader')}()"),
        (3, f"shader.UriSource = New {t('Uri')}({uri}, {t('UriKind')}.{r.uri_kind})"),
        (3, "Me.PixelShader = shader"),
        (0, ""),
    ]
    names = [s.property_name for s in r.meta.samplers] + [c.property_name for c in r.meta.constants]
    lines += [(3, f"Me.UpdateShaderValue({name}Property)") for name in names]
    return lines + [(2, "End Sub")]


def _property(name: str, type_name: str, doc: list[str]) -> list[tuple[int, str]]:
    return [(2, line) for line in doc] + [
        (2, f"Public Property {dotnet.vb_identifier(name)}() As {type_name}"),
        (3, "Get"),
        (4, f"Return CType(Me.GetValue({name}Property), {type_name})"),
        (3, "End Get"),
        (3, f"Set(ByVal value As {type_name})"),
        (4, f"Me.SetValue({name}Property, value)"),
        (3, "End Set"),
        (2, "End Property"),
    ]


def _type(c: ConstantInfo, t: TypeNamer) -> str:
    return _VB_TYPES.get(c.dotnet_type) or t(c.dotnet_type)


def _vb_double(v: float) -> str:
    text = dotnet.double_text(v)
    return (text if any(ch in text for ch in ".E") else text + ".0") + "R"


def _default(c: ConstantInfo, t: TypeNamer) -> str:
    v = c.default
    kind = c.dotnet_type
    if kind == "Double":
        return f"CType({_vb_double(v[0])}, Double)"
    if kind == "Single":
        return f"CType({dotnet.single_text(v[0])}F, Single)"
    if kind == "Int32":
        return f"CType({int(v[0])}, Integer)"
    if kind == "Boolean":
        return "True" if v[0] else "False"
    if kind == "Color":
        return f"{t('Color')}.FromArgb({', '.join(str(b) for b in dotnet.argb_bytes(v))})"
    return f"New {t(kind)}({', '.join(_vb_double(x) for x in v)})"
