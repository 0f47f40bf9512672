"""The HLSL preprocessor: the lexer's raw token stream in, the parser's token stream out.

One forward pass over each file's tokens: directives are executed, skipped groups are stepped
over (only their directives are looked at, to keep the nesting), macros are expanded with the
C rules (Prosser's hide sets: a macro is never re-expanded inside its own expansion), and
`#include` recurses into the included file's own `SourceFile`, so every span points at the
text it came from. A token out of a macro body gets a span inside the body (where the macro
was defined) whose `expanded_from` is the span of the macro's name where it was used.

Diagnostic codes: fxc's X1507 (missing include) and X1501 (#error); our own SZ10xx for the rest
(see the constants below).
"""

from __future__ import annotations

import itertools
import operator
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from ..diagnostics import Diagnostic, Diagnostics
from ..encoding import W_ENCODING_ASSUMED, Decoded, DecodeError, decode
from ..source import SourceFile, Span
from .lexer import tokenize
from .tokens import Token, TokenKind, token_at

UNKNOWN_DIRECTIVE = "SZ1001"
UNMATCHED_CONDITIONAL = "SZ1002"  # #else / #elif / #endif without #if
UNTERMINATED_CONDITIONAL = "SZ1003"
ELSE_AFTER_ELSE = "SZ1004"
MACRO_ARITY = "SZ1005"
UNTERMINATED_ARGUMENTS = "SZ1006"
BAD_DEFINE = "SZ1007"
MACRO_REDEFINED = "SZ1008"  # warning
BAD_EXPRESSION = "SZ1009"
RECURSIVE_INCLUDE = "SZ1010"
INCLUDE_TOO_DEEP = "SZ1011"
BAD_DIRECTIVE_SYNTAX = "SZ1012"  # malformed #include / #line / #ifdef
BAD_PASTE = "SZ1013"
EXTRA_TOKENS = "SZ1014"  # warning
PRAGMA_IGNORED = "SZ1015"  # note
EXPANSION_TOO_LARGE = "SZ1016"  # macros that expand exponentially (`#define A B B` chains)
OPEN_FAILED = "X1507"
ERROR_DIRECTIVE = "X1501"

MAX_INCLUDE_DEPTH = 32
# Tokens all macro expansions of one compile may produce: far above any real shader, low enough
# that a hostile `#define A B B` chain stops in well under a second instead of eating all memory.
MAX_EXPANDED_TOKENS = 1 << 18
# Tokens read while collecting macro arguments, in all. An invocation whose argument list does not
# end is read to the end of the text and retried at every level of nested macros that contains it:
# twenty levels of `#define X(a) CAT(a, a` took minutes on a 2 KB file. Honest code reads each
# argument once, far below this.
MAX_ARGUMENT_READS = 1 << 21
# Characters all `##` pastes of one compile may produce. Pasting an argument to itself at every
# level of nested macros doubles a token each time: sixteen levels over a 7,000-digit literal took
# a minute, in a few hundred tokens that MAX_EXPANDED_TOKENS never saw. The main file's own limit.
MAX_PASTED_CHARACTERS = 4 * 1024 * 1024
MAX_EXPANSION_DEPTH = 256  # macros expanding inside macros (each token's hide set is that long)
MAX_EXPR_DEPTH = 256  # parentheses and prefix operators in one #if expression
MAX_INCLUDE_BYTES = 4 * 1024 * 1024  # as the main file (compiler.driver)
_INT_BITS = 64  # #if arithmetic is C's intmax_t: it wraps instead of growing without bound

_IDENT = TokenKind.IDENT
_PUNCT = TokenKind.PUNCT
_NEWLINE = TokenKind.NEWLINE
_HASH = TokenKind.HASH
_EOF = TokenKind.EOF
_KIND = operator.attrgetter("kind")
_NO_NAMES: frozenset[str] = frozenset()
# Directive lines whose operands are text rather than tokens: the lexer's complaints about
# stray characters there (an apostrophe in an #error message, a backslash in <dir\file>) are moot.
_RAW_DIRECTIVES = frozenset(("error", "pragma", "include", "line"))
_BUILTINS = ("__FILE__", "__LINE__")

Item = tuple[Token, frozenset[str]]  # a token on its way through expansion, with its hide set


# Not frozen: a frozen dataclass's __init__ sets each field through object.__setattr__, and a
# file of 50,000 `#define`s makes 50,000 of these. Nothing mutates one once it is made.
@dataclass(eq=False, slots=True)
class Macro:
    name: str
    params: tuple[str, ...] | None  # None: object-like
    variadic: bool  # the last parameter is `...` (named __VA_ARGS__ in `params`)
    body: tuple[Token, ...]
    span: Span | None  # the name in its #define (None for __FILE__/__LINE__)
    # Without `#` and `##`, the body's parameter index per token (-1: no parameter), read once
    # here rather than at every use; None when `#` or `##` appear (the general substitution).
    plain: tuple[int, ...] | None = field(init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        texts = [t.text for t in self.body]  # only an identifier's text can be a parameter's name
        if "#" in texts or "##" in texts:
            plain = None
        else:
            params = self.params or ()
            plain = tuple(params.index(x) if x in params else -1 for x in texts) if params else (-1,) * len(texts)
        self.plain = plain

    def same_definition(self, other: Macro) -> bool:
        """C's rule for a harmless redefinition: same parameters, same tokens, same spacing."""
        if self.params != other.params or len(self.body) != len(other.body):
            return False
        return all(
            a.text == b.text and (i == 0 or a.space_before == b.space_before)
            for i, (a, b) in enumerate(zip(self.body, other.body, strict=True))
        )


# Made once: a Macro is immutable, and every preprocess starts with these two.
_BUILTIN_MACROS = {name: Macro(name, None, False, (), None) for name in _BUILTINS}


def default_read_file(path: Path) -> Decoded:
    """The included file's text, in whatever encoding compiler.encoding reads (UTF-16 too).

    Only regular files of at most MAX_INCLUDE_BYTES are read (OSError otherwise): `/dev/zero`
    or a FIFO would never end. Bytes that are no text raise DecodeError."""
    if not path.is_file():
        raise OSError(f"{path} is not a regular file")
    with open(path, "rb") as f:
        data = f.read(MAX_INCLUDE_BYTES + 1)
    if len(data) > MAX_INCLUDE_BYTES:
        raise OSError(f"{path} is larger than {MAX_INCLUDE_BYTES // (1024 * 1024)} MB")
    return decode(data)


def preprocess(
    file: SourceFile,
    diags: Diagnostics,
    *,
    include_dirs: Sequence[str | Path] = (),
    defines: Mapping[str, str] | None = None,
    read_file: Callable[[Path], str | Decoded] | None = None,
) -> list[Token]:
    """The tokens the parser sees: no NEWLINE or HASH, ending in exactly one EOF.

    `defines` are command-line macros (`NAME` → `VALUE`; an empty value means 1, as fxc's /D).
    `read_file` reads an included file (text, or `Decoded` bytes whose assumed encoding is
    warned about) and raises OSError when it does not exist (the default reads the disk,
    any encoding); the tests pass one that reads from memory.
    """
    pp = _Preprocessor(diags, tuple(Path(d) for d in include_dirs), read_file or default_read_file)
    if defines:
        lines = []
        for name, value in defines.items():
            value = " ".join(str(value).split()) or "1"
            lines.append(f"#define {name} {value}\n")
        pp.run_file(SourceFile("<command-line>", "".join(lines)), depth=0)
        pp.out.clear()
    eof = pp.run_file(file, depth=0)
    pp.out.append(eof)
    return pp.out


@dataclass(eq=False)
class _Cond:
    """One open #if: was the text around it live, has a group been taken, are we past #else."""

    outer_active: bool
    taken: bool
    seen_else: bool
    span: Span


@dataclass(eq=False)
class _Cursor:
    """Where the main loop is in one file's tokens; macro arguments may be read from it."""

    toks: list[Token]
    i: int = 0


class _ExprError(Exception):
    def __init__(self, message: str, span: Span) -> None:
        super().__init__(message)
        self.span = span


@dataclass(eq=False)
class _Preprocessor:
    diags: Diagnostics
    include_dirs: tuple[Path, ...]
    read_file: Callable[[Path], str | Decoded]
    macros: dict[str, Macro] = field(default_factory=dict)
    out: list[Token] = field(default_factory=list)
    guards: dict[str, str] = field(default_factory=dict)  # file key -> its include-guard macro
    once: set[str] = field(default_factory=set)  # files that said #pragma once
    active_files: list[str] = field(default_factory=list)  # the #include stack, by file key
    expanded_tokens: int = 0  # produced by macro expansion so far (MAX_EXPANDED_TOKENS)
    argument_reads: int = 0  # tokens read as macro arguments so far, retries included (MAX_ARGUMENT_READS)
    pasted_characters: int = 0  # made by `##` so far (MAX_PASTED_CHARACTERS)
    unterminated: set[tuple[int, int]] = field(default_factory=set)  # where SZ1006 was said
    # (hide set, macro name) -> that set with the name: one set per distinct value (`_hidden`)
    hide_sets: dict[tuple[frozenset[str], str], frozenset[str]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.macros.update(_BUILTIN_MACROS)

    # ------------------------------------------------------------------ files and lines
    def run_file(self, file: SourceFile, depth: int) -> Token:
        """Preprocess one file into self.out; returns its EOF token."""
        lex_diags = Diagnostics()
        if "#" not in file.text and not any(name in file.text for name in self.macros):
            # No directive and no macro name anywhere in the text (most shaders): the loop below
            # would copy every token but the line ends and pass on every lexer diagnostic, so
            # the lexer leaves the line ends out and its tokens and diagnostics go on as they are.
            toks = tokenize(file, lex_diags, newlines=False)
            eof = toks.pop()  # the lexer's one EOF, last
            if depth == 0 and not self.out:
                self.out = toks  # the main file's tokens are the output: not copied (a megabyte's are a million)
            else:
                self.out.extend(toks)
            self.diags.extend(lex_diags)
            return eof
        toks = tokenize(file, lex_diags, newlines="directives")  # (the line ends this loop reads)
        lexed: list[Diagnostic] = list(lex_diags)
        lex_k = 0  # lexer diagnostics before this index have been passed on or dropped
        self.active_files.append(_file_key(file))
        cur = _Cursor(toks)
        conds: list[_Cond] = []
        active = True
        view: SourceFile | None = None  # the #line view in force
        # Include-guard detection (`#ifndef X` first, its `#endif` last): re-including such a
        # file while X is defined is skipped outright, and is no include cycle.
        guard: str | None = None
        guard_state = 0  # 0: nothing seen yet, 1: inside the guard, 2: guard closed, -1: no guard
        macros = self.macros
        out = self.out
        append = out.append
        while True:
            tok = toks[cur.i]
            kind = tok.kind
            if kind is _NEWLINE:
                cur.i += 1
                if lex_k < len(lexed):
                    lex_k = self._pass_lexer_diags(lexed, lex_k, tok.span.start, active, view)
                continue
            if kind is _EOF:
                break
            if kind is _HASH:
                line_start = cur.i
                j = cur.i + 1
                stop = j + 32  # a directive line is short; a longer one is searched by _line_end
                while toks[j].kind is not _NEWLINE and toks[j].kind is not _EOF:
                    j += 1
                    if j == stop:
                        j = _line_end(toks, j)
                        break
                cur.i = j
                line = toks[line_start + 1 : j]
                name = line[0].text if line and line[0].kind is _IDENT else ""
                if guard_state == 0:
                    guard_state = -1
                    if name == "ifndef" and len(line) == 2 and line[1].kind is _IDENT:
                        guard, guard_state = line[1].text, 1
                        # Tentatively: a cycle back into this file while the guard is defined is
                        # harmless (it would come out empty), so it is skipped, not an error.
                        self.guards[_file_key(file)] = guard
                elif guard_state == 2:
                    guard_state = -1
                if name in ("if", "ifdef", "ifndef", "elif", "else", "endif"):
                    was_active = active
                    active = self._conditional(name, tok, line, conds, active)
                    if guard_state == 1 and not conds:
                        guard_state = 2
                    elif guard_state == 1 and len(conds) == 1 and name in ("else", "elif"):
                        guard_state = -1  # `#ifndef X ... #else ...` is no include guard
                    keep = was_active or active
                elif active:
                    keep = name not in _RAW_DIRECTIVES
                    if name == "line" or (line and line[0].kind is TokenKind.INT):
                        new_view = self._line(tok, line, file, view, toks, j)
                        if new_view is not None:
                            view = new_view
                    elif name == "include":
                        self._include(tok, line, file, depth)
                    else:
                        self._directive(name, tok, line, file)
                else:
                    keep = False
                if lex_k < len(lexed):
                    lex_k = self._pass_lexer_diags(lexed, lex_k, toks[j].span.start, keep, view)
                continue
            if guard_state != 1:
                guard_state = -1
            if not active:
                i = cur.i + 1
                while toks[i].kind is not _HASH and toks[i].kind is not _EOF:
                    i += 1
                cur.i = i
                if lex_k < len(lexed):
                    lex_k = self._pass_lexer_diags(lexed, lex_k, toks[i].span.start, False, view)
                continue
            # Live text through the next directive: the hot loop (a megabyte is a million tokens),
            # with the index in a local, and the cursor brought up to date only for an expansion.
            i = cur.i
            while True:
                if kind is _IDENT:
                    # (past the expansion budget, _expand would copy the name as it is)
                    if tok.text in macros and self.expanded_tokens <= MAX_EXPANDED_TOKENS:
                        cur.i = i + 1
                        items: list[Item] = []
                        self._expand([(tok, _NO_NAMES)], cur, items)
                        out.extend([t for t, _ in items])
                        i = cur.i
                    else:
                        append(tok)
                        i += 1
                elif kind is _NEWLINE:
                    if lex_k < len(lexed):
                        lex_k = self._pass_lexer_diags(lexed, lex_k, tok.span.start, True, view)
                    i += 1
                elif kind is _HASH or kind is _EOF:
                    break
                else:
                    append(tok)
                    i += 1
                tok = toks[i]
                kind = tok.kind
            cur.i = i
        eof = toks[cur.i]
        if lex_k < len(lexed):
            self._pass_lexer_diags(lexed, lex_k, len(file.text) + 1, active, view)
        for c in conds:
            self.diags.error(UNTERMINATED_CONDITIONAL, "unterminated conditional directive", c.span)
        if guard is not None and guard_state != 2:
            self.guards.pop(_file_key(file), None)
        self.active_files.pop()
        return eof

    def _pass_lexer_diags(
        self, lexed: list[Diagnostic], k: int, upto: int, keep: bool, view: SourceFile | None
    ) -> int:
        """Report the lexer's diagnostics before offset `upto`, unless they lie in skipped text.

        An unterminated comment is reported even there: it swallows the rest of the file.
        """
        while k < len(lexed) and lexed[k].span is not None and lexed[k].span.start < upto:
            d = lexed[k]
            k += 1
            if keep or d.code == "X1004":
                if view is not None and d.span is not None:
                    d = Diagnostic(d.severity, d.code, d.message, Span(view, d.span.start, d.span.end), d.notes)
                self.diags.add(d)
        return k

    # ------------------------------------------------------------------ directives
    def _directive(self, name: str, hash_tok: Token, line: list[Token], file: SourceFile) -> None:
        if not line:
            return  # the null directive: a lone '#'
        if name == "define":  # (its `where` is made only for an error: a file may define thousands)
            self._define(hash_tok, line)
            return
        where = hash_tok.span.to(line[0].span)
        if name == "undef":
            if len(line) < 2 or line[1].kind is not _IDENT:
                self.diags.error(BAD_DEFINE, "macro name missing after #undef", where)
                return
            self.macros.pop(line[1].text, None)
            self._no_extra(line, 2, "#undef")
        elif name == "pragma":
            self._pragma(where, line[1:], file)
        elif name == "error":
            text = _raw_text(line[1:])
            self.diags.error(ERROR_DIRECTIVE, f"#error {text}".rstrip(), where)
        else:
            self.diags.error(UNKNOWN_DIRECTIVE, f"invalid preprocessor directive '#{line[0].text}'", where)

    def _no_extra(self, line: list[Token], n: int, what: str) -> None:
        if len(line) > n:
            self.diags.warning(EXTRA_TOKENS, f"extra tokens at end of {what} directive", line[n].span)

    def _pragma(self, where: Span, operands: list[Token], file: SourceFile) -> None:
        if operands and operands[0].is_ident("once"):
            self.once.add(_file_key(file))
            return
        self.diags.note(PRAGMA_IGNORED, f"#pragma {_raw_text(operands)} ignored".replace("  ", " "), where)

    def _define(self, hash_tok: Token, line: list[Token]) -> None:
        """`#define NAME body` or `#define NAME(params) body`; `line` is the directive after its
        '#' ('define' first). Read by index and copied once: a body of a megabyte is half a
        million tokens, and each copy touches every one of them."""
        if len(line) < 2 or line[1].kind is not _IDENT:
            self.diags.error(BAD_DEFINE, "macro name missing after #define", hash_tok.span.to(line[0].span))
            return
        name_tok = line[1]
        name = name_tok.text
        if name == "defined":
            self.diags.error(BAD_DEFINE, "'defined' cannot be used as a macro name", name_tok.span)
            return
        params: tuple[str, ...] | None = None
        variadic = False
        k = 2
        if len(line) > 2 and line[2].is_punct("(") and not line[2].space_before:
            parsed = self._params(line, name_tok)
            if parsed is None:
                return
            params, variadic, k = parsed
        body: tuple[Token, ...] = ()
        if k < len(line):  # the body, its first token without the space before it
            body = tuple(itertools.chain((_with_space(line[k], False),), itertools.islice(line, k + 1, None)))
        if not self._valid_body(body, params, name_tok):
            return
        macro = Macro(name, params, variadic, body, name_tok.span)
        old = self.macros.get(name)
        if old is not None and not old.same_definition(macro):
            notes = (("previous definition is here", old.span),) if old.span is not None else ()
            self.diags.warning(MACRO_REDEFINED, f"macro '{name}' redefined", name_tok.span, *notes)
        self.macros[name] = macro

    def _params(self, line: list[Token], name_tok: Token) -> tuple[tuple[str, ...], bool, int] | None:
        """Parse `(a, b, ...)` after a function-like macro's name (line[1], the '(' line[2]);
        the parameters, whether variadic, and the index of the body. None after an error."""
        params: list[str] = []
        k = 3
        if k < len(line) and line[k].is_punct(")"):
            return (), False, k + 1
        while k < len(line):
            t = line[k]
            if t.is_punct("..."):
                params.append("__VA_ARGS__")
                if k + 1 < len(line) and line[k + 1].is_punct(")"):
                    return tuple(params), True, k + 2
                break
            if t.kind is not _IDENT:
                break
            if t.text in params:
                self.diags.error(BAD_DEFINE, f"duplicate macro parameter '{t.text}'", t.span)
                return None
            params.append(t.text)
            if k + 1 < len(line) and line[k + 1].is_punct(")"):
                return tuple(params), False, k + 2
            if k + 1 < len(line) and line[k + 1].is_punct(","):
                k += 2
                continue
            k += 1
            break
        bad = line[k].span if k < len(line) else name_tok.span
        self.diags.error(BAD_DEFINE, f"malformed parameter list of macro '{name_tok.text}'", bad)
        return None

    def _valid_body(self, body: tuple[Token, ...], params: tuple[str, ...] | None, name_tok: Token) -> bool:
        if body and (body[0].is_punct("##") or body[-1].is_punct("##")):
            bad = body[0] if body[0].is_punct("##") else body[-1]
            self.diags.error(BAD_DEFINE, "'##' cannot appear at either end of a macro body", bad.span)
            return False
        if params is not None:
            for k, t in enumerate(body):
                if t.is_punct("#") and (k + 1 >= len(body) or body[k + 1].text not in params):
                    self.diags.error(BAD_DEFINE, "'#' is not followed by a macro parameter", t.span)
                    return False
        return True

    def _conditional(self, name: str, hash_tok: Token, line: list[Token], conds: list[_Cond], active: bool) -> bool:
        """Run #if/#ifdef/#ifndef/#elif/#else/#endif; returns whether the text after it is live.
        (The directive's span is made where it is used: an #else or #endif needs it only for an error.)"""
        if name in ("if", "ifdef", "ifndef"):
            where = hash_tok.span.to(line[0].span)
            taken = False
            if active:
                if name == "if":
                    taken = self._evaluate(line[1:], where)
                else:
                    taken = self._defined_operand(name, line, where) == (name == "ifdef")
            conds.append(_Cond(active, taken, False, where))
            return taken
        if not conds:
            self.diags.error(UNMATCHED_CONDITIONAL, f"#{name} without #if", hash_tok.span.to(line[0].span))
            return active
        c = conds[-1]
        if name == "endif":
            if c.outer_active:
                self._no_extra(line, 1, "#endif")
            conds.pop()
            return c.outer_active
        if c.seen_else:
            where = hash_tok.span.to(line[0].span)
            self.diags.error(ELSE_AFTER_ELSE, f"#{name} after #else", where, ("#if is here", c.span))
            return False
        if name == "else":
            c.seen_else = True
            if c.outer_active:
                self._no_extra(line, 1, "#else")
            live = c.outer_active and not c.taken
        else:  # elif: not evaluated once a group has been taken, as C23 says
            live = c.outer_active and not c.taken and self._evaluate(line[1:], hash_tok.span.to(line[0].span))
        c.taken = c.taken or live
        return live

    def _defined_operand(self, name: str, line: list[Token], where: Span) -> bool:
        if len(line) < 2 or line[1].kind is not _IDENT:
            self.diags.error(BAD_DIRECTIVE_SYNTAX, f"macro name missing after #{name}", where)
            return name == "ifndef"  # so that the group is skipped either way
        self._no_extra(line, 2, f"#{name}")
        return line[1].text in self.macros

    # ------------------------------------------------------------------ #include and #line
    def _include(self, hash_tok: Token, line: list[Token], file: SourceFile, depth: int) -> None:
        where = hash_tok.span.to(line[0].span)
        operands = line[1:]
        target = _include_target(operands, file)
        if target is None and operands:  # `#include MACRO`: expand, then read it again
            items: list[Item] = []
            self._expand([(t, _NO_NAMES) for t in reversed(operands)], None, items)
            target = _include_target([t for t, _ in items], None)
        if target is None:
            self.diags.error(BAD_DIRECTIVE_SYNTAX, '#include expects "FILENAME" or <FILENAME>', where)
            return
        name, quoted = target
        rel = name.replace("\\", "/")
        candidates = [Path(file.origin.name).parent / rel] if quoted else []
        candidates += [d / rel for d in self.include_dirs]
        for candidate in candidates:
            key = os.path.normpath(candidate)  # `sub/../x.fxh` is `x.fxh`, for names and cycles alike
            path = Path(key)
            if key in self.once:
                return
            guard = self.guards.get(key)
            if guard is not None and guard in self.macros:
                return
            try:
                read = self.read_file(path)
            except DecodeError as e:
                self.diags.error(OPEN_FAILED, f"failed to open source file: '{name}': {e}", where)
                return
            except OSError:
                continue
            if key in self.active_files:
                self.diags.error(RECURSIVE_INCLUDE, f"'{name}' includes itself (through this #include)", where)
                return
            if depth + 1 >= MAX_INCLUDE_DEPTH:
                self.diags.error(INCLUDE_TOO_DEEP, f"#include nested too deeply (more than {MAX_INCLUDE_DEPTH})", where)
                return
            included = SourceFile(path.as_posix(), read.text if isinstance(read, Decoded) else read)
            if isinstance(read, Decoded) and read.assumed:
                self.diags.warning(W_ENCODING_ASSUMED, read.warning, Span(included, read.at, read.at + 1))
            self.run_file(included, depth + 1)
            return
        self.diags.error(OPEN_FAILED, f"failed to open source file: '{name}'", where)

    def _line(
        self, hash_tok: Token, line: list[Token], file: SourceFile, view: SourceFile | None, toks: list[Token], j: int
    ) -> SourceFile | None:
        """`#line N "name"` (or GCC's `# N "name"`): the lines after it report as N, N+1, ..."""
        where = hash_tok.span.to(line[0].span)
        operands = line[1:] if line[0].kind is _IDENT else line
        if operands and operands[0].kind is not TokenKind.INT:
            items: list[Item] = []
            self._expand([(t, _NO_NAMES) for t in reversed(operands)], None, items)
            operands = [t for t, _ in items]
        if not operands or operands[0].kind is not TokenKind.INT or not isinstance(operands[0].value, int):
            self.diags.error(BAD_DIRECTIVE_SYNTAX, "#line expects a line number", where)
            return None
        name = (view or file).name
        if len(operands) > 1:
            if operands[1].kind is not TokenKind.STRING:
                self.diags.error(BAD_DIRECTIVE_SYNTAX, "#line expects a file name in quotes", operands[1].span)
                return None
            name = str(operands[1].value)
        physical = file.origin
        next_line = physical.line_col(hash_tok.span.start)[0] + 1
        new = SourceFile(name, "", line_delta=operands[0].value - next_line, physical=physical)
        for k in range(j, len(toks)):  # the rest of the file now reports through the view
            t = toks[k]
            toks[k] = Token(t.kind, t.text, new, t.start, t.end, t.value, t.suffix, t.space_before)
        return new

    # ------------------------------------------------------------------ #if expressions
    def _evaluate(self, operands: list[Token], where: Span) -> bool:
        if len(operands) == 1 and operands[0].kind is TokenKind.INT and isinstance(operands[0].value, int):
            return operands[0].value != 0  # `#if 0`, `#if 1`: nothing to expand, nothing to parse
        items: list[Item] = []
        pending: list[Item] = []
        k = 0
        while k < len(operands):  # `defined X` / `defined(X)` first: their operand is not expanded
            t = operands[k]
            if t.is_ident("defined"):
                k, value = self._defined(operands, k, where)
                pending.append((_int_token(value, t.span), _NO_NAMES))
                continue
            pending.append((t, _NO_NAMES))
            k += 1
        pending.reverse()
        self._expand(pending, None, items)
        toks = [t for t, _ in items]
        if not toks:
            self.diags.error(BAD_EXPRESSION, "#if with no expression", where)
            return False
        try:
            parser = _ExprParser(toks, where)
            value = parser.ternary()
            if parser.k < len(toks):
                raise _ExprError(f"unexpected '{toks[parser.k].text}' in #if expression", toks[parser.k].span)
        except _ExprError as e:
            self.diags.error(BAD_EXPRESSION, str(e), e.span)
            return False
        return value != 0

    def _defined(self, operands: list[Token], k: int, where: Span) -> tuple[int, int]:
        """Parse `defined X` or `defined ( X )` at operands[k]; (index after it, 0 or 1)."""
        paren = k + 1 < len(operands) and operands[k + 1].is_punct("(")
        n = k + 2 if paren else k + 1
        if n >= len(operands) or operands[n].kind is not _IDENT:
            self.diags.error(BAD_EXPRESSION, "macro name missing after 'defined'", operands[k].span)
            return len(operands), 0
        value = int(operands[n].text in self.macros)
        if paren:
            if n + 1 >= len(operands) or not operands[n + 1].is_punct(")"):
                self.diags.error(BAD_EXPRESSION, "missing ')' after 'defined'", operands[n].span)
                return len(operands), value
            return n + 2, value
        return n + 1, value

    # ------------------------------------------------------------------ macro expansion
    def _expand(self, pending: list[Item], cursor: _Cursor | None, out: list[Item]) -> None:
        """Expand `pending` (a stack: the next token is last) into `out` until it is empty.

        A function-like macro's arguments may continue past the end of `pending` into the file
        at `cursor` (None: the tokens stand alone, as macro arguments and #if lines do).
        """
        macros = self.macros
        while pending:
            item = pending.pop()
            tok, hide = item
            if tok.kind is _IDENT and self.expanded_tokens <= MAX_EXPANDED_TOKENS:
                m = macros.get(tok.text)
                if m is not None and tok.text not in hide and self._invoke(m, tok, hide, pending, cursor):
                    continue
            out.append(item)

    def _invoke(self, m: Macro, tok: Token, hide: frozenset[str], pending: list[Item], cursor: _Cursor | None) -> bool:
        """Push the expansion of macro `m` named by `tok`; False if `tok` is no invocation."""
        if m.span is None:  # __FILE__ / __LINE__: the outermost use site, as C says
            root = tok.span
            while root.expanded_from is not None:
                root = root.expanded_from
            if m.name == "__LINE__":
                new = _int_token(root.line, tok.span)
            else:
                quoted = '"' + _escape(root.file.name) + '"'
                new = token_at(TokenKind.STRING, quoted, tok, root.file.name, "", tok.space_before)
            pending.append((new, hide))
            return True
        if len(hide) >= MAX_EXPANSION_DEPTH:
            self._stop(f"macros expand inside each other more than {MAX_EXPANSION_DEPTH} levels deep", tok)
            return False
        if m.params is None:
            if m.plain is not None and self.expanded_tokens + len(m.body) > MAX_EXPANDED_TOKENS:
                self._spend(len(m.body), tok)  # refused before the copy is made: it is the body, token for token
                return True
            result = self._substitute(m, tok, [], self._hidden(hide, m.name))
        else:
            if not self._next_is_lparen(pending, cursor):
                return False
            self.argument_reads += len(pending)  # the copy below costs as much as reading them
            saved = (list(pending), cursor.i if cursor is not None else 0)
            collected = self._arguments(m, tok, pending, cursor)
            if collected is None:  # unterminated: leave the name alone and carry on after it
                pending[:] = saved[0]
                if cursor is not None:
                    cursor.i = saved[1]
                return False
            args, rparen_hide = collected
            result = self._substitute(m, tok, args, self._hidden(hide & rparen_hide, m.name))
        if not self._spend(len(result), tok):
            return True  # the budget is spent: the rest of the expansion is dropped
        pending.extend(reversed(result))
        return True

    def _hidden(self, hide: frozenset[str], name: str) -> frozenset[str]:
        """`hide` with `name` added, one set per distinct value: every expanded token carries its
        expansion's set, and an exponential chain (`#define A0 A1 A1`, 64 deep) makes a quarter of
        a million expansions of 64 distinct sets; a new set each took 400 MB before SZ1016."""
        key = (hide, name)
        found = self.hide_sets.get(key)
        if found is None:
            found = self.hide_sets[key] = hide | {name}
        return found

    def _spend(self, n: int, tok: Token) -> bool:
        """Count `n` expanded tokens; False (and one error) past the budget."""
        if self.expanded_tokens + n <= MAX_EXPANDED_TOKENS:
            self.expanded_tokens += n
            return True
        self._stop(f"macro expansion produces more than {MAX_EXPANDED_TOKENS} tokens (a macro that expands exponentially?)", tok)
        return False

    def _stop(self, message: str, tok: Token) -> None:
        """Report runaway expansion once, at the outermost use, and expand no macro after it."""
        if self.expanded_tokens > MAX_EXPANDED_TOKENS:
            return
        self.expanded_tokens = MAX_EXPANDED_TOKENS + 1
        root = tok.span
        while root.expanded_from is not None:
            root = root.expanded_from
        self.diags.error(EXPANSION_TOO_LARGE, message, root)

    @staticmethod
    def _next_is_lparen(pending: list[Item], cursor: _Cursor | None) -> bool:
        if pending:
            return pending[-1][0].is_punct("(")
        if cursor is None:
            return False
        toks, i = cursor.toks, cursor.i
        while toks[i].kind is _NEWLINE:
            i += 1
        return toks[i].is_punct("(")

    @staticmethod
    def _read(pending: list[Item], cursor: _Cursor | None) -> Item | None:
        """The next token of a macro invocation, or None at the end of the text (or a directive)."""
        if pending:
            return pending.pop()
        if cursor is None:
            return None
        toks = cursor.toks
        while toks[cursor.i].kind is _NEWLINE:
            cursor.i += 1
        tok = toks[cursor.i]
        if tok.kind is _HASH or tok.kind is _EOF:
            return None
        cursor.i += 1
        return tok, _NO_NAMES

    def _arguments(
        self, m: Macro, name: Token, pending: list[Item], cursor: _Cursor | None
    ) -> tuple[list[list[Item]], frozenset[str]] | None:
        """Read `( a, b, ... )` after a function-like macro's name."""
        assert m.params is not None
        self._read(pending, cursor)  # the '(' that _next_is_lparen saw
        args: list[list[Item]] = [[]]
        depth = 0
        n_params = len(m.params)
        while True:
            self.argument_reads += 1
            if self.argument_reads > MAX_ARGUMENT_READS:
                self._stop(f"macro arguments take more than {MAX_ARGUMENT_READS} tokens to read (an argument list "
                           "that does not end, inside nested macros?)", name)  # fmt: skip
                return None
            item = self._read(pending, cursor)
            if item is None:
                where = (id(name.span.file), name.span.start)
                if where not in self.unterminated:  # once per place, not once per macro it expanded in
                    self.unterminated.add(where)
                    self.diags.error(
                        UNTERMINATED_ARGUMENTS, f"unterminated argument list invoking macro '{m.name}'", name.span
                    )
                return None
            t = item[0]
            if t.kind is _PUNCT:
                if t.text == "(":
                    depth += 1
                elif t.text == ")":
                    if depth == 0:
                        break
                    depth -= 1
                elif t.text == "," and depth == 0 and not (m.variadic and len(args) == n_params):
                    args.append([])
                    continue
            args[-1].append(item)
        if n_params == 0 and len(args) == 1 and not args[0]:
            args = []
        if len(args) != n_params and not (m.variadic and len(args) == n_params - 1):
            self.diags.error(
                MACRO_ARITY,
                f"macro '{m.name}' takes {n_params} argument{'s' if n_params != 1 else ''}, {len(args)} given",
                name.span,
                *((("macro defined here", m.span),) if m.span is not None else ()),
            )
        while len(args) < n_params:
            args.append([])
        return args[:n_params], item[1]

    def _substitute(self, m: Macro, name: Token, args: list[list[Item]], hide: frozenset[str]) -> list[Item]:
        """The macro body with arguments put in, `#` and `##` applied, every token hidden `hide`."""
        if m.plain is not None:
            return self._substitute_plain(m, name, args, hide)
        use = name.span
        body = m.body
        params = m.params or ()
        expanded: dict[int, list[Item]] = {}
        res: list[Item | None] = []  # None: a placemarker (an empty argument next to '##')
        k = 0
        n = len(body)
        while k < n:
            t = body[k]
            p = params.index(t.text) if t.kind is _IDENT and t.text in params else -1
            if t.kind is _PUNCT and params and t.text == "#" and k + 1 < n:
                arg = args[params.index(body[k + 1].text)]
                res.append((_stringize(arg, _span_in(t, body[k + 1], use), t.space_before), hide))
                k += 2
                continue
            if t.kind is _PUNCT and t.text == "##" and k + 1 < n:
                nxt = body[k + 1]
                q = params.index(nxt.text) if nxt.kind is _IDENT and nxt.text in params else -1
                right = [(a, hide) for a, _ in args[q]] if q >= 0 else [(_respan(nxt, use), hide)]
                left = res.pop() if res else None
                # GNU's `, ## __VA_ARGS__`: no pasting, and the comma goes with no variable arguments
                gnu_comma = left is not None and left[0].is_punct(",") and m.variadic and q == len(params) - 1
                if left is None:
                    res.extend(right or [None])
                elif gnu_comma or not right:
                    if right or not gnu_comma:
                        res.append(left)
                    res.extend(right)
                else:
                    pasted = self._paste(left[0], right[0][0], _span_in(body[k - 1], nxt, use))
                    res.append((pasted, hide))
                    res.extend(right[1:])
                k += 2
                continue
            if p >= 0:
                if k + 1 < n and body[k + 1].is_punct("##"):
                    raw = args[p]
                    res.extend([(a, hide) for a, _ in raw] or [None])
                else:
                    if p not in expanded:
                        expanded[p] = self._expanded_argument(args[p])
                    if len(res) + self.expanded_tokens > MAX_EXPANDED_TOKENS:
                        break  # `F(x) x x x ...` of a huge argument: _invoke reports it
                    res.extend((a, h | hide if h else hide) for a, h in expanded[p])
                k += 1
                continue
            res.append((_respan(t, use), hide))
            k += 1
        return _placed([r for r in res if r is not None], name)

    def _substitute_plain(self, m: Macro, name: Token, args: list[list[Item]], hide: frozenset[str]) -> list[Item]:
        """`_substitute` for a body without `#` and `##` (the usual macro): the same result, with
        each token's parameter looked up once per definition instead of once per use."""
        assert m.plain is not None
        use = name.span
        expanded: dict[int, list[Item]] = {}
        res: list[Item] = []
        append = res.append
        for t, p in zip(m.body, m.plain, strict=True):
            if p < 0:
                append((_respan(t, use), hide))
                continue
            items = expanded.get(p)
            if items is None:
                items = expanded[p] = self._expanded_argument(args[p])
            if len(res) + self.expanded_tokens > MAX_EXPANDED_TOKENS:
                break  # `F(x) x x x ...` of a huge argument: _invoke reports it
            res.extend([(a, h | hide if h else hide) for a, h in items])
        return _placed(res, name)

    def _expanded_argument(self, arg: list[Item]) -> list[Item]:
        """A macro argument fully expanded, as C substitutes it where no `#` or `##` applies.
        One without a macro's name (most: `x`, `0.5`) expands to itself, and is not copied."""
        macros = self.macros
        for t, _ in arg:
            if t.kind is _IDENT and t.text in macros:
                items: list[Item] = []
                self._expand(list(reversed(arg)), None, items)
                return items
        return arg

    def _paste(self, left: Token, right: Token, span: Span) -> Token:
        self.pasted_characters += len(left.text) + len(right.text)
        if self.pasted_characters > MAX_PASTED_CHARACTERS:
            self._stop(f"macro expansion pastes more than {MAX_PASTED_CHARACTERS} characters with '##' "
                       "(a paste that doubles a token at every level of macros)", left)
            return left
        text = left.text + right.text
        scratch = Diagnostics()
        toks = tokenize(SourceFile(span.file.name, text), scratch)
        if len(toks) != 2 or scratch.has_errors or toks[0].kind is _HASH:
            self.diags.error(
                BAD_PASTE, f"pasting '{left.text}' and '{right.text}' does not give a valid token", span
            )
            return left
        t = toks[0]
        return token_at(t.kind, t.text, span, t.value, t.suffix, left.space_before)


class _ExprParser:
    """C's integer constant expressions over the expanded #if line (unknown names are 0)."""

    _BINARY: dict[str, int] = {
        "||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6,
        "<": 7, ">": 7, "<=": 7, ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10,
    }  # fmt: skip

    def __init__(self, toks: list[Token], where: Span) -> None:
        self.toks = toks
        self.k = 0
        self.where = where
        self.depth = 0  # open parentheses, conditionals and prefix operators (MAX_EXPR_DEPTH)

    def _peek(self) -> Token | None:
        return self.toks[self.k] if self.k < len(self.toks) else None

    def _expect(self, text: str) -> None:
        t = self._peek()
        if t is None or not t.is_punct(text):
            raise _ExprError(f"expected '{text}' in #if expression", t.span if t else self.where)
        self.k += 1

    def _enter(self, span: Span) -> None:
        self.depth += 1
        if self.depth > MAX_EXPR_DEPTH:  # deeper would exhaust Python's stack
            raise _ExprError(f"#if expression nested more than {MAX_EXPR_DEPTH} levels deep", span)

    def ternary(self) -> int:
        t = self._peek()
        self._enter(t.span if t else self.where)
        cond = self.binary(1)
        t = self._peek()
        if t is None or not t.is_punct("?"):
            self.depth -= 1
            return cond
        self.k += 1
        yes = self.ternary()
        self._expect(":")
        no = self.ternary()
        self.depth -= 1
        return yes if cond else no

    def binary(self, min_prec: int) -> int:
        left = self.unary()
        while True:
            t = self._peek()
            if t is None or t.kind is not _PUNCT:
                return left
            prec = self._BINARY.get(t.text, 0)
            if prec < min_prec:
                return left
            self.k += 1
            right = self.binary(prec + 1)
            left = _apply(t, left, right)

    def unary(self) -> int:
        t = self._peek()
        if t is None:
            raise _ExprError("#if expression ends too soon", self.toks[-1].span if self.toks else self.where)
        self.k += 1
        if t.kind is TokenKind.INT and isinstance(t.value, int):
            return t.value
        if t.kind is _IDENT:
            return 0
        if t.kind is _PUNCT:
            if t.text == "(":
                value = self.ternary()
                self._expect(")")
                return value
            if t.text in ("-", "+", "!", "~"):
                self._enter(t.span)
                v = self.unary()
                self.depth -= 1
                return _wrap({"-": -v, "+": v, "!": int(not v), "~": ~v}[t.text])
        if t.kind is TokenKind.FLOAT:
            raise _ExprError("floating-point constant in #if expression", t.span)
        raise _ExprError(f"unexpected '{t.text}' in #if expression", t.span)


def _wrap(v: int) -> int:
    """`v` as a 64-bit two's-complement integer (C's intmax_t)."""
    half = 1 << (_INT_BITS - 1)
    return (v + half) % (1 << _INT_BITS) - half


def _apply(op: Token, a: int, b: int) -> int:
    return _wrap(_apply_exact(op, a, b))


def _apply_exact(op: Token, a: int, b: int) -> int:
    o = op.text
    if o in ("/", "%"):
        if b == 0:
            raise _ExprError("division by zero in #if expression", op.span)
        q = abs(a) // abs(b) * (1 if (a < 0) == (b < 0) else -1)  # C truncates toward zero
        return q if o == "/" else a - q * b
    if o in ("<<", ">>"):
        if b < 0:
            raise _ExprError("negative shift count in #if expression", op.span)
        return a << min(b, 64) if o == "<<" else a >> b
    return {
        "||": lambda: int(bool(a) or bool(b)), "&&": lambda: int(bool(a) and bool(b)),
        "|": lambda: a | b, "^": lambda: a ^ b, "&": lambda: a & b,
        "==": lambda: int(a == b), "!=": lambda: int(a != b), "<": lambda: int(a < b),
        ">": lambda: int(a > b), "<=": lambda: int(a <= b), ">=": lambda: int(a >= b),
        "+": lambda: a + b, "-": lambda: a - b, "*": lambda: a * b,
    }[o]()  # fmt: skip


# ---------------------------------------------------------------------- small token helpers
def _line_end(toks: list[Token], i: int) -> int:
    """The index of the NEWLINE or EOF token that ends the line through toks[i]. Searched in C,
    a chunk at a time, each twice the last (linear in the line): a `#define` of a megabyte is
    one line of half a million tokens, a Python step each."""
    n = 64
    while True:
        kinds = list(map(_KIND, toks[i : i + n]))
        if _NEWLINE in kinds:
            return i + kinds.index(_NEWLINE)
        if _EOF in kinds:  # (only the last token is one)
            return i + kinds.index(_EOF)
        i += n
        n *= 2


def _file_key(file: SourceFile) -> str:
    return os.path.normpath(file.origin.name)


def _respan(tok: Token, use: Span) -> Token:
    """A macro-body token as it comes out of one expansion: body position, use site attached."""
    return Token(tok.kind, tok.text, tok.file, tok.start, tok.end, tok.value, tok.suffix, tok.space_before, use)


def _placed(result: list[Item], name: Token) -> list[Item]:
    """A macro's expansion as it stands where its name stood: spacing included."""
    if result:
        first, h = result[0]
        result[0] = (_with_space(first, name.space_before), h)
    return result


def _span_in(first: Token, last: Token, use: Span) -> Span:
    """The body text from `first` to `last`, as expanded at `use`."""
    return Span(first.span.file, first.span.start, max(first.span.end, last.span.end), use)


def _with_space(tok: Token, space: bool) -> Token:
    if tok.space_before == space:
        return tok
    return Token(tok.kind, tok.text, tok.file, tok.start, tok.end, tok.value, tok.suffix, space, tok.expanded_from)


def _int_token(value: int, span: Span) -> Token:
    return token_at(TokenKind.INT, str(value), span, value, "", True)


def _escape(text: str) -> str:
    return text.replace("\\", "\\\\").replace('"', '\\"')


def _stringize(arg: list[Item], span: Span, space: bool) -> Token:
    parts = []
    for k, (t, _) in enumerate(arg):
        if k and t.space_before:
            parts.append(" ")
        parts.append(_escape(t.text) if t.kind is TokenKind.STRING else t.text)
    inner = "".join(parts)
    return token_at(TokenKind.STRING, f'"{inner}"', span, inner, "", space)


def _raw_text(toks: list[Token]) -> str:
    """The source text from the first to the last token (comments around them left out)."""
    if not toks:
        return ""
    first, last = toks[0].span, toks[-1].span
    if first.file.origin is not last.file.origin:
        return " ".join(t.text for t in toks)
    return first.file.text[first.start : last.end]


def _include_target(operands: list[Token], file: SourceFile | None) -> tuple[str, bool] | None:
    """("name", quoted?) from `"name"` or `<name>`; None if the operands are neither."""
    if not operands:
        return None
    first = operands[0]
    if first.kind is TokenKind.STRING and first.text.endswith('"') and len(first.text) >= 2:
        return str(first.value), True
    if first.is_punct("<"):
        for k in range(1, len(operands)):
            if operands[k].is_punct(">"):
                inner = operands[1:k]
                if not inner:
                    return None
                if file is not None and all(t.span.file.origin is file.origin for t in inner):
                    return file.origin.text[first.span.end : operands[k].span.start], False
                return "".join((" " if t.space_before and i else "") + t.text for i, t in enumerate(inner)), False
    return None
