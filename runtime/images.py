"""Image files in and out (OpenImageIO), alpha conversions and display compositing.

Inside Shazzam an image is a numpy array (h, w, 4), RGBA, row 0 the top row, **premultiplied**
(what WPF hands a shader): uint8 when the file was 8-bit, float32 (0..1) otherwise, so 16-bit and
float files keep their precision. Files hold straight alpha (PNG, TIFF, BMP, GIF; JPEG has none),
except OpenEXR whose specification defines premultiplied colour: it is read and written as is.

8-bit data is premultiplied and unpremultiplied with integer rounding, so that an opaque pixel
round-trips exactly and a pass-through render of an uploaded uint8 image returns its bits.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

MAX_SIDE = 16384  # the GL texture limit of llvmpipe and of most GPUs
MAX_PIXELS = 256_000_000

_PREMULTIPLIED_FORMATS = {"openexr"}


class ImageError(Exception):
    """A file could not be read or written: the message names the file and the reason."""


# --------------------------------------------------------------------------- alpha


def premultiply(image: np.ndarray) -> np.ndarray:
    """Straight → premultiplied RGBA; uint8 with round-to-nearest, float32 exactly."""
    if image.dtype == np.uint8:
        rgba = image.astype(np.uint32)
        alpha = rgba[..., 3:4]
        out = rgba.copy()
        out[..., :3] = (rgba[..., :3] * alpha + 127) // 255
        return out.astype(np.uint8)
    out = image.astype(np.float32, copy=True)
    out[..., :3] *= out[..., 3:4]
    return out


def unpremultiply(image: np.ndarray) -> np.ndarray:
    """Premultiplied → straight RGBA; transparent pixels become (0, 0, 0, 0)."""
    if image.dtype == np.uint8:
        rgba = image.astype(np.uint32)
        alpha = rgba[..., 3:4]
        safe = np.maximum(alpha, 1)
        colour = np.minimum((rgba[..., :3] * 255 + safe // 2) // safe, 255)
        colour = np.where(alpha == 0, 0, colour)
        return np.concatenate([colour, alpha], axis=-1).astype(np.uint8)
    out = image.astype(np.float32, copy=True)
    alpha = out[..., 3:4]
    with np.errstate(divide="ignore", invalid="ignore"):
        out[..., :3] = np.where(alpha > 0, out[..., :3] / np.where(alpha > 0, alpha, 1), 0)
    return out


def to_float(image: np.ndarray) -> np.ndarray:
    """Any image as float32 0..1."""
    if image.dtype == np.uint8:
        return image.astype(np.float32) / 255.0
    return image.astype(np.float32, copy=False)


def to_uint8(image: np.ndarray) -> np.ndarray:
    """Any image as uint8, clamped and rounded to nearest (NaN becomes 0)."""
    if image.dtype == np.uint8:
        return image
    clean = np.nan_to_num(image.astype(np.float32), nan=0.0, posinf=1.0, neginf=0.0)
    return (np.clip(clean, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


# --------------------------------------------------------------------------- generated images


def checkerboard(width: int, height: int, cell: int = 8, light: float = 0.8, dark: float = 0.6) -> np.ndarray:
    """An opaque grey checkerboard, uint8 RGBA (the default input and the display background)."""
    ys, xs = np.mgrid[0:height, 0:width]
    grey = np.where(((xs // cell) + (ys // cell)) % 2 == 0, light, dark)
    rgba = np.empty((height, width, 4), np.float32)
    rgba[..., :3] = grey[..., None]
    rgba[..., 3] = 1.0
    return to_uint8(rgba)


def over_color(image: np.ndarray, color: tuple[float, float, float] = (1.0, 1.0, 1.0)) -> np.ndarray:
    """A premultiplied image composited over an opaque colour: opaque uint8 RGBA, for display."""
    src = to_float(image)
    background = np.asarray(color, np.float32)
    out = np.empty_like(src)
    out[..., :3] = src[..., :3] + background * (1.0 - src[..., 3:4])
    out[..., 3] = 1.0
    return to_uint8(out)


def over_checkerboard(image: np.ndarray, cell: int = 8) -> np.ndarray:
    """A premultiplied image composited over the checkerboard: opaque uint8 RGBA, for display."""
    h, w = image.shape[:2]
    src = to_float(image)
    board = to_float(checkerboard(w, h, cell))
    out = src + board * (1.0 - src[..., 3:4])
    out[..., 3] = 1.0
    return to_uint8(out)


# --------------------------------------------------------------------------- files


def _expand_channels(pixels: np.ndarray, channels: int, alpha_channel: int) -> np.ndarray:
    """Grey, grey+alpha, RGB and RGBA(+extra) pixels → RGBA with alpha 1 where the file has none."""
    h, w = pixels.shape[:2]
    pixels = pixels.reshape(h, w, channels)
    one = np.iinfo(np.uint8).max if pixels.dtype == np.uint8 else 1.0
    out = np.full((h, w, 4), one, pixels.dtype)
    if channels <= 2:
        out[..., :3] = pixels[..., :1]
        if channels == 2:
            out[..., 3] = pixels[..., 1]
        return out
    out[..., :3] = pixels[..., :3]
    if channels >= 4:
        # Trust the file's alpha channel index when it is a real channel, else RGBA order.
        out[..., 3] = pixels[..., alpha_channel if 3 <= alpha_channel < channels else 3]
    return out


def check_size(name: str, width: int, height: int) -> None:
    """Refuse images a texture cannot hold (or memory should not), before reading their pixels."""
    if max(width, height) > MAX_SIDE or width * height > MAX_PIXELS:
        raise ImageError(
            f"{name}: image is too large ({width}x{height}; at most {MAX_SIDE} pixels a side "
            f"and {MAX_PIXELS // 1_000_000} Mpixel)"
        )


def load_image(path: str | os.PathLike[str]) -> np.ndarray:
    """Read the first image of a file as premultiplied RGBA (uint8 for 8-bit files, else float32).

    Raises ImageError (file name and reason) for a missing, corrupt, truncated, huge or
    unsupported file."""
    name = str(path)
    _check_path(name)
    p = Path(name)
    if not p.is_file():
        if p.is_dir():
            raise ImageError(f"{name}: is a folder, not an image")
        raise ImageError(f"{name}: {'is not a regular file' if p.exists() else 'no such file'}")
    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)  # give us the file's straight alpha untouched
    inp = oiio.ImageInput.open(name, config)
    if inp is None:
        raise ImageError(f"{name}: cannot read image ({_reason(oiio.geterror())})")
    try:
        spec = inp.spec()
        if spec.width <= 0 or spec.height <= 0:
            raise ImageError(f"{name}: image has no pixels")
        check_size(name, spec.width, spec.height)
        eight_bit = spec.format == oiio.TypeDesc("uint8")
        pixels = inp.read_image(0, 0, 0, spec.nchannels, "uint8" if eight_bit else "float")
        error = inp.geterror()
        if pixels is None or error:
            raise ImageError(f"{name}: cannot read image ({_reason(error)})")
        file_format = inp.format_name()
    finally:
        inp.close()
    rgba = _expand_channels(np.asarray(pixels), spec.nchannels, spec.alpha_channel)
    if not eight_bit:
        rgba = np.nan_to_num(rgba.astype(np.float32), nan=0.0)
    if file_format in _PREMULTIPLIED_FORMATS:
        return np.ascontiguousarray(rgba)
    return np.ascontiguousarray(premultiply(rgba))


def save_image(path: str | os.PathLike[str], image: np.ndarray) -> None:
    """Write a premultiplied RGBA image (uint8 or float32). 8-bit data is written 8-bit; float
    data is written as float where the format has it (EXR, TIFF), else 16-bit (PNG) or 8-bit.
    Formats without alpha (JPEG) get the colour composited over black, which is premultiplied RGB.
    Raises ImageError when the format is unknown or the write fails."""
    name = str(path)
    _check_path(name)
    if image.ndim != 3 or image.shape[2] != 4:
        raise ImageError(f"{name}: expected an RGBA image (h, w, 4), got shape {image.shape}")
    if image.shape[0] == 0 or image.shape[1] == 0:
        raise ImageError(f"{name}: cannot write an image with no pixels ({image.shape[1]}x{image.shape[0]})")
    folder = Path(name).absolute().parent
    if not folder.is_dir():
        raise ImageError(f"{name}: cannot write image (folder {folder} does not exist)")
    out = oiio.ImageOutput.create(name)
    if out is None:
        raise ImageError(f"{name}: unsupported image format ({_reason(oiio.geterror())})")
    file_format = out.format_name()
    has_alpha = file_format not in ("jpeg",)
    pixels, pixel_type = _file_pixels(image, file_format, has_alpha)
    h, w = image.shape[:2]
    spec = oiio.ImageSpec(w, h, pixels.shape[2], pixel_type)
    if has_alpha:
        spec.alpha_channel = 3
        spec.attribute("oiio:UnassociatedAlpha", 0 if file_format in _PREMULTIPLIED_FORMATS else 1)
    # Never write after a failed open(): OpenImageIO crashes the interpreter.
    if not out.open(name, spec):
        raise ImageError(f"{name}: cannot write image ({_reason(out.geterror())})")
    try:
        if not out.write_image(np.ascontiguousarray(pixels)):
            raise ImageError(f"{name}: cannot write image ({_reason(out.geterror())})")
    finally:
        out.close()


def _file_pixels(image: np.ndarray, file_format: str, has_alpha: bool) -> tuple[np.ndarray, str]:
    """The pixels as the file will hold them, and their OpenImageIO type."""
    premultiplied = file_format in _PREMULTIPLIED_FORMATS or not has_alpha
    data = image if premultiplied else unpremultiply(image)
    if not has_alpha:
        data = data[..., :3]
    if image.dtype == np.uint8:
        if file_format in ("openexr",):
            return to_float(data), "half"
        return data, "uint8"
    if file_format in ("openexr", "tiff"):
        return data.astype(np.float32), "float"
    if file_format == "png":
        clean = np.clip(np.nan_to_num(data, nan=0.0), 0.0, 1.0)
        return (clean * 65535.0 + 0.5).astype(np.uint16), "uint16"
    return to_uint8(data), "uint8"


def _check_path(name: str) -> None:
    """OpenImageIO would cut a name at a NUL character and use another file than the one named."""
    if "\0" in name:
        raise ImageError(f"{name!r}: a file name cannot contain a NUL character")


def _reason(message: str) -> str:
    text = " ".join(message.split())
    return text or "unknown error"
