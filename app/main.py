"""`shazzam [FILE]`: the editor. Without a file it shows the last file, or the built-in sample."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QApplication

from .settings import AppPaths


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="shazzam", description="Write, try out and ship HLSL pixel-shader effects.")
    p.add_argument("file", nargs="?", help="an .fx file to open")
    p.add_argument("--sample", action="store_true", help="show the built-in sample, not the last file")
    p.add_argument("--settings", metavar="INI", help="keep settings in this INI file (default: the user's)")
    p.add_argument("--data-dir", metavar="DIR", help="folder for recovery files, screenshots and generated code")
    return p.parse_args(argv)


def make_window(args: argparse.Namespace, dialogs=None):  # -> MainWindow (dialogs: tests script them)
    from .window import MainWindow

    if args.settings:
        store = QSettings(args.settings, QSettings.Format.IniFormat)
    else:
        store = QSettings("Shazzam", "Shazzam")
    paths = AppPaths(Path(args.data_dir)) if args.data_dir else AppPaths.default()
    window = MainWindow(store, paths, dialogs)
    if args.sample and not args.file:
        window.show_default_sample()
        window.offer_recovery()
    else:
        window.start(args.file)
    return window


def main(argv: list[str] | None = None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setApplicationName("Shazzam")
    app.setOrganizationName("Shazzam")
    window = make_window(args)
    window.show()
    return app.exec()


if __name__ == "__main__":
    sys.exit(main())
