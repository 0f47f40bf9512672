"""Syntax colouring through pygments, one text block at a time: HLSL for the editor, C#, VB and
GLSL for the read-only generated-code tabs.

pygments knows the languages; these classes only map its token types to colours and carry
`/* ... */` comments across lines (Qt highlights line by line, pygments lexes whole texts).
"""

from __future__ import annotations

from pygments.lexers import get_lexer_by_name
from pygments.token import Comment, Keyword, Name, Number, Operator, String, Token
from PySide6.QtGui import QColor, QFont, QSyntaxHighlighter, QTextCharFormat, QTextDocument

_IN_COMMENT = 1
MAX_HIGHLIGHTED_LINE = 10_000  # characters; longer lines are left plain


def _format(color: str, bold: bool = False, italic: bool = False) -> QTextCharFormat:
    f = QTextCharFormat()
    f.setForeground(QColor(color))
    if bold:
        f.setFontWeight(QFont.Weight.Bold)
    f.setFontItalic(italic)
    return f


# pygments' HLSL lexer leaves semantics and a few shader types as plain names.
_SEMANTIC_PREFIXES = ("TEXCOORD", "COLOR", "VPOS", "POSITION", "SV_")
_EXTRA_TYPES = frozenset({"sampler2D", "sampler1D", "sampler3D", "samplerCUBE", "sampler", "SamplerState"})


class CodeHighlighter(QSyntaxHighlighter):
    """Colours any language pygments knows by name ('csharp', 'vbnet', 'glsl', 'hlsl', ...)."""

    block_comments = True  # whether the language has /* ... */ comments

    def __init__(self, document: QTextDocument, language: str = "hlsl") -> None:
        super().__init__(document)
        self._lexer = get_lexer_by_name(language, stripnl=False, ensurenl=False)
        self._styles = [
            (Comment, _format("#6a9955", italic=True)),
            (Keyword.Type, _format("#267f99", bold=True)),
            (Keyword, _format("#0000ff", bold=True)),
            (Name.Builtin, _format("#795e26")),
            (Number, _format("#098658")),
            (String, _format("#a31515")),
            (Operator, _format("#333333")),
        ]
        self._comment = _format("#6a9955", italic=True)
        self._type = _format("#267f99", bold=True)
        self._semantic = _format("#af00db")

    def _style(self, ttype: object, value: str) -> QTextCharFormat | None:
        for base, fmt in self._styles:
            if ttype in base:
                return fmt
        return None

    def highlightBlock(self, text: str) -> None:  # noqa: N802 (Qt's name)
        if len(text) > MAX_HIGHLIGHTED_LINE:  # a minified or hostile line: pygments takes seconds on it
            still_open = self.previousBlockState() == _IN_COMMENT and "*/" not in text
            self.setCurrentBlockState(_IN_COMMENT if still_open else 0)
            return
        start = 0
        self.setCurrentBlockState(0)
        if self.block_comments and self.previousBlockState() == _IN_COMMENT:
            end = text.find("*/")
            if end < 0:
                self.setFormat(0, len(text), self._comment)
                self.setCurrentBlockState(_IN_COMMENT)
                return
            self.setFormat(0, end + 2, self._comment)
            start = end + 2
        pos = start
        # Lex the line with its newline: some lexers (C#, VB) only end a // comment at one.
        for ttype, value in self._lexer.get_tokens(text[start:] + "\n"):
            fmt = self._style(ttype, value)
            if ttype in Token.Error and value == "/":
                fmt = None
            if fmt is not None:
                self.setFormat(pos, len(value), fmt)
            pos += len(value)
        if not self.block_comments:
            return
        # An unterminated block comment on this line continues on the next.
        rest = text[start:]
        opened = rest.rfind("/*")
        if opened >= 0 and rest.find("*/", opened + 2) < 0 and "//" not in rest[:opened]:
            self.setFormat(start + opened, len(rest) - opened, self._comment)
            self.setCurrentBlockState(_IN_COMMENT)


class HlslHighlighter(CodeHighlighter):
    """HLSL, plus what pygments' HLSL lexer leaves plain: sampler types and semantics."""

    def __init__(self, document: QTextDocument) -> None:
        super().__init__(document, "hlsl")

    def _style(self, ttype: object, value: str) -> QTextCharFormat | None:
        if ttype in Name and ttype not in Name.Builtin:
            if value in _EXTRA_TYPES:
                return self._type
            if value.startswith(_SEMANTIC_PREFIXES) and value.upper() == value:
                return self._semantic
            return None
        return super()._style(ttype, value)


class VbHighlighter(CodeHighlighter):
    block_comments = False

    def __init__(self, document: QTextDocument) -> None:
        super().__init__(document, "vbnet")
