"""The find/replace bar above the code editor (Ctrl+F, Ctrl+H, F3 / Shift+F3, Esc closes)."""

from __future__ import annotations

from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QKeyEvent, QKeySequence, QShortcut, QTextCursor, QTextDocument
from PySide6.QtWidgets import QCheckBox, QHBoxLayout, QLabel, QLineEdit, QPlainTextEdit, QToolButton, QWidget


class FindReplaceBar(QWidget):
    closed = Signal()

    def __init__(self, editor: QPlainTextEdit, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.editor = editor
        self.find_edit = QLineEdit(self)
        self.find_edit.setPlaceholderText("Find")
        self.replace_edit = QLineEdit(self)
        self.replace_edit.setPlaceholderText("Replace with")
        self.case = QCheckBox("Match case", self)
        self.words = QCheckBox("Whole words", self)
        self.message = QLabel(self)
        self.message.setStyleSheet("color: #a00;")
        buttons = {
            "Previous": lambda: self.find_next(backward=True),
            "Next": self.find_next,
            "Replace": self.replace_one,
            "Replace all": self.replace_all,
            "✕": self.close_bar,
        }
        layout = QHBoxLayout(self)
        layout.setContentsMargins(4, 2, 4, 2)
        layout.addWidget(self.find_edit, 2)
        self._buttons: dict[str, QToolButton] = {}
        for label, slot in list(buttons.items())[:2]:
            layout.addWidget(self._button(label, slot))
        layout.addWidget(self.replace_edit, 2)
        for label, slot in list(buttons.items())[2:4]:
            layout.addWidget(self._button(label, slot))
        layout.addWidget(self.case)
        layout.addWidget(self.words)
        layout.addWidget(self.message, 1)
        layout.addWidget(self._button("✕", buttons["✕"]))
        self.find_edit.returnPressed.connect(self.find_next)
        self.replace_edit.returnPressed.connect(self.replace_one)
        QShortcut(QKeySequence(Qt.Key.Key_Escape), self, self.close_bar, context=Qt.ShortcutContext.WidgetWithChildrenShortcut)
        self.hide()

    def _button(self, label: str, slot: object) -> QToolButton:
        b = QToolButton(self)
        b.setText(label)
        b.clicked.connect(slot)
        self._buttons[label] = b
        return b

    # ---------------------------------------------------------------- showing
    def show_find(self) -> None:
        self._open(replace=False)

    def show_replace(self) -> None:
        self._open(replace=True)

    def _open(self, replace: bool) -> None:
        selected = self.editor.textCursor().selectedText()
        if selected and "\u2029" not in selected:
            self.find_edit.setText(selected)
        for w in (self.replace_edit, self._buttons["Replace"], self._buttons["Replace all"]):
            w.setVisible(replace)
        self.message.clear()
        self.show()
        self.find_edit.setFocus()
        self.find_edit.selectAll()

    def close_bar(self) -> None:
        self.hide()
        self.editor.setFocus()
        self.closed.emit()

    def keyPressEvent(self, event: QKeyEvent) -> None:  # noqa: N802
        if event.key() == Qt.Key.Key_Escape:
            self.close_bar()
            return
        super().keyPressEvent(event)

    # ---------------------------------------------------------------- searching
    def _flags(self, backward: bool = False) -> QTextDocument.FindFlag:
        flags = QTextDocument.FindFlag(0)
        if backward:
            flags |= QTextDocument.FindFlag.FindBackward
        if self.case.isChecked():
            flags |= QTextDocument.FindFlag.FindCaseSensitively
        if self.words.isChecked():
            flags |= QTextDocument.FindFlag.FindWholeWords
        return flags

    def find_next(self, backward: bool = False) -> bool:
        """Select the next match after (or before) the cursor, wrapping around the file."""
        needle = self.find_edit.text()
        if not needle:
            return False
        doc = self.editor.document()
        found = doc.find(needle, self.editor.textCursor(), self._flags(backward))
        if found.isNull():  # wrap
            start = QTextCursor(doc)
            if backward:
                start.movePosition(QTextCursor.MoveOperation.End)
            found = doc.find(needle, start, self._flags(backward))
        if found.isNull():
            self.message.setText(f"'{needle}' not found")
            return False
        self.message.clear()
        self.editor.setTextCursor(found)
        self.editor.centerCursor()
        return True

    def _selection_matches(self) -> bool:
        sel = self.editor.textCursor().selectedText()
        needle = self.find_edit.text()
        return bool(sel) and (sel == needle if self.case.isChecked() else sel.lower() == needle.lower())

    def replace_one(self) -> bool:
        """Replace the selected match (finding one first if needed), then move to the next."""
        if not self._selection_matches() and not self.find_next():
            return False
        self.editor.textCursor().insertText(self.replace_edit.text())
        self.find_next()
        return True

    def replace_all(self) -> int:
        needle = self.find_edit.text()
        if not needle:
            return 0
        doc = self.editor.document()
        cursor = QTextCursor(doc)
        edit = QTextCursor(doc)
        edit.beginEditBlock()  # one undo step for the lot
        count = 0
        while True:
            cursor = doc.find(needle, cursor, self._flags())
            if cursor.isNull():
                break
            cursor.insertText(self.replace_edit.text())
            count += 1
        edit.endEditBlock()
        self.message.setText(f"{count} replaced")
        return count
