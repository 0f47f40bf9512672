"""Texture sampling for the reference evaluator, following OpenGL's rules exactly.

Texel centres sit at (i + 0.5) / size; bilinear filtering blends the four nearest centres; the
address mode decides what lies outside [0, 1]. Images are float arrays (H, W, 4), row 0 at
v = 0 (the picture's top, as in the runtime). Mipmaps are built by 2x2 box filtering, as
`glGenerateMipmap` does on Mesa, and only where a shader reads explicit levels or gradients.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

ADDRESS_MODES = ("clamp", "border", "wrap", "mirror")
FILTERS = ("linear", "nearest")
_FAR = float(2**20)  # coordinates are clipped to this many texture widths: all texels lie inside


@dataclass
class SampledImage:
    """An input image with its sampler state. `image` is premultiplied RGBA (H, W, 4)."""

    image: np.ndarray
    filter: str = "linear"
    address: str = "clamp"
    mipmaps: bool = False
    # The image holds bytes / 255 and is filtered the way llvmpipe filters an RGBA8 texture:
    # 8-bit weights, every lerp rounded to a byte (see sample_level). Off: exact filtering.
    unorm8: bool = False
    _levels: list[np.ndarray] = field(default_factory=list, init=False, repr=False)

    def __post_init__(self) -> None:
        if self.filter not in FILTERS:
            raise ValueError(f"unknown filter {self.filter!r}; expected one of {FILTERS}")
        if self.address not in ADDRESS_MODES:
            raise ValueError(f"unknown address mode {self.address!r}; expected one of {ADDRESS_MODES}")
        if self.image.ndim != 3 or self.image.shape[2] != 4:
            raise ValueError(f"a sampled image must be (H, W, 4), got {self.image.shape}")

    def levels(self) -> list[np.ndarray]:
        if not self._levels:
            self._levels = [self.image]
            if self.mipmaps:
                img = self.image
                while img.shape[0] > 1 or img.shape[1] > 1:
                    img = _half(img)
                    self._levels.append(img)
        return self._levels


def _half(img: np.ndarray) -> np.ndarray:
    h, w = img.shape[:2]
    nh, nw = max(1, h // 2), max(1, w // 2)
    ys = np.minimum(np.arange(nh) * 2, h - 1)
    xs = np.minimum(np.arange(nw) * 2, w - 1)
    y1 = np.minimum(ys + 1, h - 1)
    x1 = np.minimum(xs + 1, w - 1)
    return 0.25 * (img[ys][:, xs] + img[ys][:, x1] + img[y1][:, xs] + img[y1][:, x1])


def _address(i: np.ndarray, n: int, mode: str) -> tuple[np.ndarray, np.ndarray]:
    """Integer texel coordinates folded into [0, n) and a mask of those that are real texels."""
    if mode == "clamp":
        return np.clip(i, 0, n - 1), np.ones(i.shape, bool)
    if mode == "border":
        inside = (i >= 0) & (i < n)
        return np.clip(i, 0, n - 1), inside
    if mode == "wrap":
        return np.mod(i, n), np.ones(i.shape, bool)
    m = np.mod(i, 2 * n)  # mirror: GL_MIRRORED_REPEAT
    return np.where(m < n, m, 2 * n - 1 - m), np.ones(i.shape, bool)


def _fetch(img: np.ndarray, x: np.ndarray, y: np.ndarray, mode: str) -> np.ndarray:
    h, w = img.shape[:2]
    xi, xin = _address(x, w, mode)
    yi, yin = _address(y, h, mode)
    texel = img[yi, xi]
    if mode == "border":
        texel = np.where((xin & yin)[:, None], texel, 0.0)
    return texel


def _lerp8(a: np.ndarray, b: np.ndarray, w: np.ndarray) -> np.ndarray:
    """llvmpipe's 8-bit lerp: bytes a, b and a weight in 1/256, rounded to a byte."""
    return np.floor((a * (256.0 - w) + b * w + 128.0) / 256.0)


def sample_level(img: np.ndarray, uv: np.ndarray, filter: str, address: str, unorm8: bool = False) -> np.ndarray:
    """Sample one mip level at uv (P, 2) -> (P, 4).

    With `unorm8`, bilinear filtering is llvmpipe's for RGBA8 textures (measured): the weights
    are rounded to 1/256, each of the three lerps (two along x, one along y) is rounded to a byte.
    """
    h, w = img.shape[:2]
    u = uv[:, 0].astype(np.float64)
    v = uv[:, 1].astype(np.float64)
    # A NaN coordinate has no texel (D3D9 leaves it undefined): it reads transparent black, so a
    # NaN shows as a hole. Infinities are far outside and go through the address mode (clamp:
    # the edge texel), as any finite coordinate would.
    bad = np.isnan(u) | np.isnan(v)
    u = np.clip(np.where(bad, 0.0, u), -_FAR, _FAR)
    v = np.clip(np.where(bad, 0.0, v), -_FAR, _FAR)
    if filter == "nearest":
        out = _fetch(img, np.floor(u * w).astype(np.int64), np.floor(v * h).astype(np.int64), address)
    else:
        x = u * w - 0.5
        y = v * h - 0.5
        x0 = np.floor(x)
        y0 = np.floor(y)
        fx = (x - x0)[:, None]
        fy = (y - y0)[:, None]
        x0 = x0.astype(np.int64)
        y0 = y0.astype(np.int64)
        t00 = _fetch(img, x0, y0, address)
        t10 = _fetch(img, x0 + 1, y0, address)
        t01 = _fetch(img, x0, y0 + 1, address)
        t11 = _fetch(img, x0 + 1, y0 + 1, address)
        if unorm8:
            wx, wy = np.round(fx * 256.0), np.round(fy * 256.0)
            t00, t10, t01, t11 = (np.round(t * 255.0) for t in (t00, t10, t01, t11))
            out = _lerp8(_lerp8(t00, t10, wx), _lerp8(t01, t11, wx), wy) / 255.0
        else:
            out = (t00 * (1 - fx) + t10 * fx) * (1 - fy) + (t01 * (1 - fx) + t11 * fx) * fy
    return np.where(bad[:, None], 0.0, out)


def sample(tex: SampledImage, uv: np.ndarray, lod: np.ndarray | None = None) -> np.ndarray:
    """Sample at uv (P, 2); `lod` (P,) selects mip levels (trilinear) when the image has them."""
    levels = tex.levels()
    if lod is None or len(levels) == 1:
        return sample_level(levels[0], uv, tex.filter, tex.address, tex.unorm8)
    lod = np.clip(np.nan_to_num(lod, nan=0.0), 0.0, len(levels) - 1)
    lo = np.floor(lod).astype(np.int64)
    frac = (lod - lo)[:, None]
    out = np.zeros((uv.shape[0], 4))
    for k in np.unique(lo):
        sel = lo == k
        a = sample_level(levels[k], uv[sel], tex.filter, tex.address, tex.unorm8)
        b = sample_level(levels[min(k + 1, len(levels) - 1)], uv[sel], tex.filter, tex.address, tex.unorm8)
        out[sel] = a * (1 - frac[sel]) + b * frac[sel]
    return out


def lod_from_gradients(tex: SampledImage, dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """GL's level of detail from uv derivatives (P, 2): log2 of the larger footprint in texels."""
    h, w = tex.image.shape[:2]
    scale = np.array([w, h], dtype=np.float64)
    rho = np.maximum(np.linalg.norm(dx * scale, axis=1), np.linalg.norm(dy * scale, axis=1))
    with np.errstate(divide="ignore"):
        return np.log2(np.maximum(rho, 1e-30))
