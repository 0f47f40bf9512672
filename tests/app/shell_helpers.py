"""Helpers for the editor-shell tests: scripted dialogs, a temporary settings store, and
stand-ins for the preview engineer's PreviewArea and TryoutPanel (same contract, no GL)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PySide6.QtCore import QSettings, Signal
from PySide6.QtWidgets import QTabWidget, QWidget
from shazzam.app.dialogs import Dialogs
from shazzam.runtime.images import ImageError

RIPPLE = Path(__file__).resolve().parents[2] / "samples" / "distortion" / "Ripple.fx"

SHADER = """sampler2D input : register(s0);
/// <summary>How bright.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>1</defaultValue>
float Gain : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR { return tex2D(input, uv) * Gain; }
"""


class ScriptedDialogs(Dialogs):
    """Answers questions from a queue (default: the last button) and records everything asked."""

    def __init__(self) -> None:
        super().__init__(None)
        self.answers: list[str] = []
        self.paths: list[str] = []
        self.asked: list[tuple[str, str]] = []
        self.informed: list[tuple[str, str]] = []
        self.opened_folders: list[Path] = []

    def ask(self, title: str, text: str, buttons: tuple[str, ...]) -> str:
        self.asked.append((title, text))
        answer = self.answers.pop(0) if self.answers else buttons[-1]
        assert answer in buttons, (answer, buttons)
        return answer

    def inform(self, title: str, text: str) -> None:
        self.informed.append((title, text))

    def open_path(self, title: str, folder: str, filters: str) -> str:
        return self.paths.pop(0) if self.paths else ""

    save_path = open_path

    def folder(self, title: str, folder: str) -> str:
        return self.paths.pop(0) if self.paths else ""

    def open_folder(self, folder: Path) -> None:
        self.opened_folders.append(folder)


def temp_store(tmp_path: Path) -> QSettings:
    return QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat)


class FakePreview(QTabWidget):
    """Records the calls the window makes, per app_api.md."""

    frame_rendered = Signal()
    custom_image_changed = Signal(str)
    media_changed = Signal(str)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.builds: list[object] = []
        self.removed = 0
        self.parameters: dict[str, tuple[float, ...]] = {}
        self.samplers: dict[int, object] = {}
        self.stretch = ""
        self.custom_image = ""
        self.media = ""

    def set_build(self, build: object) -> None:
        self.builds.append(build)

    def remove_effect(self) -> None:
        self.removed += 1

    def set_parameter(self, name: str, value: tuple[float, ...]) -> None:
        self.parameters[name] = tuple(value)

    def set_sampler_image(self, register: int, image: object) -> None:
        self.samplers[register] = image

    def set_custom_image(self, path: str) -> None:
        if not Path(path).is_file():
            raise ImageError(f"{path}: no such file")
        self.custom_image = path
        self.custom_image_changed.emit(path)

    def set_media(self, path: str) -> None:
        self.media = path
        self.media_changed.emit(path)

    def set_stretch(self, mode: str) -> None:
        self.stretch = mode

    def current_frame(self) -> np.ndarray:
        frame = np.zeros((8, 8, 4), np.uint8)
        frame[..., 3] = 255
        frame[..., 0] = int(255 * min(1.0, self.parameters.get("Gain", (0.5,))[0] / 2))
        return frame


class FakeTryout(QWidget):
    value_changed = Signal(str, object)
    sampler_changed = Signal(int, object)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.metadata = None
        self.duration = 0.0
        self._values: dict[str, tuple[float, ...]] = {}

    def set_metadata(self, meta: object) -> None:
        self.metadata = meta
        self._values = {c.name: c.default for c in meta.constants}

    def values(self) -> dict[str, tuple[float, ...]]:
        return dict(self._values)

    def set_default_duration(self, seconds: float) -> None:
        self.duration = seconds
