"""Helpers for the runtime tests: hand-written GLSL following docs/ARCHITECTURE.md's ABI and
hand-built metadata, so the runtime is tested apart from the compiler."""

from __future__ import annotations

from shazzam.compiler.metadata import ConstantInfo, EffectMetadata, SamplerInfo


def fragment(body: str, *, constants: int = 0, ints: int = 0, bools: int = 0, samplers: int = 0) -> str:
    """A fragment shader in the ABI's shape around a main() body."""
    lines = ["#version 330 core", "in vec2 shz_uv;", "out vec4 shz_color;"]
    if constants:
        lines.append(f"uniform vec4 shz_c[{constants}];")
    if ints:
        lines.append(f"uniform ivec4 shz_i[{ints}];")
    if bools:
        lines.append(f"uniform int shz_b[{bools}];")
    lines += [f"uniform sampler2D shz_s{n};" for n in range(samplers)]
    lines.append("void main() {")
    lines.append(body)
    lines.append("}")
    return "\n".join(lines) + "\n"


def constant(
    name: str, dotnet_type: str, register: int, default: tuple[float, ...], kind: str = "c",
    minimum: tuple[float, ...] | None = None, maximum: tuple[float, ...] | None = None,
) -> ConstantInfo:  # fmt: skip
    n = len(default)
    return ConstantInfo(
        name=name,
        hlsl_type="float" if n == 1 else f"float{n}",
        register_kind=kind,
        register=register,
        register_count=1,
        dotnet_type=dotnet_type,
        minimum=minimum if minimum is not None else (0.0,) * n,
        maximum=maximum if maximum is not None else (1.0,) * n,
        default=default,
    )


def metadata(constants: tuple[ConstantInfo, ...] = (), samplers: int = 1, profile: str = "ps_2_0") -> EffectMetadata:
    names = ["input", "texture2", "texture3", "texture4"]
    return EffectMetadata(
        class_name="TestEffect",
        namespace="Tests",
        description="",
        target="wpf",
        profile=profile,
        entry="main",
        source_file="test.fx",
        samplers=tuple(SamplerInfo(names[n], n, "sampler2D") for n in range(samplers)),
        constants=constants,
    )
