"""Video for the Media tab: QMediaPlayer → QVideoSink → QImage → premultiplied RGBA8 frames, looped.

QtMultimedia is imported only when a clip is opened: it is a large library and on some machines
it cannot load at all (its FFmpeg plugin needs libva); then every open fails with a clear message
instead of the editor failing to start.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from PySide6.QtCore import QObject, QUrl, Signal
from shazzam.runtime.images import ImageError

from .image_view import array_of


def multimedia() -> tuple[Any, str]:
    """(the QtMultimedia module, '') or (None, why it cannot be loaded)."""
    try:
        from PySide6 import QtMultimedia
    except ImportError as exc:
        return None, f"video playback is not available here: QtMultimedia cannot be loaded ({exc})"
    return QtMultimedia, ""


class MediaSource(QObject):
    """Plays one clip on repeat and emits each frame as a premultiplied (h, w, 4) uint8 array."""

    frame_ready = Signal(object)
    failed = Signal(str)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.path = ""
        self.frames_received = 0
        self._player: Any = None
        self._sink: Any = None
        self._playing = False

    def open(self, path: str) -> None:
        """Start loading a clip. Raises ImageError for a missing file or when video cannot play
        here at all; decoding errors come later through ``failed``."""
        if not Path(path).is_file():
            raise ImageError(f"{path}: no such file")
        module, why = multimedia()
        if module is None:
            raise ImageError(f"{path}: {why}")
        if self._player is None:
            self._player = module.QMediaPlayer(self)
            self._sink = module.QVideoSink(self)
            self._player.setVideoOutput(self._sink)
            self._player.setLoops(module.QMediaPlayer.Loops.Infinite)  # the Media tab repeats
            self._sink.videoFrameChanged.connect(self._on_frame)
            self._player.errorOccurred.connect(self._on_error)
            self._player.mediaStatusChanged.connect(self._on_status)
            self._statuses = module.QMediaPlayer.MediaStatus
        self.path = path
        self._player.setSource(QUrl.fromLocalFile(str(Path(path).resolve())))
        if self._playing:
            self._player.play()

    @property
    def player(self) -> Any:
        """The QMediaPlayer, once a clip was opened (None before)."""
        return self._player

    def play(self) -> None:
        self._playing = True
        if self._player is not None:
            self._player.play()

    def pause(self) -> None:
        self._playing = False
        if self._player is not None:
            self._player.pause()

    def _on_frame(self, frame: Any) -> None:
        if not frame.isValid():
            return
        image = frame.toImage()
        if image.isNull():
            return
        self.frames_received += 1
        self.frame_ready.emit(array_of(image))

    def _on_error(self, error: Any, message: str) -> None:
        self.failed.emit(f"{self.path}: cannot play the clip ({message or error})")

    def _on_status(self, status: Any) -> None:
        # A container FFmpeg opens but that holds no video raises no error: it just stays blank.
        if status == self._statuses.InvalidMedia or (status == self._statuses.LoadedMedia and not self._player.hasVideo()):
            self.failed.emit(f"{self.path}: cannot play the clip (the file holds no video stream)")
