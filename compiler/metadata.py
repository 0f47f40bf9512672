"""Effect metadata: what the editor, the renderer and the code generators know of an effect.

This module is the data model and its JSON form (schema version 1, documented in
docs/metadata-schema.md). compiler.effect builds it from a checked module and its Shazzam tags.

Values are tuples of floats in *shader units*, whatever the .NET type:
Double/Single (v,), Point/Size/Vector (x, y), Point3D/Vector3D (x, y, z), Point4D (x, y, z, w),
Color (r, g, b, a) each 0..1 (a byte value / 255, straight alpha, as WPF's Color), Int32 (n,),
Boolean (0.0 or 1.0,). The runtime turns them into constant registers with WPF's rules; the code
generators turn them into C#/VB literals.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Any

SCHEMA_VERSION = 1

# .NET types a constant can map to, with the number of components of their value.
DOTNET_COMPONENTS: dict[str, int] = {
    "Double": 1,
    "Single": 1,
    "Point": 2,
    "Size": 2,
    "Vector": 2,
    "Point3D": 3,
    "Vector3D": 3,
    "Point4D": 4,
    "Color": 4,
    "Int32": 1,
    "Boolean": 1,
}


@dataclass(frozen=True)
class Location:
    file: str
    line: int
    column: int


@dataclass(frozen=True)
class SamplerInfo:
    name: str
    register: int  # sN
    hlsl_type: str  # 'sampler2D', 'sampler', ...
    summary: str = ""
    location: Location | None = None

    @property
    def property_name(self) -> str:
        """The dependency property's name: the sampler's name with a capital first letter."""
        return self.name[:1].upper() + self.name[1:]


@dataclass(frozen=True)
class ConstantInfo:
    name: str
    hlsl_type: str  # 'float', 'float2', 'float4', 'int', 'bool', ...
    register_kind: str  # 'c', 'i' or 'b'
    register: int
    register_count: int  # registers it occupies (1 for everything a dependency property can set)
    dotnet_type: str  # a key of DOTNET_COMPONENTS
    minimum: tuple[float, ...]
    maximum: tuple[float, ...]
    default: tuple[float, ...]
    summary: str = ""
    location: Location | None = None

    @property
    def property_name(self) -> str:
        return self.name[:1].upper() + self.name[1:]

    @property
    def register_name(self) -> str:
        return f"{self.register_kind}{self.register}"


@dataclass(frozen=True)
class EffectMetadata:
    class_name: str
    namespace: str
    description: str
    target: str  # 'wpf' or 'silverlight'
    profile: str  # 'ps_2_0' or 'ps_3_0'
    entry: str
    source_file: str
    samplers: tuple[SamplerInfo, ...] = field(default_factory=tuple)
    constants: tuple[ConstantInfo, ...] = field(default_factory=tuple)
    schema_version: int = SCHEMA_VERSION

    def constant(self, name: str) -> ConstantInfo | None:
        return next((c for c in self.constants if c.name == name or c.property_name == name), None)

    def sampler(self, name: str) -> SamplerInfo | None:
        return next((s for s in self.samplers if s.name == name or s.property_name == name), None)

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=2, ensure_ascii=False) + "\n"

    @classmethod
    def from_json(cls, text: str) -> EffectMetadata:
        data: dict[str, Any] = json.loads(text)
        version = data.get("schema_version")
        if version != SCHEMA_VERSION:
            raise ValueError(f"unsupported effect metadata schema version {version!r} (expected {SCHEMA_VERSION})")

        def loc(d: dict[str, Any] | None) -> Location | None:
            return Location(**d) if d else None

        samplers = tuple(SamplerInfo(**{**s, "location": loc(s.get("location"))}) for s in data["samplers"])
        constants = tuple(
            ConstantInfo(
                **{
                    **c,
                    "minimum": tuple(c["minimum"]),
                    "maximum": tuple(c["maximum"]),
                    "default": tuple(c["default"]),
                    "location": loc(c.get("location")),
                }
            )
            for c in data["constants"]
        )
        rest = {k: v for k, v in data.items() if k not in ("samplers", "constants")}
        return cls(**rest, samplers=samplers, constants=constants)
