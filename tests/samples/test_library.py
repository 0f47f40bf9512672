"""The sample library (everything under samples/): each effect compiles cleanly for its declared
profile, carries the Shazzam tags the editor and the wrapper generators need, has a unique class
name, and renders something sensible with its defaults (finite, not one flat colour, valid
premultiplied RGBA, different from its input), pinned by a golden image.

Each is compiled with the default profile ps_2_0; a ps_3_0 sample says so with a `<profile>` tag,
which must override that default. A file whose
defaults deliberately leave the picture unchanged says `// Identity: true` in its header.
Golden images live in tests/samples/golden/ (128x96, premultiplied RGBA8 stored as straight-alpha
PNG); `SHAZZAM_UPDATE_GOLDEN=1` rewrites them.
"""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
from samples_helpers import declared_profile
from shazzam.compiler.back.glsl import emit_glsl
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.driver import Compilation, compile_file
from shazzam.compiler.effect import effect_metadata
from shazzam.compiler.metadata import EffectMetadata
from shazzam.compiler.source import SourceFile
from shazzam.compiler.tags import FileTags, read_tags
from shazzam.compiler.types import SamplerType, TextureType
from shazzam.runtime.images import load_image, save_image

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = ROOT / "samples"
GOLDEN = Path(__file__).resolve().parent / "golden"
SIZE = (128, 96)  # (w, h)
UPDATE_GOLDEN = os.environ.get("SHAZZAM_UPDATE_GOLDEN") == "1"

_IDENTITY = re.compile(r"^\s*//\s*Identity:\s*true\b", re.MULTILINE | re.IGNORECASE)

SAMPLE_FILES = sorted(SAMPLES.rglob("*.fx"))


def _id(path: Path) -> str:
    return path.relative_to(SAMPLES).as_posix()


def compile_sample(path: Path) -> tuple[Compilation, EffectMetadata | None, list]:
    """Compilation, metadata (None if the compile failed) and every diagnostic of both steps."""
    compilation = compile_file(path, profile="ps_2_0")  # the default; a <profile> tag overrides it
    diagnostics = list(compilation.diagnostics)
    if not compilation.ok:
        return compilation, None, diagnostics
    diags = Diagnostics()
    metadata = effect_metadata(compilation, diags=diags)
    return compilation, metadata, diagnostics + list(diags)


def describe(diagnostics: list) -> str:
    return "\n".join(f"{d.severity.value} {d.code}: {d.message} ({d.span})" for d in diagnostics)


# --------------------------------------------------------------------------- synthetic inputs
def _grid(w: int, h: int) -> tuple[np.ndarray, np.ndarray]:
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    return (x + 0.5) / w, (y + 0.5) / h


def _hue(h: np.ndarray) -> np.ndarray:
    return np.clip(np.abs(((h[..., None] + np.array([0.0, 2 / 3, 1 / 3])) % 1.0) * 6.0 - 3.0) - 1.0, 0, 1)


def _premultiplied_uint8(rgb: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    straight = np.concatenate([np.clip(rgb, 0, 1), np.clip(alpha, 0, 1)[..., None]], axis=-1)
    straight[..., :3] *= straight[..., 3:4]
    return (straight * 255.0 + 0.5).astype(np.uint8)


def photo_like(w: int, h: int) -> np.ndarray:
    """A stand-in for a photo: every hue left to right, dark to light top to bottom, a bright
    sun, a hard-edged dark block, fine stripes (detail to sharpen or blur), a transparent corner
    and a band of partial transparency (premultiplied handling shows there)."""
    u, v = _grid(w, h)
    value = 0.15 + 0.8 * v
    rgb = _hue(u) * value[..., None] * 0.85 + (0.1 * value)[..., None]
    sun = np.clip(1.0 - np.hypot((u - 0.75) * 4 / 3, v - 0.3) / 0.12, 0, 1) ** 0.5
    rgb = rgb * (1 - sun[..., None]) + sun[..., None] * np.array([1.0, 0.97, 0.85])
    block = (np.abs(u - 0.25) < 0.1) & (np.abs(v - 0.65) < 0.12)
    rgb[block] = np.array([0.08, 0.1, 0.16])
    stripes = (np.abs(v - 0.12) < 0.06) & (u > 0.3)
    rgb[stripes] *= (0.6 + 0.4 * (np.sin(u * w * 1.7) > 0))[stripes][..., None]
    alpha = np.ones_like(u)
    alpha[(u < 0.12) & (v < 0.16)] = 0.0
    band = v > 0.9
    alpha[band] = np.clip(u * 1.2, 0, 1)[band]
    return _premultiplied_uint8(rgb, alpha)


def second_input(w: int, h: int) -> np.ndarray:
    """For s1: a smooth, opaque, different picture (concentric waves in warm and cool colours),
    usable as a second photo, a displacement or normal map, or a mask."""
    u, v = _grid(w, h)
    r = np.hypot(u - 0.4, v - 0.55)
    wave = 0.5 + 0.5 * np.cos(r * 28.0)
    rgb = np.stack([0.2 + 0.7 * wave, 0.3 + 0.5 * u, 0.9 - 0.6 * wave * v], axis=-1)
    return _premultiplied_uint8(rgb, np.ones_like(u))


def third_input(w: int, h: int) -> np.ndarray:
    """For s2 and s3: a soft checkerboard whose alpha falls off towards the right edge."""
    u, v = _grid(w, h)
    checks = ((np.floor(u * 8) + np.floor(v * 6)) % 2).astype(np.float64)
    rgb = np.stack([0.2 + 0.6 * checks, 0.7 - 0.4 * checks, 0.35 + 0.3 * v], axis=-1)
    return _premultiplied_uint8(rgb, 1.0 - 0.7 * u)


# --------------------------------------------------------------------------- fixtures
@pytest.fixture(scope="module")
def inputs(renderer) -> dict[int, tuple[np.ndarray, object]]:
    """Register -> (image, uploaded texture), uploaded once for the whole module."""
    images = {0: photo_like(*SIZE), 1: second_input(*SIZE), 2: third_input(*SIZE), 3: third_input(*SIZE)[:, ::-1]}
    return {n: (img, renderer.texture(np.ascontiguousarray(img))) for n, img in images.items()}


# --------------------------------------------------------------------------- library-wide checks
def test_library_has_at_least_seventy_samples_in_its_categories():
    categories = {p.relative_to(SAMPLES).parts[0] for p in SAMPLE_FILES}
    assert len(SAMPLE_FILES) >= 70
    assert {"colour", "distortion", "blur", "stylize", "generative"} <= categories


def test_class_names_are_unique_across_the_library():
    seen: dict[str, str] = {}
    clashes = []
    for path in SAMPLE_FILES:
        source = read_tags_of(path)
        name = source.class_tags.value("class")
        assert name, f"{_id(path)} has no <class> tag"
        if name in seen:
            clashes.append(f"{name}: {seen[name]} and {_id(path)}")
        seen[name] = _id(path)
    assert not clashes, "duplicate class names:\n" + "\n".join(clashes)


def test_no_sample_declares_its_profile_with_the_old_comment():
    """`// Profile: ps_3_0` was read by our tests only; the editor and the CLIs read `<profile>`."""
    old = [_id(p) for p in SAMPLE_FILES if re.search(r"^\s*//\s*Profile:", p.read_text(encoding="utf-8"), re.MULTILINE)]
    assert not old, "use /// <profile>ps_3_0</profile> instead of // Profile: in " + ", ".join(old)


def read_tags_of(path: Path) -> FileTags:
    return read_tags(SourceFile(str(path), path.read_text(encoding="utf-8")), Diagnostics())


# --------------------------------------------------------------------------- per-sample checks
@pytest.mark.parametrize("path", SAMPLE_FILES, ids=_id)
def test_sample_compiles_without_warnings_for_its_profile(path: Path):
    compilation, metadata, diagnostics = compile_sample(path)
    assert compilation.ok, f"{_id(path)} does not compile:\n{describe(diagnostics)}"
    assert not [d for d in diagnostics if d.severity.value != "note"], describe(diagnostics)
    assert metadata is not None
    assert metadata.profile == declared_profile(path.read_text(encoding="utf-8"))
    emit_glsl(compilation.module)  # the renderer's back end accepts it too


@pytest.mark.parametrize("path", SAMPLE_FILES, ids=_id)
def test_sample_is_accepted_by_the_khronos_reference_compiler(path: Path, tmp_path: Path):
    """A second opinion on validity: glslang's HLSL front end in DX9 mode."""
    result = subprocess.run(
        ["glslangValidator", "-D", "--hlsl-dx9-compatible", "-S", "frag", "-e", "main", "-V",
         "-o", str(tmp_path / "x.spv"), str(path)],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.parametrize("path", sorted((SAMPLES / "colour").glob("*.fx")), ids=_id)
def test_colour_sample_keeps_transparent_pixels_transparent(path: Path, renderer, inputs):
    """Colour effects work on straight colour and re-premultiply: where the input is fully
    transparent (and so is its neighbourhood) nothing may appear."""
    compilation, metadata, diagnostics = compile_sample(path)
    assert compilation.ok and metadata is not None, describe(diagnostics)
    effect = renderer.effect(emit_glsl(compilation.module), metadata)
    effect.set_input(0, inputs[0][1])
    out = effect.render(SIZE)
    alpha = inputs[0][0][..., 3]
    # Pixels whose whole 9x9 neighbourhood is transparent (glows may spill 4 pixels in).
    padded = np.pad(alpha, 4, constant_values=255)
    windows = np.lib.stride_tricks.sliding_window_view(padded, (9, 9))
    clear = windows.max(axis=(2, 3)) == 0
    assert clear.any()
    assert int(out[clear].max()) == 0, "something appears where the input is transparent"


@pytest.mark.parametrize("path", SAMPLE_FILES, ids=_id)
def test_sample_has_class_description_and_full_parameter_tags(path: Path):
    """<class> (ending in Effect) and <description> at class level; every parameter a <summary>
    and a <defaultValue>; numbers and points also a <minValue> and <maxValue> (a Color is
    picked, not slid, so its range is optional), with the default inside the range."""
    compilation, metadata, diagnostics = compile_sample(path)
    assert compilation.ok, describe(diagnostics)
    tags = read_tags_of(path)
    name = tags.class_tags.value("class") or ""
    assert name.endswith("Effect") and name.isidentifier(), f"bad <class> {name!r}"
    assert (tags.class_tags.value("description") or "").strip(), "no <description>"
    missing = []
    for var in compilation.module.uniforms:
        if isinstance(var.type, SamplerType | TextureType):
            continue
        block = tags.for_declaration(var.span.line)
        constant = metadata.constant(var.name)
        needed = ["summary", "defaultValue"]
        if constant is None or constant.dotnet_type != "Color":
            needed += ["minValue", "maxValue"]
        missing += [f"{var.name}: <{tag}>" for tag in needed if not (block.value(tag) or "").strip()]
    assert not missing, "missing tags: " + ", ".join(missing)
    outside = [
        f"{c.name}: {c.default} not in {c.minimum}..{c.maximum}"
        for c in metadata.constants
        if c.dotnet_type != "Color" and not all(lo <= v <= hi for lo, v, hi in zip(c.minimum, c.default, c.maximum, strict=True))
    ]
    assert not outside, "defaults outside their range: " + ", ".join(outside)


@pytest.mark.parametrize("path", SAMPLE_FILES, ids=_id)
def test_sample_renders_its_defaults_finite_not_blank_and_as_golden(path: Path, renderer, inputs):
    compilation, metadata, diagnostics = compile_sample(path)
    assert compilation.ok and metadata is not None, describe(diagnostics)
    effect = renderer.effect(emit_glsl(compilation.module), metadata)
    for sampler in metadata.samplers:
        effect.set_input(sampler.register, inputs[sampler.register % 4][1])

    raw = effect.render(SIZE, float_output=True)
    assert np.isfinite(raw).all(), "NaN or infinity in the output"
    out = effect.render(SIZE)
    assert out.shape == (SIZE[1], SIZE[0], 4)
    flat = out.reshape(-1, 4).astype(int)
    spread = int((flat.max(axis=0) - flat.min(axis=0)).max())
    assert spread > 2, f"blank: every pixel has the same colour {tuple(flat[0])}"
    # WPF composites premultiplied colour: a channel above alpha is not a colour at all (and the
    # golden PNG, straight alpha, could not hold it).
    excess = int((flat[:, :3] - flat[:, 3:4]).max())
    assert excess <= 1, f"not premultiplied: a colour channel exceeds alpha by {excess}/255"
    changed = int(np.abs(out.astype(int) - inputs[0][0].astype(int)).max())
    if not _IDENTITY.search(path.read_text(encoding="utf-8")):
        assert changed > 2, f"the defaults leave the input unchanged (largest difference {changed}/255)"

    golden = GOLDEN / (_id(path).replace("/", "__").removesuffix(".fx") + ".png")
    if UPDATE_GOLDEN:
        GOLDEN.mkdir(exist_ok=True)
        save_image(golden, out)
    assert golden.exists(), f"no golden image {golden.name}: render it with SHAZZAM_UPDATE_GOLDEN=1, check it, commit it"
    expected = load_image(golden)
    worst = int(np.abs(out.astype(int) - expected.astype(int)).max())
    assert worst <= 1, f"differs from {golden.name} by up to {worst}/255 (SHAZZAM_UPDATE_GOLDEN=1 to accept)"
