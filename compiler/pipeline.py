"""The full compile: HLSL text to IR, metadata, GLSL and both .NET wrappers, in one call.

This is what the editor runs on every pause in typing, what `shazzam-compile` and the renderer
build on, and what the benchmark times. Pure Python, no GL and no Qt: safe on a worker thread.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .back.csharp import generate_csharp
from .back.dotnet import DotNetOptions, UnsafeNameError
from .back.glsl import GlslShader, emit_glsl
from .back.vb import generate_vb
from .diagnostics import Diagnostic, Diagnostics, Severity
from .driver import Compilation, compile_hlsl
from .effect import effect_metadata
from .metadata import EffectMetadata


@dataclass(frozen=True)
class BuildOptions:
    profile: str = "ps_2_0"
    target: str = "wpf"  # or 'silverlight'
    namespace: str | None = None
    class_name: str | None = None
    indent: str = "    "
    assembly: str | None = None  # of the pack URI; None: the namespace, as Shazzam does
    folder: str = ""
    include_dirs: tuple[str, ...] = ()
    entry: str = "main"
    languages: tuple[str, ...] = ("cs", "vb")
    glsl: bool = True


@dataclass
class Build:
    compilation: Compilation
    diagnostics: list[Diagnostic] = field(default_factory=list)
    metadata: EffectMetadata | None = None
    glsl: GlslShader | None = None
    csharp: str | None = None
    vb: str | None = None

    @property
    def ok(self) -> bool:
        return not any(d.severity is Severity.ERROR for d in self.diagnostics)


def build_effect(text: str, filename: str = "Effect.fx", options: BuildOptions | None = None) -> Build:
    options = options or BuildOptions()
    compilation = compile_hlsl(
        text,
        filename,
        profile=options.profile,
        entry=options.entry,
        include_dirs=options.include_dirs,
    )
    build = Build(compilation, list(compilation.diagnostics))
    if compilation.module is None or not compilation.ok:
        return build
    diags = Diagnostics()
    build.metadata = effect_metadata(
        compilation,
        target=options.target,
        namespace=options.namespace,
        class_name=options.class_name,
        diags=diags,
    )
    if options.glsl:
        build.glsl = emit_glsl(compilation.module, diags=diags)
    if not diags.has_errors:
        # The namespace option is a default that a <namespace> tag overrides: it went into the
        # metadata above, so the wrappers take the metadata's.
        dotnet = DotNetOptions(
            indent=options.indent,
            assembly=options.assembly,
            folder=options.folder,
            target=options.target,
        )
        try:
            if "cs" in options.languages:
                build.csharp = generate_csharp(build.metadata, dotnet)
            if "vb" in options.languages:
                build.vb = generate_vb(build.metadata, dotnet)
        except UnsafeNameError as e:
            diags.error("SZ4000", str(e), None)
    build.diagnostics.extend(diags)
    return build
