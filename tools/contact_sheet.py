"""Render every effect of the sample library with its default values into one contact sheet PNG.

    .venv/bin/python tools/contact_sheet.py                       # samples/contact_sheet.png
    .venv/bin/python tools/contact_sheet.py --out sheet.png --size 128x96 --columns 10

Each sample is compiled for the profile its `/// <profile>ps_3_0</profile>` tag declares (else
ps_2_0, the default), rendered headless with the built-in sample pictures and textures as inputs (chosen
from the sampler's name: a `NormalMap` gets a normal map, a `ColorMap` a 256x1 colour map...),
and drawn over a checkerboard so transparency shows. A sample that does not build or render
gets a red tile with the reason printed on the console. The module's functions are also what
tools/make_samples_index.py uses for its thumbnails.
"""

from __future__ import annotations

import argparse
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SAMPLES = ROOT / "samples"
TEXTURES = ROOT / "textures"

DEFAULT_PROFILE = "ps_2_0"  # what a sample without a <profile> tag is compiled for

# What a sampler gets, by (lower-case) words in its name, first match wins; other samplers get
# the sample photos, a different one per register so that two-input effects show both.
_INPUT_BY_NAME = (
    ("normal", "normal_bricks"),
    ("displace", "displacement_swirl"),
    ("cloud", "clouds"),
    ("noise", "noise_perlin"),
    ("leaf", "leaves"),
    ("glass", "glass_blocks"),
    ("mask", "mask_soft_star"),
    ("palette", "map_sunset"),
    ("lookup", "map_heat"),
    ("colormap", "map_heat"),
    ("ramp", "map_heat"),
    ("surface", "bricks"),
)
_PHOTOS = ("photo_landscape", "photo_still_life", "photo_portrait", "photo_city_night",
           "photo_landscape", "photo_still_life", "photo_portrait", "photo_city_night")


@dataclass(frozen=True)
class Rendered:
    path: Path
    category: str
    metadata: object | None  # EffectMetadata when the sample built
    image: np.ndarray | None  # premultiplied RGBA uint8, None when it failed
    problem: str = ""


def declared_profile(text: str) -> str:
    """The profile a sample's `<profile>` tag asks for; the default when it names none (or a bad one)."""
    from shazzam.compiler.diagnostics import Diagnostics
    from shazzam.compiler.source import SourceFile
    from shazzam.compiler.tags import declared_profile as tagged

    return tagged(SourceFile("sample.fx", text), DEFAULT_PROFILE, Diagnostics())


def sample_files(root: Path = SAMPLES) -> list[Path]:
    return sorted(root.rglob("*.fx"))


def input_texture(sampler_name: str, register: int) -> str:
    """The built-in texture (file stem) a sampler of this name is fed in previews."""
    key = sampler_name.lower()
    for word, texture in _INPUT_BY_NAME:
        if word in key:
            return texture
    return _PHOTOS[register % len(_PHOTOS)]


def build(path: Path):
    """(metadata, GLSL shader, problem) of a sample file; problem is '' when it built cleanly."""
    from shazzam.compiler.pipeline import BuildOptions, build_effect

    text = path.read_text(encoding="utf-8")
    result = build_effect(text, str(path), BuildOptions(profile=DEFAULT_PROFILE, languages=()))
    errors = [d for d in result.diagnostics if d.is_error]
    if errors or result.metadata is None or result.glsl is None:
        reason = errors[0].format() if errors else "no metadata or GLSL"
        return None, None, reason
    return result.metadata, result.glsl, ""


class Previewer:
    """Renders samples with their defaults; owns one GL context and caches the input textures."""

    def __init__(self) -> None:
        from shazzam.runtime.context import create_context
        from shazzam.runtime.effect import Renderer

        self.renderer = Renderer(create_context())
        self._textures: dict[str, object] = {}

    def texture(self, stem: str):
        if stem not in self._textures:
            from shazzam.runtime.images import load_image

            self._textures[stem] = self.renderer.texture(load_image(TEXTURES / f"{stem}.png"))
        return self._textures[stem]

    def render(self, path: Path, size: tuple[int, int]) -> Rendered:
        category = path.relative_to(SAMPLES).parts[0] if path.is_relative_to(SAMPLES) else path.parent.name
        metadata, glsl, problem = build(path)
        if metadata is None:
            return Rendered(path, category, None, None, problem)
        try:
            effect = self.renderer.effect(glsl, metadata)
            for sampler in metadata.samplers:
                effect.set_input(sampler.register, self.texture(input_texture(sampler.name, sampler.register)))
            image = effect.render(size)
        except Exception as exc:  # a GL or runtime failure is reported per sample, not fatal
            return Rendered(path, category, metadata, None, f"{type(exc).__name__}: {exc}")
        return Rendered(path, category, metadata, image, "")

    def release(self) -> None:
        self.renderer.release()


def display_tile(rendered: Rendered, size: tuple[int, int]) -> np.ndarray:
    """Opaque RGB uint8 (h, w, 3): the render over a checkerboard, or a red tile on failure."""
    from shazzam.runtime.images import over_checkerboard

    w, h = size
    if rendered.image is None:
        tile = np.zeros((h, w, 3), np.uint8)
        tile[...] = (150, 30, 30)
        return tile
    return over_checkerboard(rendered.image)[..., :3]


def compose_sheet(renders: list[Rendered], size: tuple[int, int], columns: int) -> np.ndarray:
    """One RGB image: a heading per category, then its tiles in rows, each with its file name."""
    from PySide6.QtCore import QRect, Qt
    from PySide6.QtGui import QColor, QFont, QImage, QPainter
    from PySide6.QtWidgets import QApplication

    # Text needs a Qt application. A QApplication (not just a QGuiApplication), so that a process
    # that later shows widgets - the editor, pytest-qt - can still use the same instance.
    _app = QApplication.instance() or QApplication(["contact_sheet", "-platform", "offscreen"])
    w, h = size
    label_h, heading_h, pad = 14, 24, 4
    cell_w, cell_h = w + pad, h + label_h + pad
    categories: dict[str, list[Rendered]] = {}
    for r in renders:
        categories.setdefault(r.category, []).append(r)
    rows = sum(-(-len(items) // columns) for items in categories.values())
    width = columns * cell_w + pad
    height = len(categories) * heading_h + rows * cell_h + pad
    sheet = QImage(width, height, QImage.Format.Format_RGB888)
    sheet.fill(QColor(32, 34, 40))
    painter = QPainter(sheet)
    heading_font, label_font = QFont("DejaVu Sans", 11, QFont.Weight.Bold), QFont("DejaVu Sans", 7)
    y = 0
    for category, items in categories.items():
        painter.setFont(heading_font)
        painter.setPen(QColor(235, 235, 240))
        painter.drawText(QRect(pad, y, width, heading_h), Qt.AlignmentFlag.AlignVCenter, f"{category} ({len(items)})")
        y += heading_h
        painter.setFont(label_font)
        for i, r in enumerate(items):
            x0, y0 = pad + (i % columns) * cell_w, y + (i // columns) * cell_h
            tile = np.ascontiguousarray(display_tile(r, size))
            painter.drawImage(x0, y0, QImage(tile.data, w, h, 3 * w, QImage.Format.Format_RGB888))
            painter.setPen(QColor(200, 200, 210) if r.image is not None else QColor(255, 120, 120))
            painter.drawText(QRect(x0, y0 + h, w, label_h), Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter,
                             r.path.stem)
        y += -(-len(items) // columns) * cell_h
    painter.end()
    bits = sheet.constBits()
    return np.frombuffer(bits, np.uint8).reshape(height, sheet.bytesPerLine())[:, : width * 3].reshape(height, width, 3).copy()


def render_library(paths: list[Path], size: tuple[int, int]) -> list[Rendered]:
    previewer = Previewer()
    try:
        return [previewer.render(p, size) for p in paths]
    finally:
        previewer.release()


def parse_size(text: str) -> tuple[int, int]:
    match = re.fullmatch(r"(\d+)x(\d+)", text)
    if not match or not (8 <= int(match.group(1)) <= 1024 and 8 <= int(match.group(2)) <= 1024):
        raise argparse.ArgumentTypeError(f"size must be WIDTHxHEIGHT between 8 and 1024, got {text!r}")
    return int(match.group(1)), int(match.group(2))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Render the sample library into one contact sheet PNG.")
    parser.add_argument("--out", type=Path, default=SAMPLES / "contact_sheet.png")
    parser.add_argument("--size", type=parse_size, default=(96, 72), help="thumbnail size, WIDTHxHEIGHT (default 96x72)")
    parser.add_argument("--columns", type=int, default=12)
    parser.add_argument("--samples", type=Path, default=SAMPLES, help="folder of .fx files (default: samples/)")
    args = parser.parse_args(argv)
    if args.columns < 1:
        parser.error("--columns must be at least 1")

    from shazzam.runtime.images import save_image

    renders = render_library(sample_files(args.samples), args.size)
    for r in renders:
        if r.problem:
            print(f"{r.path}: {r.problem}", file=sys.stderr)
    rgb = compose_sheet(renders, args.size, args.columns)
    rgba = np.concatenate([rgb, np.full(rgb.shape[:2] + (1,), 255, np.uint8)], axis=-1)
    save_image(args.out, rgba)
    failed = sum(1 for r in renders if r.image is None)
    print(f"{args.out}: {len(renders)} samples, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
