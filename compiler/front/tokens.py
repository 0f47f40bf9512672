"""Tokens: what the lexer produces, the preprocessor rewrites and the parser consumes."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from ..source import SourceFile, Span


class TokenKind(enum.Enum):
    IDENT = "identifier"  # keywords too: the parser decides what a word means
    INT = "integer literal"
    FLOAT = "float literal"
    STRING = "string literal"  # only meaningful to #include and annotations
    PUNCT = "punctuator"
    HASH = "#"  # '#' that starts a directive line (only the preprocessor sees these)
    NEWLINE = "newline"  # only in the raw stream the preprocessor reads; never reaches the parser
    EOF = "end of file"


# A token is the span of text it was read from, with its kind and value: one object per token,
# not a Token and a Span (a megabyte is half a million tokens, and the second object cost a third
# of the lexer's time). The parser gives a token's span (`token.span`, the token itself) to the
# nodes it makes. Not frozen: a frozen dataclass's __init__ costs three times as much. Hashable
# all the same; nothing mutates one. `text` is the token's text, which for a token the
# preprocessor made (a paste, a stringised argument) is not the source text its span covers.
@dataclass(slots=True, unsafe_hash=True, init=False, repr=False)
class Token(Span):
    kind: TokenKind
    text: str  # exactly as written (for literals: with suffix)
    value: int | float | str | None  # INT: int, FLOAT: float, STRING: the unquoted text
    suffix: str  # literal suffix, lower-cased: 'f', 'h', 'l', 'u', 'ul', ...
    space_before: bool  # whitespace or a comment preceded it (for stringising/pasting)

    def __init__(self, kind: TokenKind, text: str, file: SourceFile, start: int, end: int,
                 value: int | float | str | None = None, suffix: str = "", space_before: bool = False,
                 expanded_from: Span | None = None) -> None:  # fmt: skip
        self.file = file
        self.start = start
        self.end = end
        self.expanded_from = expanded_from
        self.kind = kind
        self.text = text
        self.value = value
        self.suffix = suffix
        self.space_before = space_before

    @property
    def span(self) -> Token:
        return self

    def is_punct(self, text: str) -> bool:
        return self.kind is TokenKind.PUNCT and self.text == text

    def is_ident(self, text: str | None = None) -> bool:
        return self.kind is TokenKind.IDENT and (text is None or self.text == text)

    def __repr__(self) -> str:
        return f"Token({self.kind.name}, {self.text!r}, {self.line}:{self.column})"


def token_at(kind: TokenKind, text: str, span: Span, value: int | float | str | None = None, suffix: str = "",
             space_before: bool = False) -> Token:  # fmt: skip
    """A token over `span` (a position another token or a macro use already has)."""
    return Token(kind, text, span.file, span.start, span.end, value, suffix, space_before, span.expanded_from)


# Longest first, so that the lexer can match greedily.
PUNCTUATORS = (
    "<<=", ">>=", "...",
    "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "+=", "-=", "*=", "/=", "%=",
    "&=", "|=", "^=", "::", "##",
    "+", "-", "*", "/", "%", "<", ">", "=", "!", "~", "&", "|", "^", "?", ":", ";", ",", ".",
    "(", ")", "[", "]", "{", "}", "#",
)
