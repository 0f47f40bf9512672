"""The book's ripple (Example 8-25, read from the book at test time) through `shazzam-render`:
one 1024x768 picture of a checkerboard, and an 8-frame animation of its parameters."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from shazzam.runtime.cli import main
from shazzam.runtime.images import checkerboard, load_image, save_image

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from bookshaders import book_shaders  # noqa: E402


def _book_ripple(tmp_path: Path) -> Path:
    ripple = next(s for s in book_shaders() if s.name == "ch8_example_8_25")
    path = tmp_path / "Ripple.fx"
    path.write_text(ripple.source, encoding="utf-8")
    return path


def _checkerboard_png(tmp_path: Path) -> Path:
    board = checkerboard(256, 192, cell=16, light=1.0, dark=0.0)
    path = tmp_path / "board.png"
    save_image(path, board)
    return path


def test_render_writes_the_book_ripple_on_a_checkerboard_at_1024x768(tmp_path, capsys):
    out = tmp_path / "ripple.png"
    board = _checkerboard_png(tmp_path)
    rc = main([str(_book_ripple(tmp_path)), "--input", str(board), "--size", "1024x768", "--out", str(out)])
    assert rc == 0, capsys.readouterr().err
    picture = load_image(out)
    assert picture.shape == (768, 1024, 4)
    # A ripple moves pixels along rays from the centre: the picture is still black and white
    # squares, but no longer the board stretched to 1024x768.
    stretched = np.kron(load_image(board)[..., 0] > 127, np.ones((4, 4), bool))
    moved = (picture[..., 0] > 127) != stretched
    assert 0.05 < moved.mean() < 0.6
    assert np.all(picture[..., 3] == 255)


def test_render_writes_an_8_frame_animation_of_the_book_ripple(tmp_path, capsys):
    out = tmp_path / "ripple.png"
    rc = main(
        [str(_book_ripple(tmp_path)), "--input", str(_checkerboard_png(tmp_path)), "--size", "320x240",
         "--frames", "8", "--duration", "2", "--out", str(out)]
    )
    assert rc == 0, capsys.readouterr().err
    frames = [load_image(tmp_path / f"ripple-{k:04d}.png") for k in range(8)]
    assert all(f.shape == (240, 320, 4) for f in frames)
    # Amplitude and Frequency animate, so consecutive frames differ.
    assert all(np.any(a != b) for a, b in zip(frames, frames[1:], strict=False))
