"""Differential test: our GLSL against Khronos glslang's translation of the same HLSL.

For every shader of tests/compiler/diff_corpus (one per trap, plus typical effects) and every
sample of samples/**/*.fx our compiler accepts, both translations are wrapped into our ABI (same
uv, same constant registers, same textures), rendered at 64x64 on llvmpipe into float targets
and compared within 1/255.

glslang's documented mistakes (see ../shared/NOTES.md) are handled two ways:
- the trap shaders are run as they are, and the test asserts both answers explicitly: ours is
  HLSL's (fxc's) X, glslang's is the mistaken Y;
- everything else reaches glslang behind `FXC_PRELUDE`, macros that give fxc's meaning to the
  intrinsics glslang translates differently, so that only real differences remain.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from glsl_harness import render, uv_grid
from shazzam.compiler.back.glsl import GlslShader, emit_glsl
from shazzam.compiler.driver import compile_file

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "compiler" / "diff_corpus"
SIZE = (64, 64)
TOLERANCE = 1 / 255

# fxc's meaning of the intrinsics glslang maps to GLSL built-ins with other semantics.
FXC_PRELUDE = """\
#define fmod(x, y) ((x) - (y) * trunc((x) / (y)))
#define pow(x, y) exp2((y) * log2(abs(x)))
#define sqrt(x) (1.0 / rsqrt(abs(x)))
#define rsqrt(x) rsqrt(abs(x))
#define log(x) log(abs(x))
#define log2(x) log2(abs(x))
#define log10(x) log10(abs(x))
#line 1
"""

# Messages glslang prints for HLSL it cannot translate (its limits, not our bugs).
GLSLANG_LIMITS = ("Missing functionality",)


def profile_of(text: str) -> str:
    return "ps_3_0" if "ps_3_0" in "\n".join(text.splitlines()[:3]) else "ps_2_0"


def checked(path: Path):
    """The file's checked module, or None when our front end rejects it."""
    comp = compile_file(path, profile=profile_of(path.read_text(encoding="utf-8-sig")))
    return comp.module if comp.module is not None and not comp.errors else None


def ours(path: Path) -> GlslShader | None:
    module = checked(path)
    return emit_glsl(module) if module is not None else None  # a back-end failure fails the test


def glslang(path: Path, tmp: Path, prelude: str = FXC_PRELUDE) -> tuple[str | None, str]:
    """(GLSL in our ABI, glslang's messages); None when glslang cannot translate the file."""
    src = tmp / path.name
    src.write_text(prelude + path.read_text(encoding="utf-8-sig"), encoding="utf-8")
    spv = tmp / "x.spv"
    run = subprocess.run(
        ["glslangValidator", "-D", "--hlsl-dx9-compatible", "-S", "frag", "-e", "main", "-V", f"-I{path.parent}",
         "-o", str(spv), str(src)],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    messages = run.stdout + run.stderr
    if run.returncode != 0 or "Missing functionality" in messages or not spv.exists():
        return None, messages
    cross = subprocess.run(
        ["spirv-cross", str(spv), "--version", "330", "--no-es", "--flatten-ubo"],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    if cross.returncode != 0:
        return None, messages + cross.stderr
    return to_our_abi(cross.stdout), messages


def to_our_abi(glsl: str) -> str:
    """glslang's conventions -> ours: _Global[N] is c register N, a binding-N sampler is unit N."""
    glsl = re.sub(r"\b_Global\b", "shz_c", glsl)
    for binding, name in re.findall(r"layout\(binding = (\d+)\) uniform \w+ (\w+);", glsl):
        glsl = re.sub(rf"\b{name}\b", f"shz_s{binding}", glsl)
    defines = []
    for decl, gl_type, name in re.findall(r"^((?:layout\([^)]*\) )?in (float|vec[234]) (\w+);)$", glsl, re.M):
        value = {"float": "shz_uv.x", "vec2": "shz_uv", "vec3": "vec3(shz_uv, 0.0)",
                 "vec4": "vec4(shz_uv, 0.0, 1.0)"}[gl_type]  # fmt: skip
        glsl = glsl.replace(decl, "")
        defines.append(f"#define {name} {value}")
    lines = glsl.splitlines()
    header = max(i for i, line in enumerate(lines) if line.startswith("#")) + 1  # #version, #extension
    return "\n".join([*lines[:header], "in vec2 shz_uv;", *defines, *lines[header:]])


def inputs() -> dict:
    """The same constants and textures for both programs: smooth, distinct per unit."""
    rng = np.random.default_rng(7)
    regs = np.array([[0.3 + 0.1 * (k % 7), 0.6 - 0.05 * (k % 9), 0.25, 0.8] for k in range(224)])
    u, v = uv_grid((32, 32))
    textures = {}
    for unit in range(8):
        phase = rng.uniform(0, 6.28, 3)
        rgb = 0.5 + 0.5 * np.sin(np.stack([u * 7 + phase[0], v * 5 + phase[1], (u + v) * 4 + phase[2]], -1))
        alpha = 0.6 + 0.4 * np.cos(u * 3 + unit)[..., None]
        textures[unit] = np.concatenate([rgb * alpha, alpha], -1)
    return {"constants": regs, "ints": np.tile([[3, 0, 1, 0]], (16, 1)), "bools": [1] * 16, "textures": textures,
            "nearest": False}  # fmt: skip


def sample_files() -> list[Path]:
    return sorted(p for p in (ROOT / "samples").glob("**/*.fx") if checked(p) is not None)


needs_glslang = pytest.mark.skipif(
    shutil.which("glslangValidator") is None or shutil.which("spirv-cross") is None,
    reason="Khronos glslangValidator / spirv-cross are not installed",
)

TRAPS = {"fmod_negative", "float_remainder", "const_remainder", "matrix_swizzle", "pow_negative", "sqrt_negative",
         "log_negative", "int_division"}  # fmt: skip
GENERIC = sorted(p for p in CORPUS.glob("*.fx") if p.stem not in TRAPS)


def compare(path: Path, tmp: Path) -> None:
    mine = ours(path)
    assert mine is not None, f"{path.name} does not compile"
    theirs, messages = glslang(path, tmp)
    if theirs is None:
        assert any(limit in messages for limit in GLSLANG_LIMITS), f"glslang failed on {path.name}:\n{messages}"
        assert np.isfinite(render(mine, SIZE, **inputs())).all()
        return
    a, b = render(mine, SIZE, **inputs()), render(theirs, SIZE, **inputs())
    worst = np.nanmax(np.abs(a - b))
    assert np.array_equal(np.isnan(a), np.isnan(b)) and worst <= TOLERANCE, (
        f"{path.name}: ours and glslang differ by {worst:.4f}\n--- ours ---\n{mine.source}\n--- glslang ---\n{theirs}"
    )


@needs_glslang
@pytest.mark.parametrize("path", GENERIC, ids=lambda p: p.stem)
def test_corpus_shader_renders_as_glslang_translates_it(path, tmp_path):
    compare(path, tmp_path)


@needs_glslang
@pytest.mark.parametrize("path", sample_files(), ids=lambda p: str(p.relative_to(ROOT / "samples")))
def test_sample_renders_as_glslang_translates_it(path, tmp_path):
    compare(path, tmp_path)


# --------------------------------------------------------------------------- the traps
U, V = uv_grid(SIZE)


def both(name: str, tmp: Path) -> tuple[np.ndarray, np.ndarray | None]:
    path = CORPUS / f"{name}.fx"
    mine = ours(path)
    assert mine is not None
    theirs, _ = glslang(path, tmp, prelude="")
    return render(mine, SIZE, **inputs()), (render(theirs, SIZE, **inputs()) if theirs else None)


def floor_mod(x, y):
    return x - y * np.floor(x / y)


@needs_glslang
def test_fmod_ours_keeps_the_sign_of_x_glslang_floors(tmp_path):
    a, b = both("fmod_negative", tmp_path)
    x = U * 4 - 2
    np.testing.assert_allclose(a[..., 0], np.fmod(x, 0.75) + 0.5, atol=1e-5)
    np.testing.assert_allclose(a[..., 1], np.fmod(-V, 0.3) + 0.5, atol=1e-5)
    np.testing.assert_allclose(b[..., 0], floor_mod(x, 0.75) + 0.5, atol=1e-5)
    assert np.abs(a - b).max() > 0.1


@needs_glslang
def test_float_remainder_ours_truncates_glslang_floors(tmp_path):
    a, b = both("float_remainder", tmp_path)
    x = (U - 0.5) * 3
    np.testing.assert_allclose(a[..., 0], np.fmod(x, 0.7) + 0.5, atol=1e-5)
    np.testing.assert_allclose(b[..., 0], floor_mod(x, 0.7) + 0.5, atol=1e-5)
    np.testing.assert_allclose(a[..., 1], np.fmod(V * -2, 0.45) + 0.5, atol=1e-5)


@needs_glslang
def test_constant_remainder_ours_is_half_glslang_folds_to_one_and_a_half(tmp_path):
    a, b = both("const_remainder", tmp_path)
    np.testing.assert_allclose(a[..., 0], 0.5)
    np.testing.assert_allclose(b[..., 0], 1.5)


@needs_glslang
def test_matrix_swizzles_ours_select_elements_glslang_cannot(tmp_path):
    a, b = both("matrix_swizzle", tmp_path)
    expect = np.stack([np.full_like(U, 0.1), np.full_like(U, 0.5), np.full_like(U, 0.8), U], -1)
    np.testing.assert_allclose(a, expect, atol=1e-6)
    assert b is None or not np.allclose(b, expect, atol=1 / 255)


@needs_glslang
def test_pow_of_a_negative_base_ours_uses_the_absolute_value(tmp_path):
    a, b = both("pow_negative", tmp_path)
    x = U * 2 - 1
    np.testing.assert_allclose(a[..., 0], x**2, atol=1e-5)
    np.testing.assert_allclose(a[..., 1], np.abs(x) ** 3, atol=1e-5)
    neg = x < 0
    assert not np.allclose(b[..., 1][neg], np.abs(x[neg]) ** 3, atol=1 / 255)  # GLSL pow: undefined, not |x|^3


@needs_glslang
def test_sqrt_of_a_negative_ours_is_the_root_of_the_absolute_value(tmp_path):
    a, b = both("sqrt_negative", tmp_path)
    x = U * 2 - 1
    np.testing.assert_allclose(a[..., 0], np.sqrt(np.abs(x)), atol=1e-5)
    np.testing.assert_allclose(a[..., 1], 0.5 / np.sqrt(np.abs(x + 2)), atol=1e-5)
    np.testing.assert_array_equal(a[..., 2], 0.0)
    neg = x < 0
    assert not np.allclose(b[..., 0][neg], np.sqrt(np.abs(x[neg])), atol=1 / 255, equal_nan=False)


@needs_glslang
def test_log_of_a_negative_ours_takes_the_absolute_value(tmp_path):
    a, b = both("log_negative", tmp_path)
    x = np.abs(U * 2 - 1.03)
    np.testing.assert_allclose(a[..., :3], np.stack([np.log2(x), np.log(x), np.log10(x)], -1) * 0.1 + 0.5, atol=1e-5)
    neg = (U * 2 - 1.03) < 0
    assert not np.allclose(b[..., 0][neg], np.log2(x[neg]) * 0.1 + 0.5, atol=1 / 255)


@needs_glslang
def test_integer_remainder_ours_keeps_the_dividends_sign_glslang_is_undefined(tmp_path):
    """GLSL leaves int % undefined for negative operands; llvmpipe happens to compute an unsigned
    remainder of the two's complement bits (-1 % 3 = 0), so glslang's plain `%` is wrong there."""
    a, b = both("int_division", tmp_path)
    x, y = np.floor(U * 16) - 8, np.floor(V * 4) + 2
    expected = np.stack([np.trunc(x / y), np.fmod(x, y), np.fmod(-x, 3)], -1) * 0.1 + 0.5
    np.testing.assert_allclose(a[..., :3], expected, atol=1e-6)
    np.testing.assert_allclose(b[..., 1][x >= 0], expected[..., 1][x >= 0], atol=1e-6)
    negative = (x < 0) & (np.fmod(x, y) != 0)
    assert not np.allclose(b[..., 1][negative], expected[..., 1][negative], atol=1 / 255)
