"""The built-in textures: generated reproducibly by tools/make_textures.py, committed, loadable."""

from __future__ import annotations

import importlib.util
import struct
from pathlib import Path
from types import ModuleType

import numpy as np
import OpenImageIO as oiio
import pytest

ROOT = Path(__file__).resolve().parents[2]
TEXTURES = ROOT / "textures"


@pytest.fixture(scope="module")
def make_textures() -> ModuleType:
    # tools/ is not a package: load the script as a module.
    spec = importlib.util.spec_from_file_location("make_textures", ROOT / "tools" / "make_textures.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def read_png(path: Path) -> np.ndarray:
    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)  # PNG alpha is straight: read it as it is
    image = oiio.ImageInput.open(str(path), config)
    assert image is not None, oiio.geterror()
    pixels = image.read_image("uint8")
    image.close()
    return pixels


def test_regenerated_textures_are_byte_identical_to_the_committed_ones(make_textures, tmp_path):
    names = ["checker_8", "noise_perlin", "map_heat", "normal_bricks", "photo_still_life"]
    make_textures.generate(tmp_path, names)
    for name in names:
        assert (tmp_path / f"{name}.png").read_bytes() == (TEXTURES / f"{name}.png").read_bytes(), name


def test_the_clip_regenerates_byte_identically(make_textures):
    assert make_textures.make_clip() == (TEXTURES / make_textures.CLIP_NAME).read_bytes()


def test_every_catalogued_texture_exists_loads_and_is_small(make_textures):
    assert len(make_textures.TEXTURES) >= 30
    for name in make_textures.TEXTURES:
        pixels = read_png(TEXTURES / f"{name}.png")
        height, width, channels = pixels.shape
        assert 1 <= width <= 512 and 1 <= height <= 512, name
        assert channels in (1, 3, 4), name


def test_textures_and_clip_fit_the_repository_budget():
    total = sum(p.stat().st_size for p in TEXTURES.iterdir() if p.is_file())
    assert total <= 8 * 1024 * 1024


def test_licenses_file_lists_exactly_the_generated_files(make_textures):
    text = (TEXTURES / "LICENSES.md").read_text()
    assert "CC0" in text
    listed = {line.split("`")[1] for line in text.splitlines() if line.startswith("| `")}
    on_disk = {p.name for p in TEXTURES.iterdir() if p.is_file() and p.name not in ("__init__.py", "LICENSES.md")}
    assert listed == on_disk
    assert text == make_textures.licenses_text()


def test_colour_maps_are_256_by_1(make_textures):
    maps = [name for name in make_textures.TEXTURES if name.startswith("map_")]
    assert len(maps) >= 5
    for name in maps:
        assert read_png(TEXTURES / f"{name}.png").shape == (1, 256, 3), name


def test_heat_map_runs_from_black_to_white(make_textures):
    heat = read_png(TEXTURES / "map_heat.png")[0].astype(int)
    assert heat[0].max() <= 2 and heat[-1].min() >= 250
    assert np.all(np.diff(heat.sum(axis=1)) >= 0)  # never darker further right


def test_normal_maps_hold_unit_normals_facing_the_viewer(make_textures):
    normal_maps = [name for name in make_textures.TEXTURES if name.startswith("normal_")]
    assert len(normal_maps) >= 3
    for name in normal_maps:
        n = read_png(TEXTURES / f"{name}.png").astype(np.float64) / 255 * 2 - 1
        length = np.linalg.norm(n, axis=-1)
        # 8-bit quantisation moves each component by at most 1/255.
        assert np.abs(length - 1).max() < 0.015, name
        assert n[..., 2].min() > 0, name
        assert np.abs(n[..., :2]).max() > 0.2, name  # the map actually has slopes


def test_normal_map_green_axis_points_up_the_picture(make_textures):
    # A height field rising towards the top of the picture tilts normals downhill: towards the
    # bottom, which with green pointing up the picture is green < 0.5. (The wrap-around rows,
    # where the tileable differences see the jump from top to bottom, are left out.)
    heights = np.linspace(1, 0, 64)[:, None] * np.ones((64, 64))
    n = make_textures.normal_map(heights, 20)
    assert np.all(n[1:-1, :, 1] < 0.5)
    assert np.allclose(n[1:-1, :, 0], 0.5)


def test_alpha_is_stored_straight_not_premultiplied():
    ramp = read_png(TEXTURES / "gradient_alpha.png")
    assert ramp.shape[2] == 4
    right_edge = ramp[:, -1]
    assert right_edge[:, 3].max() <= 1
    # Straight alpha keeps the colour where alpha is nearly 0; premultiplied storage would not.
    assert right_edge[:, :3].max() > 200
    wheel = read_png(TEXTURES / "colour_wheel.png")
    assert wheel[0, 0, 3] == 0 and wheel[128, 128, 3] == 255


def test_sample_photos_are_colourful_pictures(make_textures):
    photos = [name for name in make_textures.TEXTURES if name.startswith("photo_")]
    assert len(photos) == 4
    for name in photos:
        pixels = read_png(TEXTURES / f"{name}.png").astype(np.float64)
        assert pixels.shape == (384, 512, 3), name
        assert pixels.std() > 20, name  # not a flat fill
        assert len(np.unique(pixels.reshape(-1, 3) // 16, axis=0)) > 60, name  # many distinct colours


def riff_chunks(data: bytes, start: int, end: int) -> list[tuple[bytes, int, int]]:
    """(fourcc, offset of the payload, payload size) for the chunks between start and end."""
    chunks = []
    at = start
    while at + 8 <= end:
        fourcc, size = data[at : at + 4], struct.unpack("<I", data[at + 4 : at + 8])[0]
        chunks.append((fourcc, at + 8, size))
        at += 8 + size + (size & 1)
    assert at == end, "chunks must tile their parent exactly"
    return chunks


def test_clip_is_an_indexed_mjpeg_avi_whose_frames_decode(make_textures, tmp_path):
    mt = make_textures
    data = (TEXTURES / mt.CLIP_NAME).read_bytes()
    assert data[:4] == b"RIFF" and data[8:12] == b"AVI "
    assert struct.unpack("<I", data[4:8])[0] == len(data) - 8
    top = {fourcc: (offset, size) for fourcc, offset, size in riff_chunks(data, 12, len(data)) if fourcc != b"LIST"}
    lists = {data[o : o + 4]: (o, s) for fourcc, o, s in riff_chunks(data, 12, len(data)) if fourcc == b"LIST"}
    assert set(lists) == {b"hdrl", b"movi"} and b"idx1" in top

    hdrl_offset, hdrl_size = lists[b"hdrl"]
    header = {f: (o, s) for f, o, s in riff_chunks(data, hdrl_offset + 4, hdrl_offset + hdrl_size)}
    avih = data[header[b"avih"][0] : header[b"avih"][0] + 56]
    micro_per_frame, _, _, _, frame_count, _, streams, _, width, height = struct.unpack("<10I", avih[:40])
    frames_expected = mt.CLIP_FPS * mt.CLIP_SECONDS
    assert (frame_count, streams, width, height) == (frames_expected, 1, mt.CLIP_W, mt.CLIP_H)
    assert micro_per_frame * frame_count == pytest.approx(mt.CLIP_SECONDS * 1_000_000, rel=0.01)
    assert b"MJPG" in data[hdrl_offset : hdrl_offset + hdrl_size]

    movi_offset, movi_size = lists[b"movi"]
    frames = riff_chunks(data, movi_offset + 4, movi_offset + movi_size)
    assert [f for f, _, _ in frames] == [b"00dc"] * frames_expected

    index_offset, index_size = top[b"idx1"]
    entries = [struct.unpack("<4sIII", data[index_offset + i : index_offset + i + 16]) for i in range(0, index_size, 16)]
    assert len(entries) == frames_expected
    for (fourcc, flags, offset, size), (_, payload, payload_size) in zip(entries, frames, strict=True):
        assert fourcc == b"00dc" and flags & 0x10  # every MJPEG frame is a key frame
        assert movi_offset + offset + 8 == payload and size == payload_size

    decoded = []
    for k in (0, frames_expected // 2, frames_expected - 1):
        _, payload, size = frames[k]
        jpeg = data[payload : payload + size]
        assert jpeg[:2] == b"\xff\xd8" and jpeg[-2:] == b"\xff\xd9"
        path = tmp_path / f"frame{k}.jpg"
        path.write_bytes(jpeg)
        pixels = read_png(path)
        assert pixels.shape == (mt.CLIP_H, mt.CLIP_W, 3)
        decoded.append(pixels.astype(int))
    # It is animated: the frames differ.
    assert np.abs(decoded[0] - decoded[1]).mean() > 1


def test_command_line_rejects_unknown_texture_names(make_textures, tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        make_textures.main(["--out", str(tmp_path), "no_such_texture"])
    assert exit_info.value.code == 2
    assert "no_such_texture" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())


def test_command_line_writes_only_the_named_textures(make_textures, tmp_path):
    assert make_textures.main(["--out", str(tmp_path), "checker_32", "map_sepia"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["checker_32.png", "map_sepia.png"]
