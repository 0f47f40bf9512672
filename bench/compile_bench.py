"""Table 1: full-compile latency, ours against the Khronos pipeline, on the same files."""

from __future__ import annotations

import shutil
import statistics
import subprocess
import tempfile
from pathlib import Path

from corpus import Shader
from shazzam.compiler.pipeline import BuildOptions, build_effect
from timing import median_time, ms, table


def _ours(shader: Shader) -> None:
    build = build_effect(shader.source, shader.name, BuildOptions(profile=shader.profile))
    if build.glsl is None or build.csharp is None or build.vb is None:
        raise RuntimeError(f"{shader.name} did not compile")


def _khronos(path: Path, spv: Path) -> None:
    subprocess.run(
        ["glslangValidator", "-D", "--hlsl-dx9-compatible", "-S", "frag", "-e", "main", "-V", "-o", str(spv), str(path)],
        check=True,
        capture_output=True,
    )
    subprocess.run(["spirv-cross", str(spv), "--version", "330", "--no-es"], check=True, capture_output=True)


def run(shaders: list[Shader], repeats: int) -> tuple[str, dict[str, float]]:
    have_khronos = shutil.which("glslangValidator") and shutil.which("spirv-cross")
    rows, ours_all, theirs_all, ratios = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for shader in shaders:
            try:
                ours = median_time(lambda s=shader: _ours(s), repeats, warmup=1)
            except RuntimeError:
                rows.append([shader.name, "does not compile", "", ""])
                continue
            theirs = None
            if have_khronos:
                path = Path(tmp) / "shader.fx"
                # glslang rejects a UTF-8 BOM that fxc accepts (NOTES.md): give it none.
                path.write_text(shader.source.lstrip("\ufeff"), encoding="utf-8")
                try:
                    theirs = median_time(lambda p=path: _khronos(p, Path(tmp) / "x.spv"), max(1, repeats // 4), warmup=0)
                except subprocess.CalledProcessError:
                    theirs = None
            ours_all.append(ours)
            cells = [shader.name, ms(ours)]
            if theirs is not None:
                theirs_all.append(theirs)
                ratios.append(theirs / ours)
                cells += [ms(theirs), f"{theirs / ours:.1f}x"]
            else:
                cells += ["fails" if have_khronos else "n/a", ""]
            rows.append(cells)
    summary = {
        "median_ours_ms": statistics.median(ours_all) * 1000 if ours_all else float("nan"),
        "median_khronos_ms": statistics.median(theirs_all) * 1000 if theirs_all else float("nan"),
        "median_ratio": statistics.median(ratios) if ratios else float("nan"),
        "min_ratio": min(ratios) if ratios else float("nan"),
        "count": len(ours_all),
    }
    text = (
        "Full compile = preprocess, parse, check, metadata, GLSL, C# and VB (`build_effect`). Khronos = "
        "`glslangValidator --hlsl-dx9-compatible` + `spirv-cross --version 330` (two processes, as a build "
        f"would run them). Medians of {repeats} runs (Khronos {max(1, repeats // 4)}).\n\n"
        f"**Overall: median {summary['median_ours_ms']:.2f} ms ours, {summary['median_khronos_ms']:.2f} ms Khronos; "
        f"median ratio {summary['median_ratio']:.1f}x, worst {summary['min_ratio']:.1f}x over {summary['count']} shaders.**\n\n"
        "<details><summary>Per shader</summary>\n\n"
        + table(["shader", "ours (ms)", "Khronos (ms)", "ratio"], rows)
        + "\n\n</details>"
    )
    return text, summary
