"""The lexer: one forward pass over a source file, driven by one compiled regular expression.

It produces the raw token stream the preprocessor reads: NEWLINE tokens end lines, a HASH token
starts a directive when '#' is the first token of a line, and comments become whitespace (a
`///` Shazzam tag is a comment to the compiler; compiler.tags reads those from the text).
Errors (a stray character, an unterminated comment or string) are reported and skipped.

Shaped for speed (a megabyte is a million tokens): `_TOKEN` matches the blanks before a token
together with the token itself, so the Python loop runs once per token (comments and line
continuations are matches of their own; a run of line ends, blank lines and `//` comment lines
is one), and the regex engine, not Python, steps over characters.
The alternatives are numbered groups dispatched on `lastindex`; every character of the text is
matched by exactly one of them. A numeric literal's value is worked out once per distinct text.
"""

from __future__ import annotations

import re

from ..diagnostics import Diagnostics
from ..source import SourceFile, Span
from .tokens import PUNCTUATORS, Token, TokenKind

# The first characters of the punctuators shaders write most, most frequent first: the regex
# engine tries the alternatives of `_punctuator_pattern` in order.
_COMMON_FIRST = ";(),=.*+-[]{}"


def _punctuator_pattern() -> str:
    """PUNCTUATORS as a regex that tries them longest first, factored by first character (one
    alternation of fifty literals would be tried one by one), the common ones first. A '/' that
    starts a comment is none, nor a '.' that starts a number."""
    by_first: dict[str, list[str]] = {}
    for p in PUNCTUATORS:  # longest first already: keep that order within each first character
        by_first.setdefault(p[0], []).append(p[1:])
    order = sorted(by_first, key=lambda c: _COMMON_FIRST.find(c) % (len(_COMMON_FIRST) + 1))
    parts = []
    for first in order:
        rests = by_first[first]
        longer = "|".join(re.escape(r) for r in rests if r)
        guard = {"/": "(?![/*])", ".": "(?![0-9])"}.get(first, "")
        parts.append(re.escape(first) + guard + (f"(?:{longer})?" if longer else ""))
    return "|".join(parts)


_EXPONENT = r"(?:[eE][+-]?[0-9]+)?"
_TOKEN = re.compile(
    r"[ \t]*"  # blanks before a token: `space_before` (comments and the rest are tokens of their own)
    r"(?:"
    r"([A-Za-z_][A-Za-z0-9_]*)"  # 1: IDENT
    rf"|({_punctuator_pattern()})"  # 2: punctuator
    # 3: NEWLINE, after a `//` comment if one ends the line, and the blank or `//` comment lines
    # after it: one match, not a turn of the loop for each comment and each line end
    r"|((?://[^\n]*)?\n(?:[ \t]*(?://[^\n]*)?\n)*)"
    # 4: a number with what follows it (hex digits, suffix, a bad suffix): `_number` reads it
    rf"|([0-9]+(?:\.[0-9]*)?{_EXPONENT}[A-Za-z0-9_]*|\.[0-9]+{_EXPONENT}[A-Za-z0-9_]*)"
    r"|(\\\n|//[^\n]*|/\*[^\n]*?\*/|[\f\v]+)"  # 5: more whitespace: a line continuation, a comment (a `//` one: at the end of the text)
    r"|(/\*(?:[\s\S]*?\*/|[\s\S]*))"  # 6: a block comment over several lines, or to the end
    r'|("(?:[^"\\\n]|\\[\s\S])*(?:"|\\\Z)?)'  # 7: string, perhaps unterminated
    r"|('(?:[^'\n]*')?)"  # 8: a character literal (an error)
    r"|(\Z)"  # 9: the end of the text
    r"|([\s\S])"  # 10: any other character (an error)
    r")"
)
_ID, _PUN, _NL, _NUM, _SPACE, _BLOCK, _STR, _CHAR, _END = range(1, 10)
_NUMBER = re.compile(rf"(0[xX][0-9a-fA-F]+)|([0-9]+(?:\.[0-9]*)?{_EXPONENT}|\.[0-9]+{_EXPONENT})")
NumberValue = tuple[TokenKind, "int | float", str, int]  # kind, value, suffix, length of a bad suffix


def tokenize(file: SourceFile, diags: Diagnostics, *, newlines: bool | str = True) -> list[Token]:
    """Every token of `file`, with NEWLINE tokens and a final EOF. `newlines=False` leaves the
    NEWLINE tokens out, for a reader that has no use for lines (the preprocessor, for a text
    without directives): a shader has one per five tokens, each an object made for nothing.
    `newlines="directives"` keeps those the preprocessor reads: the one that ends each directive
    line, and every one after the first diagnostic (it passes the lexer's diagnostics on line by
    line, dropping those in skipped text); before that, a line end in ordinary text tells it nothing."""
    text = file.text
    n = len(text)
    out: list[Token] = []
    append = out.append
    ident, punct, newline, hash_ = TokenKind.IDENT, TokenKind.PUNCT, TokenKind.NEWLINE, TokenKind.HASH
    numbers: dict[str, NumberValue] = {}  # literal text -> its reading: shaders repeat their constants
    # Two facts per token, kept so that the usual token costs no bookkeeping statement:
    at = 0  # where the previous token ended; -1 after a comment (the next token has space before it)
    line_begin = 0  # len(out) when the line began ('#' there starts a directive); -1 after an error
    every_line = newlines is True
    directive_lines = newlines == "directives"
    keep_line_end = every_line  # whether the next line end becomes a NEWLINE token
    reported = len(diags)
    for m in _TOKEN.finditer(text):
        g = m.lastindex
        start, end = m.span(g)
        space_before = start != at
        at = end
        if g == _ID:
            append(Token(ident, text[start:end], file, start, end, None, "", space_before))
        elif g == _PUN:
            p = text[start:end]
            if p == "#" and len(out) == line_begin:
                append(Token(hash_, p, file, start, end, None, "", space_before))
                keep_line_end = keep_line_end or directive_lines
            else:
                append(Token(punct, p, file, start, end, None, "", space_before))
        elif g == _NL:  # (comment and blank lines say nothing: one test serves all the match's line ends)
            if not keep_line_end and directive_lines and len(diags) != reported:
                every_line = keep_line_end = True  # from the first diagnostic on, every line end
            if keep_line_end:
                j = text.find("\n", start)  # the first line end (after the comment, if any)
                append(Token(newline, "\n", file, j, j + 1))
                keep_line_end = every_line
                while every_line and (j := text.find("\n", j + 1, end)) >= 0:
                    append(Token(newline, "\n", file, j, j + 1))
            line_begin = len(out)
        elif g == _NUM:
            literal = text[start:end]
            reading = numbers.get(literal)
            if reading is None:
                reading = numbers[literal] = _number(literal)
            kind, value, suffix, bad = reading
            if bad:
                message = f"invalid suffix '{literal[-bad:]}' on numeric literal"
                diags.error("X3000", message, Span(file, end - bad, end))
            append(Token(kind, literal, file, start, end, value, suffix, space_before))
        elif g == _SPACE:
            at = -1
        elif g == _BLOCK:
            if end - start < 4 or not text.endswith("*/", 0, end):
                diags.error("X1004", "unterminated comment", Span(file, start, start + 2))
            else:
                # A block comment spanning lines still ends those lines for the preprocessor.
                j = text.find("\n", start, end)
                while j >= 0:
                    if not keep_line_end and directive_lines and len(diags) != reported:
                        every_line = keep_line_end = True  # (as at a line end of its own)
                    if keep_line_end:
                        append(Token(newline, "\n", file, j, j + 1))
                        keep_line_end = every_line
                    line_begin = len(out)  # a '#' after it may start a directive
                    j = text.find("\n", j + 1, end)
            at = -1
        elif g == _STR:
            body = text[start:end]
            if end - start >= 2 and body[-1] == '"' and not _escaped_quote(body):
                append(Token(TokenKind.STRING, body, file, start, end, body[1:-1], "", space_before))
            else:
                if body.endswith("\\") and end == n and _escaped_quote(body + '"'):
                    end += 1  # a backslash at the very end escapes the end of the text
                diags.error("X1003", "unterminated string literal", Span(file, start, min(end, n)))
                append(Token(TokenKind.STRING, body, file, start, end, body[1:], "", space_before))
        elif g == _CHAR:  # character literals: not HLSL, but a clear error beats a cascade
            diags.error("X3000", "character literals are not supported in HLSL", Span(file, start, end))
            line_begin = -1
        elif g == _END:
            break
        else:
            ch = text[start]
            shown = repr(ch) if ch.isprintable() else f"U+{ord(ch):04X}"
            diags.error("X3000", f"unexpected character {shown}", Span(file, start, end))
            line_begin = -1
    append(Token(TokenKind.EOF, "", file, n, n))
    return out


def _escaped_quote(body: str) -> bool:
    """Whether a string match's closing quote is escaped: `"a\\"` read to the end of the text.
    Only the unterminated case can end so; an odd run of backslashes before the quote says it."""
    k = len(body) - 1
    while k > 0 and body[k - 1] == "\\":
        k -= 1
    return (len(body) - 1 - k) % 2 == 1


_MASK64 = (1 << 64) - 1


def _decimal(digits: str) -> int:
    """A decimal integer literal's value; one past 64 bits is its value modulo 2**64, plus 2**64
    (the checker warns and truncates it to 32 bits, which keeps it right modulo 2**32). Linear in
    the digits: Python's int() refuses more than 4300 of them."""
    digits = digits.lstrip("0") or "0"
    if len(digits) <= 20:
        return _capped(int(digits))
    value = 0
    for i in range(0, len(digits), 18):
        part = digits[i : i + 18]
        value = (value * 10 ** len(part) + int(part)) & _MASK64
    return value | 1 << 64


def _capped(value: int) -> int:
    return value if value < 1 << 64 else (value & _MASK64) | 1 << 64


def _number(literal: str) -> NumberValue:
    """A numeric literal's kind, value and suffix (lower-cased), and how many of its last
    characters are no suffix (`1.0q`: the 'q' is an error; hex digits, as `0x1f`, are digits)."""
    if literal.isdecimal() and len(literal) <= 19 and (literal[0] != "0" or len(literal) == 1):
        return TokenKind.INT, int(literal), "", 0  # the usual `3`: no suffix, no octal, below 2**64
    m = _NUMBER.match(literal)
    assert m is not None  # _TOKEN matched a number here
    hex_digits, body = m.group(1, 2)
    value: int | float
    if hex_digits is not None:
        is_float = False
        value = _capped(int(hex_digits[2:], 16))
        allowed = "fhlu"
    else:
        is_float = "." in body or "e" in body or "E" in body
        if is_float:
            value = float(body)
        elif len(body) > 1 and body[0] == "0" and "8" not in body and "9" not in body:
            value = _capped(int(body, 8))  # C-style octal, as fxc reads it
        else:
            value = _decimal(body)
        allowed = "fhl" if is_float else "fhlu"
    k = m.end()
    while k < len(literal) and literal[k].lower() in allowed:
        k += 1
    suffix = literal[m.end() : k].lower()
    if not is_float and (suffix == "f" or suffix == "h") and hex_digits is None:
        is_float = True  # `2h`, `1f`: an integer with a float suffix is a float literal
        value = float(value)
    return (TokenKind.FLOAT if is_float else TokenKind.INT), value, suffix, len(literal) - k
