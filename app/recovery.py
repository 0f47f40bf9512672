"""Unsaved text kept on disk so that a crash loses nothing.

Each editor session writes `<folder>/<session>.json` (atomically) with the text and the file it
belongs to, and removes it when the text is saved, discarded or the window closes normally. A
file left behind by a session that is gone is offered back at the next start. A file whose
process is still running belongs to another open editor and is left alone.
"""

from __future__ import annotations

import contextlib
import json
import os
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

from .document import DocumentError, write_atomic


@dataclass(frozen=True)
class RecoveryEntry:
    session: str
    path: Path | None  # the shader file the text belongs to, None for an unsaved new shader
    text: str
    saved_at: float  # time.time()
    file: Path  # the recovery file itself

    @property
    def title(self) -> str:
        return self.path.name if self.path else "an unsaved new shader"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True
    return True


class RecoveryStore:
    def __init__(self, folder: Path, session: str | None = None) -> None:
        self.folder = Path(folder)
        self.session = session or uuid.uuid4().hex

    @property
    def file(self) -> Path:
        return self.folder / f"{self.session}.json"

    def write(self, text: str, path: Path | None) -> None:
        """Keep `text`; failures are silent on purpose (recovery must never get in the way)."""
        record = {"path": str(path) if path else None, "text": text, "saved_at": time.time(), "pid": os.getpid()}
        with contextlib.suppress(DocumentError):
            write_atomic(self.file, json.dumps(record, ensure_ascii=False))

    def clear(self) -> None:
        with contextlib.suppress(OSError):
            self.file.unlink(missing_ok=True)

    def pending(self) -> list[RecoveryEntry]:
        """Entries left by sessions that are gone, newest first."""
        out = []
        if not self.folder.is_dir():
            return out
        for f in self.folder.glob("*.json"):
            if f.stem == self.session:
                continue
            try:
                record = json.loads(f.read_text(encoding="utf-8"))
                text = record["text"]
                pid = int(record.get("pid", 0))
                path = record.get("path")
                saved_at = float(record.get("saved_at", 0))
                entry = RecoveryEntry(f.stem, Path(path) if path else None, text, saved_at, f)
                if pid and pid != os.getpid() and _pid_alive(pid):
                    continue
            except (OSError, ValueError, KeyError, TypeError, AttributeError, OverflowError, RecursionError):
                continue  # a torn or foreign file is not ours to offer
            if not isinstance(text, str):
                continue
            out.append(entry)
        return sorted(out, key=lambda e: -e.saved_at)

    @staticmethod
    def discard(entry: RecoveryEntry) -> None:
        with contextlib.suppress(OSError):
            entry.file.unlink(missing_ok=True)
