"""Generate Shazzam's built-in textures, sample pictures and preview clip into textures/.

Everything is drawn with numpy from fixed seeds, so the files are reproducible: running this
script again gives the same bytes. The script is the source of truth for the committed files.

    .venv/bin/python tools/make_textures.py                 # all of them, into textures/
    .venv/bin/python tools/make_textures.py --out DIR a b   # only textures a and b, into DIR

Images are float arrays in 0..1, shape (height, width, channels), straight (not premultiplied)
alpha, row 0 at the top. They are written as 8-bit PNG; the clip is an MJPEG AVI whose frames
are JPEG-encoded by OpenImageIO.
"""

from __future__ import annotations

import argparse
import struct
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

TEXTURES_DIR = Path(__file__).resolve().parent.parent / "textures"

Image = np.ndarray  # float64, (h, w, c), 0..1

# ---------------------------------------------------------------------------------------------
# Building blocks
# ---------------------------------------------------------------------------------------------


def grid(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Pixel-centre coordinates (x, y) in 0..1, each of shape (height, width)."""
    x = (np.arange(width) + 0.5) / width
    y = (np.arange(height) + 0.5) / height
    return np.meshgrid(x, y)


def smoothstep(e0: float | np.ndarray, e1: float | np.ndarray, x: np.ndarray) -> np.ndarray:
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3 - 2 * t)


def mix(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    """lerp of colours (..., c) by a mask (...) or (..., 1)."""
    t = np.asarray(t)
    if t.ndim == a.ndim - 1:
        t = t[..., None]
    return a + (b - a) * t


def rgb(hex_colour: str) -> np.ndarray:
    h = hex_colour.lstrip("#")
    return np.array([int(h[i : i + 2], 16) / 255 for i in (0, 2, 4)])


def fill(height: int, width: int, colour: np.ndarray) -> Image:
    return np.broadcast_to(colour, (height, width, colour.shape[-1])).astype(np.float64).copy()


def gray(values: np.ndarray) -> Image:
    return np.clip(values, 0, 1)[..., None]


def value_noise(size: int, period: int, rng: np.random.Generator) -> np.ndarray:
    """Tileable value noise: random values on a period x period lattice, smoothly blended."""
    lattice = rng.random((period, period))
    t = (np.arange(size) + 0.5) * period / size
    i0 = np.floor(t).astype(int)
    f = t - i0
    f = f * f * (3 - 2 * f)
    i0 %= period
    i1 = (i0 + 1) % period
    rows0, rows1 = lattice[i0], lattice[i1]  # (size, period): lattice rows for each y
    top = rows0[:, i0] * (1 - f) + rows0[:, i1] * f
    bottom = rows1[:, i0] * (1 - f) + rows1[:, i1] * f
    return top * (1 - f[:, None]) + bottom * f[:, None]


def gradient_noise(size: int, period: int, rng: np.random.Generator) -> np.ndarray:
    """Tileable Perlin-style gradient noise in about -0.7..0.7: random unit gradients on a
    lattice, dotted with the offset to each corner and blended with the quintic fade."""
    angles = rng.random((period, period)) * 2 * np.pi
    gx, gy = np.cos(angles), np.sin(angles)
    t = (np.arange(size) + 0.5) * period / size
    i0 = np.floor(t).astype(int)
    f = t - i0
    fade = f * f * f * (f * (f * 6 - 15) + 10)
    i0 %= period
    i1 = (i0 + 1) % period
    fx, fy = np.meshgrid(f, f)
    ux, uy = np.meshgrid(fade, fade)
    ix0, iy0 = np.meshgrid(i0, i0)
    ix1, iy1 = np.meshgrid(i1, i1)

    def corner(ix: np.ndarray, iy: np.ndarray, dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
        return gx[iy, ix] * dx + gy[iy, ix] * dy

    n00 = corner(ix0, iy0, fx, fy)
    n10 = corner(ix1, iy0, fx - 1, fy)
    n01 = corner(ix0, iy1, fx, fy - 1)
    n11 = corner(ix1, iy1, fx - 1, fy - 1)
    top = n00 + (n10 - n00) * ux
    bottom = n01 + (n11 - n01) * ux
    return top + (bottom - top) * uy


def fbm(size: int, rng: np.random.Generator, base_period: int = 4, octaves: int = 6) -> np.ndarray:
    """Fractal sum of tileable gradient noise, normalised to 0..1."""
    total = np.zeros((size, size))
    amplitude = 1.0
    for k in range(octaves):
        total += amplitude * gradient_noise(size, base_period * 2**k, rng)
        amplitude *= 0.5
    return (total - total.min()) / (total.max() - total.min())


def normal_map(height: np.ndarray, strength: float) -> Image:
    """Tangent-space normal map (rgb = n * 0.5 + 0.5, green pointing up the picture) of a
    tileable height field in 0..1; strength scales the slopes (in height units per texel)."""
    dx = (np.roll(height, -1, axis=1) - np.roll(height, 1, axis=1)) * 0.5 * strength
    drow = (np.roll(height, -1, axis=0) - np.roll(height, 1, axis=0)) * 0.5 * strength
    # Rows grow downwards, so "up the picture" is minus the row direction.
    n = np.stack([-dx, drow, np.ones_like(height)], axis=-1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return n * 0.5 + 0.5


def sphere_shade(x: np.ndarray, y: np.ndarray, cx: float, cy: float, r: float, aspect: float,
                 light: tuple[float, float, float] = (-0.5, -0.6, 0.65)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Coverage, diffuse and specular terms of a lit sphere at (cx, cy), radius r (in heights)."""
    px = (x - cx) * aspect / r
    py = (y - cy) / r
    rr = px * px + py * py
    pixel = 1.5 / (r * x.shape[0])  # about a pixel and a half, in sphere radii
    coverage = 1 - smoothstep(1 - pixel, 1, np.sqrt(rr))
    nz = np.sqrt(np.clip(1 - rr, 0, 1))
    lx, ly, lz = np.array(light) / np.linalg.norm(light)
    diffuse = np.clip(px * lx + py * ly + nz * lz, 0, 1)
    hx, hy, hz = np.array([lx, ly, lz + 1]) / np.linalg.norm([lx, ly, lz + 1])
    specular = np.clip(px * hx + py * hy + nz * hz, 0, 1) ** 40
    return coverage, diffuse, specular


def hsv_to_rgb(h: np.ndarray, s: np.ndarray, v: np.ndarray) -> Image:
    k = np.stack([(5 + h * 6) % 6, (3 + h * 6) % 6, (1 + h * 6) % 6], axis=-1)
    f = np.clip(np.minimum(k, 4 - k), 0, 1)
    return v[..., None] - v[..., None] * s[..., None] * f


# ---------------------------------------------------------------------------------------------
# Noise and patterns (256 x 256, tileable where it makes sense)
# ---------------------------------------------------------------------------------------------


def noise_sparse() -> Image:
    rng = np.random.default_rng(101)
    return gray((rng.random((256, 256)) > 0.95).astype(float))


def noise_dense() -> Image:
    return gray(np.random.default_rng(102).random((256, 256)))


def noise_colour() -> Image:
    return np.random.default_rng(103).random((256, 256, 3))


def noise_value() -> Image:
    rng = np.random.default_rng(104)
    n = value_noise(256, 8, rng) * 0.6 + value_noise(256, 16, rng) * 0.3 + value_noise(256, 32, rng) * 0.1
    return gray(n)


def noise_perlin() -> Image:
    n = gradient_noise(256, 8, np.random.default_rng(105))
    return gray(n / 1.4 + 0.5)


def clouds() -> Image:
    return gray(fbm(256, np.random.default_rng(106)))


def clouds_sky() -> Image:
    c = fbm(256, np.random.default_rng(107))
    cover = smoothstep(0.45, 0.75, c)
    sky = mix(fill(256, 256, rgb("#2f6fc4")), fill(256, 256, rgb("#8cc0f0")), c)
    return mix(sky, fill(256, 256, rgb("#ffffff")) * (0.85 + 0.15 * c[..., None]), cover)


def checker(cell: int) -> Callable[[], Image]:
    def make() -> Image:
        i = np.arange(256) // cell
        return gray(((i[None, :] + i[:, None]) % 2).astype(float))

    make.__name__ = f"checker_{cell}"
    return make


def colour_wheel() -> Image:
    """Hue around the centre, saturation growing outwards, transparent outside the disc."""
    x, y = grid(256, 256)
    px, py = x - 0.5, y - 0.5
    r = np.hypot(px, py) / 0.48
    hue = (np.arctan2(-py, px) / (2 * np.pi)) % 1
    colour = hsv_to_rgb(hue, np.clip(r, 0, 1), np.ones_like(r))
    alpha = 1 - smoothstep(1 - 2 / 123, 1, r)
    return np.concatenate([colour, alpha[..., None]], axis=-1)


def colour_range() -> Image:
    """Every hue left to right; white at the top, full colour in the middle, black at the bottom."""
    x, y = grid(256, 128)
    colour = hsv_to_rgb(x, np.clip(y * 2, 0, 1), np.clip(2 - y * 2, 0, 1))
    return colour


def gradient_horizontal() -> Image:
    x, _ = grid(256, 256)
    return gray(x)


def gradient_vertical() -> Image:
    _, y = grid(256, 256)
    return gray(y)


def gradient_radial() -> Image:
    x, y = grid(256, 256)
    return gray(1 - np.clip(np.hypot(x - 0.5, y - 0.5) / 0.5, 0, 1))


def gradient_alpha() -> Image:
    """A warm-to-cool colour ramp that fades from opaque (left) to transparent (right)."""
    x, y = grid(256, 256)
    colour = mix(fill(256, 256, rgb("#ff8a2a")), fill(256, 256, rgb("#2a7fff")), y)
    return np.concatenate([colour, (1 - x)[..., None]], axis=-1)


def glass_blocks_height() -> np.ndarray:
    """Height field of square glass blocks: pillowed tops, grooves between them."""
    x, y = grid(256, 256)
    fx, fy = (x * 4) % 1, (y * 4) % 1
    edge = np.minimum(np.minimum(fx, 1 - fx), np.minimum(fy, 1 - fy))
    pillow = np.sin(np.pi * fx) * np.sin(np.pi * fy)
    return 0.7 * smoothstep(0.0, 0.12, edge) + 0.3 * pillow


def glass_blocks() -> Image:
    return gray(glass_blocks_height())


def waves() -> Image:
    x, y = grid(256, 256)
    h = 0.5 + 0.3 * np.sin(2 * np.pi * (y * 6 + 0.4 * np.sin(2 * np.pi * x * 2))) + 0.2 * np.sin(2 * np.pi * x * 3)
    return gray(h)


def ripples_height() -> np.ndarray:
    x, y = grid(256, 256)
    # Distance on the torus, so the pattern tiles.
    dx = np.minimum(np.abs(x - 0.5), 1 - np.abs(x - 0.5))
    dy = np.minimum(np.abs(y - 0.5), 1 - np.abs(y - 0.5))
    r = np.hypot(dx, dy)
    return 0.5 + 0.5 * np.cos(2 * np.pi * r * 12) * np.exp(-r * 3)


def ripples() -> Image:
    return gray(ripples_height())


def streaks() -> Image:
    rng = np.random.default_rng(108)
    columns = rng.random(256)
    columns = np.convolve(np.tile(columns, 3), np.ones(3) / 3, mode="same")[256:512]
    fade = value_noise(256, 4, rng)
    return gray(columns[None, :] ** 2 * (0.4 + 0.6 * fade))


def bricks_layout() -> tuple[np.ndarray, np.ndarray]:
    """Mortar mask (1 in the joints) and a per-brick random id, for 8 rows of 4 bricks."""
    x, y = grid(256, 256)
    row = np.floor(y * 8)
    bx = x * 4 + 0.5 * (row % 2)
    col = np.floor(bx) % 4
    fx, fy = bx % 1, (y * 8) % 1
    mortar = 1 - smoothstep(0.02, 0.05, np.minimum(fx, 1 - fx) / 2) * smoothstep(0.04, 0.1, np.minimum(fy, 1 - fy))
    ids = np.random.default_rng(109).random((8, 4))
    return mortar, ids[row.astype(int), col.astype(int)]


def bricks() -> Image:
    mortar, brick_id = bricks_layout()
    grain = noise_value()[..., 0]
    brick = mix(fill(256, 256, rgb("#8e3b24")), fill(256, 256, rgb("#c0673f")), brick_id)
    brick *= (0.8 + 0.3 * grain)[..., None]
    return np.clip(mix(brick, fill(256, 256, rgb("#c9c1b3")) * (0.9 + 0.1 * grain[..., None]), mortar), 0, 1)


def leaves() -> Image:
    """Leaf-canopy light pattern for dappled light: bright gaps in dark foliage."""
    c = fbm(256, np.random.default_rng(110), base_period=8, octaves=4)
    return gray(smoothstep(0.5, 0.62, c))


def displacement_swirl() -> Image:
    """A displacement map (red = x, green = y shift, 0.5 = none) that swirls round the centre."""
    x, y = grid(256, 256)
    px, py = x - 0.5, y - 0.5
    strength = np.exp(-(px * px + py * py) * 12) * 0.5
    return np.stack([0.5 - py * strength * 2, 0.5 + px * strength * 2, np.full_like(x, 0.5)], axis=-1)


def mask_soft_star() -> Image:
    x, y = grid(256, 256)
    px, py = x - 0.5, y - 0.5
    angle = np.arctan2(py, px) - np.pi / 2
    # A triangle wave round the circle, sharpened, gives five pointed arms.
    tri = 1 - np.abs(2 * ((angle * 5 / (2 * np.pi)) % 1) - 1)
    radius = 0.17 + 0.25 * tri**2
    return gray(1 - smoothstep(radius - 0.03, radius + 0.03, np.hypot(px, py)))


def normal_glass_blocks() -> Image:
    return normal_map(glass_blocks_height(), 12)


def normal_bricks() -> Image:
    mortar, brick_id = bricks_layout()
    grain = noise_value()[..., 0]
    return normal_map(1 - mortar * 0.8 + grain * 0.1 + brick_id * 0.05, 6)


def normal_ripples() -> Image:
    return normal_map(ripples_height(), 6)


def normal_noise() -> Image:
    return normal_map(fbm(256, np.random.default_rng(111)), 10)


# ---------------------------------------------------------------------------------------------
# 256 x 1 colour maps (for lookups through a 1D table)
# ---------------------------------------------------------------------------------------------


def colour_map(stops: list[tuple[float, str]]) -> Callable[[], Image]:
    def make() -> Image:
        t = (np.arange(256) + 0.5) / 256
        positions = [p for p, _ in stops]
        channels = [np.interp(t, positions, [rgb(c)[k] for _, c in stops]) for k in range(3)]
        return np.stack(channels, axis=-1)[None, :, :]

    return make


COLOUR_MAPS: dict[str, list[tuple[float, str]]] = {
    "map_heat": [(0, "#000000"), (0.35, "#a01000"), (0.6, "#ff7000"), (0.85, "#ffe040"), (1, "#ffffff")],
    "map_rainbow": [(0, "#ff0000"), (0.17, "#ff8000"), (0.33, "#ffff00"), (0.5, "#00c000"),
                    (0.67, "#00a0ff"), (0.83, "#3040ff"), (1, "#a000ff")],
    "map_sepia": [(0, "#140c06"), (0.4, "#6b4a2b"), (0.75, "#c4a47a"), (1, "#fff4dc")],
    "map_grayscale": [(0, "#000000"), (1, "#ffffff")],
    "map_ice": [(0, "#000814"), (0.4, "#1c4f8a"), (0.75, "#7fc4e8"), (1, "#f4ffff")],
    "map_sunset": [(0, "#1a0633"), (0.3, "#6a1b5e"), (0.55, "#d9474e"), (0.8, "#f7a13c"), (1, "#fff1b0")],
    "map_ocean": [(0, "#04121f"), (0.35, "#0b4a6b"), (0.65, "#1f9e89"), (1, "#d8f3c8")],
}


# ---------------------------------------------------------------------------------------------
# Sample pictures (512 x 384) for the preview tabs
# ---------------------------------------------------------------------------------------------

PHOTO_W, PHOTO_H = 512, 384


def ridge(x: np.ndarray, rng: np.random.Generator, base: float, amplitude: float, period: int) -> np.ndarray:
    """A 1D fractal skyline: heights in picture units (y grows downwards) along x."""
    noise = value_noise(PHOTO_W, period, rng)[0] * 0.65 + value_noise(PHOTO_W, period * 3, rng)[0] * 0.35
    return base - amplitude * noise[None, :] + 0 * x


def photo_landscape() -> Image:
    rng = np.random.default_rng(201)
    x, y = grid(PHOTO_W, PHOTO_H)
    aspect = PHOTO_W / PHOTO_H
    horizon = 0.62
    # Sky: deep blue overhead to a warm horizon, with fBm clouds.
    sky = mix(fill(PHOTO_H, PHOTO_W, rgb("#2a5ea8")), fill(PHOTO_H, PHOTO_W, rgb("#f6c88a")), smoothstep(0.0, horizon, y) ** 1.6)
    cloud = fbm(512, rng)[:PHOTO_H, :]
    sky = mix(sky, fill(PHOTO_H, PHOTO_W, rgb("#fff6ea")), smoothstep(0.55, 0.8, cloud) * (1 - smoothstep(0.2, 0.55, y)) * 0.9)
    # Sun with a glow.
    d = np.hypot((x - 0.7) * aspect, y - 0.42)
    sky = sky + rgb("#ffd27a") * (np.exp(-d * 9) * 0.6)[..., None]
    sky = mix(sky, fill(PHOTO_H, PHOTO_W, rgb("#fff8e0")), 1 - smoothstep(0.045, 0.052, d))
    image = sky
    # Far mountains (hazy), then three layers of hills, each darker and greener.
    layers = [
        (ridge(x, rng, 0.60, 0.16, 3), "#7d8fb0", 0.0),
        (ridge(x, rng, 0.68, 0.10, 2), "#5f8a4f", 0.3),
        (ridge(x, rng, 0.78, 0.10, 2), "#3f7436", 0.6),
        (ridge(x, rng, 0.90, 0.08, 3), "#2b5426", 0.9),
    ]
    grass = value_noise(512, 64, rng)[:PHOTO_H, :]
    for top, colour, texture in layers:
        inside = smoothstep(top - 0.003, top + 0.003, y)
        shade = (1 - 0.25 * smoothstep(top, top + 0.3, y)) * (1 - texture * 0.15 + texture * 0.15 * grass)
        image = mix(image, fill(PHOTO_H, PHOTO_W, rgb(colour)) * shade[..., None], inside)
        if colour == "#3f7436":
            image = add_trees(image, x, y, top, rng, aspect)
    return np.clip(image, 0, 1)


def add_trees(image: Image, x: np.ndarray, y: np.ndarray, ground: np.ndarray, rng: np.random.Generator,
              aspect: float) -> Image:
    """Conifers standing on a hill line: a trunk and a stack of three triangles each."""
    for _ in range(9):
        tx = rng.uniform(0.05, 0.95)
        column = min(int(tx * PHOTO_W), PHOTO_W - 1)
        base = ground[0, column] + 0.01
        height = rng.uniform(0.08, 0.14)
        trunk = (np.abs(x - tx) * aspect < 0.006) & (y < base) & (y > base - height * 0.3)
        image = mix(image, fill(*y.shape, rgb("#4a3120")), trunk.astype(float))
        for k in range(3):
            tip = base - height * (0.55 + 0.25 * k)
            bottom = tip + height * 0.5
            half = (y - tip) / (bottom - tip) * height * 0.28 * (1 - 0.15 * k)
            inside = (y > tip) & (y < bottom) & (np.abs(x - tx) * aspect < half)
            shade = 0.8 + 0.3 * (x < tx)
            image = mix(image, fill(*y.shape, rgb("#1f4a28")) * shade[..., None], inside.astype(float))
    return image


def photo_still_life() -> Image:
    rng = np.random.default_rng(202)
    x, y = grid(PHOTO_W, PHOTO_H)
    aspect = PHOTO_W / PHOTO_H
    # Wall: warm grey, lit from the upper left; table: wood with grain below y = 0.68.
    wall = mix(fill(PHOTO_H, PHOTO_W, rgb("#8a7d6b")), fill(PHOTO_H, PHOTO_W, rgb("#3a3229")),
               np.clip(np.hypot(x - 0.25, y - 0.2) * 1.2, 0, 1))
    table_top = 0.68
    grain = np.sin((y * 90 + value_noise(512, 8, rng)[:PHOTO_H, :] * 6) * np.pi) * 0.5 + 0.5
    wood = mix(fill(PHOTO_H, PHOTO_W, rgb("#5c3418")), fill(PHOTO_H, PHOTO_W, rgb("#8a5428")), grain * 0.6)
    wood *= (1 - 0.4 * smoothstep(table_top, 1, y))[..., None]
    image = mix(wall, wood, smoothstep(table_top - 0.002, table_top + 0.002, y))
    # Soft shadows on the table, to the right of each object.
    for cx, r in ((0.3, 0.12), (0.55, 0.09), (0.72, 0.08)):
        shadow = np.exp(-(((x - cx - 0.06) * aspect / (r * 1.6)) ** 2 + ((y - table_top - 0.05) / 0.05) ** 2))
        image *= (1 - 0.5 * shadow * (y > table_top))[..., None]
    # A vase: a profile of revolution shaded like a cylinder.
    vx, vtop, vbottom = 0.3, 0.28, table_top + 0.02
    t = np.clip((y - vtop) / (vbottom - vtop), 0, 1)
    half = 0.04 + 0.08 * np.sin(np.pi * np.clip(t * 1.1, 0, 1)) ** 1.5
    u = (x - vx) * aspect / half
    vase = (np.abs(u) < 1) & (y > vtop) & (y < vbottom)
    nz = np.sqrt(np.clip(1 - u * u, 0, 1))
    light = np.clip(-0.6 * u + 0.8 * nz, 0, 1)
    vase_colour = rgb("#2f5d8a") * (0.25 + 0.75 * light)[..., None] + (np.clip(-0.4 * u + 0.92 * nz, 0, 1) ** 30)[..., None]
    image = mix(image, vase_colour, vase.astype(float))
    # Fruit: apples, an orange, a cluster of grapes.
    fruit = [(0.55, 0.61, 0.085, "#b3261e"), (0.72, 0.625, 0.075, "#e8861a"), (0.63, 0.64, 0.06, "#9c2a1a")]
    for i in range(7):
        fruit.append((0.83 + 0.03 * (i % 3) - 0.015 * (i // 3), 0.6 + 0.035 * (i // 3), 0.028, "#5a2d6e"))
    for cx, cy, r, colour in fruit:
        coverage, diffuse, specular = sphere_shade(x, y, cx, cy, r, aspect)
        body = rgb(colour) * (0.18 + 0.82 * diffuse)[..., None] + 0.7 * specular[..., None]
        image = mix(image, body, coverage)
    return np.clip(image, 0, 1)


def photo_portrait() -> Image:
    rng = np.random.default_rng(203)
    x, y = grid(PHOTO_W, PHOTO_H)
    aspect = PHOTO_W / PHOTO_H
    # Background: out-of-focus bokeh lights over a teal-to-amber gradient.
    image = mix(fill(PHOTO_H, PHOTO_W, rgb("#1d4e57")), fill(PHOTO_H, PHOTO_W, rgb("#c08a4a")), smoothstep(0.1, 1.0, x))
    for _ in range(18):
        bx, by, br = rng.uniform(0, 1), rng.uniform(0, 0.8), rng.uniform(0.03, 0.08)
        d = np.hypot((x - bx) * aspect, y - by)
        image = image + rgb("#ffe3b0") * (0.18 * (1 - smoothstep(br * 0.85, br, d)))[..., None]
    cx, cy = 0.5, 0.42
    # Shoulders and a sweater.
    shoulders = smoothstep(0.0, 0.01, y - (0.78 + 0.35 * ((x - cx) * aspect) ** 2))
    image = mix(image, fill(PHOTO_H, PHOTO_W, rgb("#7a2e3a")) * (0.7 + 0.3 * (1 - x))[..., None], shoulders)
    neck = (np.abs(x - cx) * aspect < 0.07) & (y > cy + 0.15) & (y < 0.85)
    neck_shade = 0.55 + 0.45 * smoothstep(cy + 0.15, cy + 0.3, y)  # the chin's shadow
    image = mix(image, fill(PHOTO_H, PHOTO_W, rgb("#b57e5c")) * neck_shade[..., None], neck.astype(float))
    # Hair behind the face.
    hair_d = np.hypot((x - cx) * aspect / 0.2, (y - cy + 0.03) / 0.26)
    hair_noise = value_noise(512, 96, rng)[:PHOTO_H, :]
    image = mix(image, fill(PHOTO_H, PHOTO_W, rgb("#2a1a12")) * (0.8 + 0.4 * hair_noise)[..., None],
                1 - smoothstep(0.97, 1.0, hair_d))
    # Face: an ellipse, shaded as a squashed sphere lit from the left.
    fx, fy = (x - cx) * aspect / 0.16, (y - cy) / 0.22
    rr = fx * fx + fy * fy
    nz = np.sqrt(np.clip(1 - rr, 0, 1))
    light = np.clip(-0.55 * fx - 0.3 * fy + 0.78 * nz, 0, 1)
    skin = rgb("#e0a987") * (0.35 + 0.7 * light)[..., None]
    image = mix(image, skin, 1 - smoothstep(0.96, 1.0, np.sqrt(rr)))
    # Fringe across the forehead.
    fringe = (y < cy - 0.12 + 0.03 * np.sin((x - cx) * 40)) & (rr < 1.05)
    image = mix(image, fill(PHOTO_H, PHOTO_W, rgb("#2a1a12")) * (0.8 + 0.4 * hair_noise)[..., None], fringe.astype(float))
    # Eyes, brows and a smile.
    for ex in (cx - 0.055, cx + 0.055):
        eye = np.hypot((x - ex) * aspect / 0.035, (y - cy + 0.01) / 0.018)
        image = mix(image, fill(PHOTO_H, PHOTO_W, rgb("#f4ece4")), 1 - smoothstep(0.9, 1.0, eye))
        iris = np.hypot((x - ex) * aspect, y - cy + 0.01)
        image = mix(image, fill(PHOTO_H, PHOTO_W, rgb("#3b5a2a")), 1 - smoothstep(0.013, 0.016, iris))
        image = mix(image, fill(PHOTO_H, PHOTO_W, rgb("#0c0806")), 1 - smoothstep(0.005, 0.007, iris))
        brow = (np.abs((x - ex) * aspect) < 0.04) & (np.abs(y - (cy - 0.05) - 20 * ((x - ex) * aspect) ** 2) < 0.006)
        image = mix(image, fill(PHOTO_H, PHOTO_W, rgb("#2a1a12")), brow.astype(float))
    mouth_y = cy + 0.1 - 12 * ((x - cx) * aspect) ** 2  # corners up: a smile
    mouth = (np.abs((x - cx) * aspect) < 0.045) & (np.abs(y - mouth_y) < 0.006)
    image = mix(image, fill(PHOTO_H, PHOTO_W, rgb("#9c3b3b")), mouth.astype(float))
    nose = np.exp(-(((x - cx + 0.01) * aspect / 0.012) ** 2 + ((y - cy - 0.05) / 0.02) ** 2))
    image *= (1 - 0.2 * nose)[..., None]
    # A gentle vignette, as a lens would give.
    image *= (1 - 0.45 * smoothstep(0.4, 0.9, np.hypot(x - 0.5, y - 0.5)))[..., None]
    return np.clip(image, 0, 1)


def photo_city_night() -> Image:
    rng = np.random.default_rng(204)
    x, y = grid(PHOTO_W, PHOTO_H)
    aspect = PHOTO_W / PHOTO_H
    water_line = 0.72
    sky = mix(fill(PHOTO_H, PHOTO_W, rgb("#050914")), fill(PHOTO_H, PHOTO_W, rgb("#2b2450")), smoothstep(0.0, water_line, y) ** 2)
    stars = (rng.random((PHOTO_H, PHOTO_W)) > 0.9975) * (y < 0.5)
    sky = sky + stars[..., None] * rng.uniform(0.4, 1.0, (PHOTO_H, PHOTO_W, 1))
    moon = np.hypot((x - 0.18) * aspect, y - 0.16)
    sky = sky + rgb("#fff3d0") * (1 - smoothstep(0.04, 0.045, moon))[..., None] + rgb("#8090c0") * (0.25 * np.exp(-moon * 12))[..., None]
    city = sky.copy()
    # Buildings, back row first: each a rectangle with a grid of randomly lit windows.
    for row, (count, shade) in enumerate(((14, 0.07), (10, 0.12))):
        edges = np.sort(rng.uniform(0, 1, count * 2))
        for left, right in zip(edges[0::2], edges[1::2], strict=True):
            left, right = left - 0.03, right + 0.03
            top = water_line - rng.uniform(0.15, 0.5 - row * 0.15)
            inside = (x > left) & (x < right) & (y > top) & (y < water_line)
            body = fill(PHOTO_H, PHOTO_W, rgb("#1a1c2e") * (1 + shade * 4))
            wx, wy = (x - left) * PHOTO_W / 6, (y - top) * PHOTO_H / 8
            window = ((wx % 1) < 0.55) & ((wy % 1) < 0.5)
            lit_ids = rng.random((80, 80)) > 0.55
            lit = lit_ids[np.clip(wy.astype(int), 0, 79), np.clip(wx.astype(int), 0, 79)]
            warm = rgb("#ffd27a") * (0.7 + 0.3 * rng.random())
            body = mix(body, fill(PHOTO_H, PHOTO_W, warm), (window & lit).astype(float))
            city = mix(city, body, inside.astype(float))
    # Water: the city mirrored, rippled and darkened.
    below = y > water_line
    mirror_y = np.clip(2 * water_line - y, 0, 1)
    ripple = np.sin(y * 400 + np.sin(x * 30) * 3) * 0.006 * (y - water_line) * 8
    rows = np.clip((mirror_y * PHOTO_H).astype(int), 0, PHOTO_H - 1)
    cols = np.clip(((x + ripple) * PHOTO_W).astype(int), 0, PHOTO_W - 1)
    reflection = city[rows, cols] * 0.45 + rgb("#050914") * 0.3
    image = np.where(below[..., None], reflection, city)
    # Street lights along the shore, with glows.
    for lx in np.linspace(0.05, 0.95, 9):
        glow = np.exp(-np.hypot((x - lx) * aspect, y - water_line + 0.01) * 60)
        image = image + rgb("#ffb060") * glow[..., None]
    return np.clip(image, 0, 1)


# ---------------------------------------------------------------------------------------------
# The preview clip: 4 s of an animated scene, 320 x 240, 15 frames per second, MJPEG AVI
# ---------------------------------------------------------------------------------------------

CLIP_NAME = "clip_bouncing_balls.avi"
CLIP_W, CLIP_H, CLIP_FPS, CLIP_SECONDS = 320, 240, 15, 4


def clip_frame(index: int, backdrop: Image) -> Image:
    """Frame `index`: coloured balls bouncing on a floor in front of a sunset sky."""
    t = index / CLIP_FPS
    x, y = grid(CLIP_W, CLIP_H)
    aspect = CLIP_W / CLIP_H
    image = backdrop.copy()
    balls = [(0.2, 0.08, 1.7, 0.0, "#e53935"), (0.45, 0.1, 1.3, 0.5, "#fdd835"),
             (0.7, 0.07, 2.1, 0.2, "#1e88e5"), (0.88, 0.06, 1.5, 0.8, "#43a047")]
    floor = 0.85
    for bx, r, speed, phase, colour in balls:
        bounce = abs(np.sin(np.pi * (t * speed / 2 + phase)))
        cy = floor - r - bounce * 0.45
        cx = (bx + 0.05 * np.sin(t * 1.5 + phase * 6)) % 1
        shadow = np.exp(-(((x - cx) * aspect / (r * (1.2 - bounce * 0.5))) ** 2 + ((y - floor) / 0.015) ** 2))
        image *= (1 - 0.5 * shadow * (1 - bounce * 0.6))[..., None]
        coverage, diffuse, specular = sphere_shade(x, y, cx, cy, r, aspect)
        body = rgb(colour) * (0.2 + 0.8 * diffuse)[..., None] + 0.6 * specular[..., None]
        image = mix(image, body, coverage)
    return np.clip(image, 0, 1)


def clip_backdrop() -> Image:
    x, y = grid(CLIP_W, CLIP_H)
    sky = mix(fill(CLIP_H, CLIP_W, rgb("#3b4f9a")), fill(CLIP_H, CLIP_W, rgb("#f5a65b")), smoothstep(0.0, 0.85, y))
    floor = mix(fill(CLIP_H, CLIP_W, rgb("#6d5a48")), fill(CLIP_H, CLIP_W, rgb("#2e251d")), smoothstep(0.85, 1.0, y))
    tiles = ((np.floor(x * 10 + (y - 0.85) * 20 * (x - 0.5)) % 2) * 0.08)[..., None]
    return mix(sky, floor + tiles, smoothstep(0.848, 0.852, y))


def encode_jpeg(image: Image, quality: int = 85) -> bytes:
    """JPEG bytes of an RGB image, encoded by OpenImageIO through a temporary file."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "frame.jpg"
        spec = oiio.ImageSpec(image.shape[1], image.shape[0], 3, "uint8")
        spec.attribute("Compression", f"jpeg:{quality}")
        write_with_spec(path, to_uint8(image), spec)
        return path.read_bytes()


def avi_mjpeg(frames: list[bytes], width: int, height: int, fps: int) -> bytes:
    """A RIFF AVI 1.0 file with one MJPEG video stream and an idx1 index."""

    def chunk(fourcc: bytes, data: bytes) -> bytes:
        return fourcc + struct.pack("<I", len(data)) + data + (b"\0" if len(data) % 2 else b"")

    def riff_list(kind: bytes, fourcc: bytes, data: bytes) -> bytes:
        return kind + struct.pack("<I", len(data) + 4) + fourcc + data

    largest = max(len(f) for f in frames)
    avih = struct.pack("<10I4I", 1_000_000 // fps, largest * fps, 0, 0x10, len(frames), 0, 1, largest,
                       width, height, 0, 0, 0, 0)
    strh = struct.pack("<4s4sIHHIIIIIIII4h", b"vids", b"MJPG", 0, 0, 0, 0, 1, fps, 0, len(frames),
                       largest, 0xFFFFFFFF, 0, 0, 0, width, height)
    strf = struct.pack("<IiiHH4sIiiII", 40, width, height, 1, 24, b"MJPG", width * height * 3, 0, 0, 0, 0)
    hdrl = riff_list(b"LIST", b"hdrl", chunk(b"avih", avih) + riff_list(b"LIST", b"strl", chunk(b"strh", strh) + chunk(b"strf", strf)))
    movi_data = b""
    index = b""
    for frame in frames:
        offset = 4 + len(movi_data)  # from the 'movi' fourcc, as idx1 expects
        movi_data += chunk(b"00dc", frame)
        index += struct.pack("<4sIII", b"00dc", 0x10, offset, len(frame))
    body = b"AVI " + hdrl + riff_list(b"LIST", b"movi", movi_data) + chunk(b"idx1", index)
    return b"RIFF" + struct.pack("<I", len(body)) + body


def make_clip() -> bytes:
    backdrop = clip_backdrop()
    frames = [encode_jpeg(clip_frame(i, backdrop)) for i in range(CLIP_FPS * CLIP_SECONDS)]
    return avi_mjpeg(frames, CLIP_W, CLIP_H, CLIP_FPS)


# ---------------------------------------------------------------------------------------------
# The catalogue and the writers
# ---------------------------------------------------------------------------------------------

TEXTURES: dict[str, Callable[[], Image]] = {
    "noise_sparse": noise_sparse,
    "noise_dense": noise_dense,
    "noise_colour": noise_colour,
    "noise_value": noise_value,
    "noise_perlin": noise_perlin,
    "clouds": clouds,
    "clouds_sky": clouds_sky,
    "checker_8": checker(8),
    "checker_32": checker(32),
    "checker_64": checker(64),
    "colour_wheel": colour_wheel,
    "colour_range": colour_range,
    "gradient_horizontal": gradient_horizontal,
    "gradient_vertical": gradient_vertical,
    "gradient_radial": gradient_radial,
    "gradient_alpha": gradient_alpha,
    **{name: colour_map(stops) for name, stops in COLOUR_MAPS.items()},
    "glass_blocks": glass_blocks,
    "waves": waves,
    "ripples": ripples,
    "streaks": streaks,
    "bricks": bricks,
    "leaves": leaves,
    "displacement_swirl": displacement_swirl,
    "mask_soft_star": mask_soft_star,
    "normal_glass_blocks": normal_glass_blocks,
    "normal_bricks": normal_bricks,
    "normal_ripples": normal_ripples,
    "normal_noise": normal_noise,
    "photo_landscape": photo_landscape,
    "photo_still_life": photo_still_life,
    "photo_portrait": photo_portrait,
    "photo_city_night": photo_city_night,
}

DESCRIPTIONS: dict[str, str] = {
    "noise_sparse": "white dots on black, 5% coverage",
    "noise_dense": "uniform white noise",
    "noise_colour": "uniform white noise per channel",
    "noise_value": "tileable value noise, three octaves",
    "noise_perlin": "tileable Perlin-style gradient noise",
    "clouds": "tileable fBm clouds (six octaves of gradient noise)",
    "clouds_sky": "white clouds on blue sky",
    "checker_8": "checkerboard, 8-pixel squares",
    "checker_32": "checkerboard, 32-pixel squares",
    "checker_64": "checkerboard, 64-pixel squares",
    "colour_wheel": "hue wheel, saturation outwards, transparent outside",
    "colour_range": "all hues; white to full colour to black",
    "gradient_horizontal": "black to white, left to right",
    "gradient_vertical": "black to white, top to bottom",
    "gradient_radial": "white centre fading to black",
    "gradient_alpha": "colour ramp fading to transparent",
    "glass_blocks": "height field of square glass blocks",
    "waves": "height field of wavy lines",
    "ripples": "height field of concentric ripples",
    "streaks": "vertical streaks",
    "bricks": "brick wall",
    "leaves": "leaf-canopy light pattern",
    "displacement_swirl": "displacement map (red x, green y) that swirls",
    "mask_soft_star": "soft-edged star mask",
    "normal_glass_blocks": "normal map of the glass blocks",
    "normal_bricks": "normal map of the brick wall",
    "normal_ripples": "normal map of the ripples",
    "normal_noise": "normal map of fBm noise",
    "photo_landscape": "sample picture: sky, sun, hills and trees",
    "photo_still_life": "sample picture: vase and fruit on a table",
    "photo_portrait": "sample picture: a portrait-like composition",
    "photo_city_night": "sample picture: a city skyline at night",
    **{name: "256x1 colour map" for name in COLOUR_MAPS},
}


def to_uint8(image: Image) -> np.ndarray:
    return np.ascontiguousarray(np.round(np.clip(image, 0, 1) * 255).astype(np.uint8))


def write_with_spec(path: Path, pixels: np.ndarray, spec: oiio.ImageSpec) -> None:
    out = oiio.ImageOutput.create(str(path))
    # A failed open() followed by write_image() crashes the interpreter: check first.
    if out is None or not out.open(str(path), spec):
        raise OSError(f"cannot write {path}: {oiio.geterror()}")
    ok = out.write_image(pixels)
    out.close()
    if not ok:
        raise OSError(f"cannot write {path}: {out.geterror()}")


def write_png(path: Path, image: Image) -> None:
    pixels = to_uint8(image)
    spec = oiio.ImageSpec(pixels.shape[1], pixels.shape[0], pixels.shape[2], "uint8")
    # Our alpha is straight, as PNG stores it: stop OIIO from un-premultiplying it on write.
    spec.attribute("oiio:UnassociatedAlpha", 1)
    spec.attribute("png:compressionLevel", 9)
    write_with_spec(path, pixels, spec)


def licenses_text() -> str:
    lines = [
        "# Built-in textures: origin and licence",
        "",
        "Every file in this folder except `__init__.py` and this file is generated by",
        "`tools/make_textures.py` with numpy from fixed random seeds: no photograph or third-party",
        "image is involved. Regenerate them with `.venv/bin/python tools/make_textures.py`.",
        "",
        "All of them are dedicated to the public domain under CC0 1.0",
        "(https://creativecommons.org/publicdomain/zero/1.0/).",
        "",
        "| file | what |",
        "| --- | --- |",
    ]
    lines += [f"| `{name}.png` | {DESCRIPTIONS[name]} |" for name in TEXTURES]
    lines.append(f"| `{CLIP_NAME}` | {CLIP_SECONDS} s MJPEG clip, {CLIP_W}x{CLIP_H} at {CLIP_FPS} fps: bouncing balls at sunset |")
    return "\n".join(lines) + "\n"


def generate(out_dir: Path, names: list[str] | None = None) -> list[Path]:
    """Write the named textures (all, and the clip and LICENSES.md, when names is None)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for name in names if names is not None else list(TEXTURES):
        if name == CLIP_NAME:
            path = out_dir / CLIP_NAME
            path.write_bytes(make_clip())
        else:
            path = out_dir / f"{name}.png"
            write_png(path, TEXTURES[name]())
        written.append(path)
    if names is None:
        (out_dir / CLIP_NAME).write_bytes(make_clip())
        (out_dir / "LICENSES.md").write_text(licenses_text())
        written += [out_dir / CLIP_NAME, out_dir / "LICENSES.md"]
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help=f"textures to write (default: all); one of {', '.join(TEXTURES)} or {CLIP_NAME}")
    parser.add_argument("--out", type=Path, default=TEXTURES_DIR, help="folder to write into (default: textures/)")
    args = parser.parse_args(argv)
    unknown = [n for n in args.names if n not in TEXTURES and n != CLIP_NAME]
    if unknown:
        parser.error(f"unknown texture(s): {', '.join(unknown)}")
    for path in generate(args.out, args.names or None):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
