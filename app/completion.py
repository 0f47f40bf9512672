"""Auto-completion for the HLSL editor: keywords, types, intrinsics (with their signatures as a
tip, Shazzam's "context help") and the identifiers of the file itself.

The words come from `shazzam.compiler.language`; this module only shows them. `CompletionWords`
is plain Python; `Completion` attaches a QCompleter to a CodeEditor.
"""

from __future__ import annotations

from PySide6.QtCore import QModelIndex, QPoint, QStringListModel, Qt
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import QCompleter, QLabel, QPlainTextEdit, QWidget
from shazzam.compiler import language

MIN_PREFIX = 2


class CompletionWords:
    def __init__(self) -> None:
        self._intrinsics = language.intrinsics()
        self._types = set(language.type_names())
        self._keywords = set(language.keywords())
        self._static = sorted(
            set(language.keywords()) | self._types | set(self._intrinsics) | set(language.semantics()),
            key=str.lower,
        )

    def words(self, text: str = "") -> list[str]:
        """Everything that can complete in `text`: the language's words and the file's own names."""
        own = set(language.identifiers(text)) if text else set()
        return sorted(set(self._static) | own, key=str.lower)

    def signature(self, word: str) -> str:
        if word in self._intrinsics:
            return "\n".join(self._intrinsics[word])
        if word in self._types:
            return f"{word}: built-in type"
        if word in self._keywords:
            return f"{word}: keyword"
        return ""


def word_before(text: str) -> str:
    """The identifier characters just before the cursor ('' after a space or a dot's digits)."""
    i = len(text)
    while i > 0 and (text[i - 1].isalnum() or text[i - 1] == "_"):
        i -= 1
    word = text[i:]
    return "" if word[:1].isdigit() else word


class Completion:
    """Completion popup plus signature tip for one editor."""

    def __init__(self, editor: QPlainTextEdit, words: CompletionWords | None = None) -> None:
        self.editor = editor
        self.words = words or CompletionWords()
        self.model = QStringListModel(self.words.words())
        self.completer = QCompleter(self.model, editor)
        self.completer.setWidget(editor)
        self.completer.setCompletionMode(QCompleter.CompletionMode.PopupCompletion)
        self.completer.setCaseSensitivity(Qt.CaseSensitivity.CaseInsensitive)
        self.completer.setModelSorting(QCompleter.ModelSorting.CaseInsensitivelySortedModel)
        self.completer.activated[str].connect(self.insert)
        self.completer.highlighted[str].connect(self._show_tip)
        self.tip = QLabel(editor, Qt.WindowType.ToolTip)
        self.tip.setStyleSheet("QLabel { background: #ffffe1; color: #000; border: 1px solid #888; padding: 3px; }")
        self.tip.hide()
        self.call_text = ""  # the signature of the function whose arguments are being typed

    @property
    def tip_text(self) -> str:
        return self.tip.text() if self.tip.isVisible() else ""

    def popup_visible(self) -> bool:
        return self.completer.popup().isVisible()

    # ---------------------------------------------------------------- editor hooks
    def handle_key(self, event: QKeyEvent) -> bool:
        """Called before the editor handles a key; True when the popup took it."""
        if event.key() == Qt.Key.Key_Space and event.modifiers() & Qt.KeyboardModifier.ControlModifier:
            self.show_for(word_before(self._line_before_cursor()), force=True)  # Ctrl+Space: ask for it
            return True
        if not self.popup_visible():
            return False
        if event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter, Qt.Key.Key_Tab):
            index = self.completer.popup().currentIndex()
            word = index.data() if index.isValid() else self.completer.currentCompletion()
            self.hide()
            if word:
                self.insert(word)
            return True
        if event.key() == Qt.Key.Key_Escape:
            self.hide()
            return True
        return False

    def after_key(self, event: QKeyEvent) -> None:
        """Called after the editor handled a key: open, narrow or close the popup."""
        typed = event.text()
        prefix = word_before(self._line_before_cursor())
        if typed == "(":
            self.hide()
            self._call_tip()
            return
        if typed in (")", ";") or event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter, Qt.Key.Key_Escape):
            self.call_text = ""  # the call is finished: its tip goes
        if not typed or not (typed.isalnum() or typed == "_" or event.key() == Qt.Key.Key_Backspace):
            if event.key() not in (Qt.Key.Key_Shift, Qt.Key.Key_Control, Qt.Key.Key_Alt):
                self.hide()
            return
        if len(prefix) < MIN_PREFIX:
            self.hide()
            return
        self.show_for(prefix)

    def show_for(self, prefix: str, force: bool = False) -> None:
        if force or not self.popup_visible():  # the file's own names, refreshed when the popup opens
            text = self.editor.toPlainText()
            pos = self.editor.textCursor().position()
            # ...without the half-typed word itself, which would otherwise complete to itself
            self.model.setStringList(self.words.words(text[: pos - len(prefix)] + text[pos:]))
        self.completer.setCompletionPrefix(prefix)
        if self.completer.completionCount() == 0 or (
            self.completer.completionCount() == 1 and self.completer.currentCompletion() == prefix
        ):
            self.hide()
            return
        popup = self.completer.popup()
        popup.setCurrentIndex(self.completer.completionModel().index(0, 0))
        rect = self.editor.cursorRect()
        rect.setWidth(popup.sizeHintForColumn(0) + popup.verticalScrollBar().sizeHint().width() + 8)
        self.completer.complete(rect)
        self._show_tip(self.completer.currentCompletion())

    def hide(self) -> None:
        """Close the popup; the tip goes back to the signature of the call being typed, if any."""
        self.completer.popup().hide()
        if self.call_text:
            self._place_tip(self.call_text, self.editor.viewport().mapToGlobal(self.editor.cursorRect().bottomLeft()))
        else:
            self.tip.hide()

    def insert(self, word: str) -> None:
        cursor = self.editor.textCursor()
        prefix = word_before(self._line_before_cursor())
        for _ in prefix:
            cursor.deletePreviousChar()
        cursor.insertText(word)
        self.editor.setTextCursor(cursor)
        self.tip.hide()

    # ---------------------------------------------------------------- tips
    def _line_before_cursor(self) -> str:
        c = self.editor.textCursor()
        return c.block().text()[: c.positionInBlock()]

    def _show_tip(self, word: str | QModelIndex) -> None:
        text = self.words.signature(word if isinstance(word, str) else str(word.data()))
        if not text:
            self.tip.hide()
            return
        popup = self.completer.popup()
        anchor: QWidget = popup if popup.isVisible() else self.editor
        at = anchor.mapToGlobal(QPoint(anchor.width() + 4, 0)) if popup.isVisible() else (
            self.editor.viewport().mapToGlobal(self.editor.cursorRect().bottomLeft()))
        self._place_tip(text, at)

    def _place_tip(self, text: str, at: QPoint) -> None:
        self.tip.setText(text)
        self.tip.adjustSize()
        self.tip.move(at)
        self.tip.show()

    def _call_tip(self) -> None:
        """After `name(`: the signatures of that function, shown while its arguments are typed."""
        before = self._line_before_cursor()[:-1].rstrip()
        signature = self.words.signature(word_before(before))
        self.call_text = signature if "(" in signature else ""  # functions only, not float4(
        self.hide()
