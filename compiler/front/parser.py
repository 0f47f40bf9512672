"""The parser: preprocessed tokens -> `ast.TranslationUnit`.

Recursive descent over an index-based token cursor, one pass, precedence climbing for binary
operators. The only context it keeps is C's: the set of names that denote types (built-ins, then
structs and typedefs as they are declared), which tells a cast `(float3)x` from a parenthesised
expression, a constructor `float4(...)` from a call, and a declaration from an expression statement.

Errors are fxc's `X3000: syntax error: unexpected token 'x'`. A syntax error aborts the innermost
statement (or struct field, or top-level declaration) by raising `_Abort`; the enclosing loop then
skips to a synchronisation point (a `;` or `}` that balances what the aborted construct opened, or
the start of the next line when the construct was plainly left unfinished) and carries on, so that
independent errors are all reported and nothing cascades. A second error on the same token is never
reported, which keeps a truncated file (the user is typing) down to one "unexpected end of file".
Missing braces, the one mistake that would otherwise derail everything after it, are recognised
by what follows them: a function definition in column 1 inside a block (a `}` is missing), a
statement at file level (a `{` is missing), a function header followed by a statement line.

A token is its own span (compiler.front.tokens): the parser gives tokens themselves as the spans
of the nodes it makes (`ast.Name(t, ...)`, `_cover(kw, close)`), without a call of `token.span`
for each, which was a twentieth of the parse.
"""

from __future__ import annotations

import operator

from ..diagnostics import Diagnostics
from ..source import Span
from . import ast
from .tokens import Token, TokenKind

_IDENT = TokenKind.IDENT
_PUNCT = TokenKind.PUNCT
_EOF = TokenKind.EOF
_INT = TokenKind.INT
_FLOAT = TokenKind.FLOAT
_KIND = operator.attrgetter("kind")

_SCALARS = (
    "bool", "int", "uint", "dword", "half", "float", "double",
    "min16float", "min10float", "min16int", "min12int", "min16uint",
)
_OBJECT_TYPES = (
    "void", "vector", "matrix", "string",
    "sampler", "sampler1D", "sampler2D", "sampler3D", "samplerCUBE", "sampler_state",
    "SamplerState", "SamplerComparisonState",
    "texture", "Texture", "texture1D", "texture2D", "texture3D", "textureCUBE",
    "Texture1D", "Texture2D", "Texture3D", "TextureCube",
)


def _builtin_types() -> frozenset[str]:
    names = set(_OBJECT_TYPES)
    for s in _SCALARS:
        names.add(s)
        for n in "1234":
            names.add(s + n)
            names.update(f"{s}{n}x{m}" for m in "1234")
    return frozenset(names)


BUILTIN_TYPES = _builtin_types()
"""Every built-in type name the parser knows before any struct or typedef is declared."""

_TEMPLATED = frozenset({"vector", "matrix", "Texture1D", "Texture2D", "Texture3D", "TextureCube"})
# Effect files' type names that D3D9-era HLSL also takes as variable names (`sampler Texture :
# register(s0);`, `texture Texture;`, the XNA convention fxc compiles): a type only where a
# declarator name follows it, a name everywhere else.
_SOFT_TYPES = frozenset({"Texture"})
_SAMPLER_TYPES = frozenset(
    {"sampler", "sampler1D", "sampler2D", "sampler3D", "samplerCUBE", "SamplerState", "SamplerComparisonState"}
)
_INTERPOLATION = frozenset({"nointerpolation", "linear", "centroid", "noperspective", "sample"})
# Keywords: always qualifiers, never names.
_HARD_QUALIFIERS = frozenset(
    {"static", "const", "uniform", "extern", "inline", "row_major", "column_major", "in", "out", "inout"}
)
# Words that old shaders also use as variable names (`float4 sample = ...`): qualifiers only when
# a type or another qualifier follows.
_SOFT_QUALIFIERS = frozenset({"volatile", "shared", "precise"}) | _INTERPOLATION
_DECL_QUALIFIERS = frozenset(
    {"static", "const", "uniform", "extern", "inline", "row_major", "column_major", "volatile", "shared", "precise"}
) | _INTERPOLATION
_PARAM_MODIFIERS = frozenset(
    {"in", "out", "inout", "uniform", "const", "precise", "row_major", "column_major"}
) | _INTERPOLATION
_FIELD_QUALIFIERS = frozenset({"const", "precise", "row_major", "column_major"}) | _INTERPOLATION
_RESERVED = _HARD_QUALIFIERS | frozenset(
    {
        "if", "else", "for", "while", "do", "switch", "case", "default", "break", "continue", "return",
        "discard", "struct", "typedef", "true", "false", "register", "sampler_state",
    }
)
# The words besides type names that may start a declaration statement (see _starts_decl).
_DECL_WORDS = frozenset({"struct", "typedef"}) | _HARD_QUALIFIERS | _SOFT_QUALIFIERS
_TECHNIQUE = frozenset({"technique", "technique10", "technique11"})
_STATEMENT_KEYWORDS = frozenset(
    {"if", "else", "for", "while", "do", "switch", "case", "default", "break", "continue", "return", "discard"}
)

_BINARY_PRECEDENCE = {
    "||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6,
    "<": 7, ">": 7, "<=": 7, ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10,
}
_SHIFT_PRECEDENCE = 8  # template sizes: `vector<float, 3>` must not read `>` as greater-than
_ASSIGN_OPS = frozenset({"=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>="})
_PREFIX_OPS = frozenset({"-", "+", "!", "~", "++", "--"})
_POSTFIX_OPS = frozenset({".", "[", "++", "--"})
_CLOSERS = {")": "(", "]": "["}

MAX_NESTING = 64
"""Statements and parenthesised expressions nest at most this deep: far beyond real shaders, well
inside Python's recursion limit."""


def parse(tokens: list[Token], diags: Diagnostics, *, preprocessed: bool = False) -> ast.TranslationUnit:
    """The syntax tree of a preprocessed token stream; syntax errors go to `diags`, never raise.

    `preprocessed=True`: the tokens are compiler.front.preprocess's, which has nothing for the
    parser to drop (no NEWLINE or HASH, one EOF, last), so they are not scanned for them (four
    passes over every token)."""
    return _Parser(tokens, diags, preprocessed).unit()


class _Abort(Exception):
    """A syntax error was reported: unwind to the nearest recovery point."""


class _Parser:
    # Slots: the cursor (`pos`) is read and written several times per token.
    __slots__ = ("diags", "toks", "toks_copied", "pos", "types", "depth", "error_pos", "items")

    def __init__(self, tokens: list[Token], diags: Diagnostics, preprocessed: bool = False) -> None:
        self.diags = diags
        self.toks = tokens if preprocessed else self._clean(tokens)
        self.toks_copied = self.toks is not tokens  # the caller's list is copied before it changes
        self.pos = 0
        # The type names known so far: the built-in set itself until a struct or typedef adds one
        # (`_declare_type` copies it then), so that a shader declaring none costs no copy of 274 names.
        self.types: frozenset[str] | set[str] = BUILTIN_TYPES
        self.depth = 0
        self.error_pos = -1  # token index of the latest error (reported or suppressed)
        self.items: list[ast.TopLevel] = []

    # ------------------------------------------------------------------ cursor and errors
    def _clean(self, tokens: list[Token]) -> list[Token]:
        """Drop NEWLINE tokens; a directive line left in (no preprocessor ran) is one error."""
        # The preprocessor's output has nothing to drop: seen by scans in C, not a loop in Python,
        # and used as it is (not copied: a megabyte's list is long).
        kinds = list(map(_KIND, tokens))
        one_eof_last = bool(kinds) and kinds[-1] is _EOF and kinds.count(_EOF) == 1
        if one_eof_last and TokenKind.NEWLINE not in kinds and TokenKind.HASH not in kinds:
            return tokens
        out: list[Token] = []
        directive: Span | None = None  # the latest token of a directive line being dropped
        for t in tokens:
            kind = t.kind
            if kind is _EOF:
                out.append(t)
                break
            if kind is TokenKind.NEWLINE:
                directive = None
                continue
            if directive is not None:
                if t.span.file is directive.file and "\n" not in t.span.file.text[directive.end : t.span.start]:
                    directive = t.span
                    continue
                directive = None
            if kind is TokenKind.HASH:
                self.diags.error("X3000", "unexpected preprocessor directive", t.span)
                directive = t.span
                continue
            out.append(t)
        if not out or out[-1].kind is not _EOF:
            last = out[-1] if out else (tokens[-1] if tokens else None)
            if last is None:
                return []
            end = last.span.end
            out.append(Token(_EOF, "", last.file, end, end))
        return out

    def _declare_type(self, name: str) -> None:
        if self.types is BUILTIN_TYPES:
            self.types = set(BUILTIN_TYPES)
        self.types.add(name)

    def _next(self) -> Token:
        t = self.toks[self.pos]
        if t.kind is not _EOF:
            self.pos += 1
        return t

    def _at(self, text: str) -> bool:
        # Token texts cannot collide across kinds (strings keep their quotes), so text alone decides.
        return self.toks[self.pos].text == text

    def _peek(self, k: int) -> Token:
        return self.toks[min(self.pos + k, len(self.toks) - 1)]

    def _prev(self) -> Token:
        # (the usual callers, which have just consumed a token, read `self.toks[self.pos - 1]`)
        return self.toks[self.pos - 1] if self.pos > 0 else self.toks[0]

    def _accept(self, text: str) -> Token | None:
        t = self.toks[self.pos]
        if t.text == text and t.kind is not _EOF:
            self.pos += 1
            return t
        return None

    def _expect(self, text: str) -> Token:
        t = self.toks[self.pos]
        if t.text == text and t.kind is not _EOF:
            self.pos += 1
            return t
        raise self._unexpected()

    def _unexpected(self) -> _Abort:
        t = self.toks[self.pos]
        if t.kind is _EOF:
            message = "syntax error: unexpected end of file"
        elif t.kind is TokenKind.INT:
            message = "syntax error: unexpected integer constant"
        elif t.kind is TokenKind.FLOAT:
            message = "syntax error: unexpected float constant"
        elif t.kind is TokenKind.STRING:
            message = "syntax error: unexpected string constant"
        else:
            message = f"syntax error: unexpected token '{t.text}'"
        return self._fail("X3000", message)

    def _fail(self, code: str, message: str, *notes: tuple[str, Span | None]) -> _Abort:
        """Report an error at the current token (once per token) and return the abort to raise."""
        if self.pos != self.error_pos:
            self.diags.error(code, message, self.toks[self.pos].span, *notes)
            self.error_pos = self.pos
        return _Abort()

    def _enter(self) -> None:
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise self._too_deep()

    def _too_deep(self) -> _Abort:
        return self._fail("SZ0100", f"statements or expressions nested more than {MAX_NESTING} levels deep")

    def _first_on_line(self, i: int) -> bool:
        if i == 0:
            return True
        a, b = self.toks[i - 1].span, self.toks[i].span
        return a.file is not b.file or "\n" in a.file.text[a.end : b.start]

    def _recover(self, start: int, *, top_level: bool) -> None:
        """After an error in the construct that began at token `start`, move to where the next
        one can begin; always forward, so that no loop can spin."""
        last = len(self.toks) - 1
        at_least = start if not top_level and self.toks[start].text == "}" else min(start + 1, last)
        self.pos = max(self._resync(start, top_level), at_least)
        if self.pos == last:
            self.error_pos = last  # skipped to the end: "unexpected end of file" would only repeat it
        if top_level and self.toks[self.pos - 1].text == "}":
            self._accept(";")

    def _resync(self, start: int, top_level: bool) -> int:
        """Where to resume: past the `;` or `}` that ends the broken construct (balancing what it
        opened), before a `}` that closes the enclosing block, or at the error token itself when
        it starts a fresh line outside any bracket (the construct was plainly left unfinished)."""
        toks = self.toks
        err = max(self.error_pos, start)
        last = len(toks) - 1
        if (
            start < err < last
            and toks[err].kind is _IDENT
            and self._first_on_line(err)
            and not self._open_brackets(start, err)
            and (not top_level or self._starts_top_level(err))
        ):
            return err
        in_for = self._keyword_after_attributes(start) == "for"
        stack: list[str] = []
        for i in range(start, last):
            t = toks[i]
            if t.kind is not _PUNCT:
                continue
            x = t.text
            if x in ("(", "[", "{"):
                stack.append(x)
            elif x in _CLOSERS:
                if stack and stack[-1] == _CLOSERS[x]:
                    stack.pop()
            elif x == "}":
                if "{" in stack:
                    while stack.pop() != "{":
                        pass
                    if i >= err and "{" not in stack:
                        return i + 1
                elif i >= err:
                    return i + 1 if top_level else i  # a stray `}` at top level is skipped
            elif x == ";" and i >= err and "{" not in stack and (not stack or not in_for):
                return i + 1
        return last

    def _keyword_after_attributes(self, i: int) -> str:
        toks, last = self.toks, len(self.toks) - 1
        while i < last and toks[i].text == "[":
            while i < last and toks[i].text != "]":
                i += 1
            i += 1
        return toks[min(i, last)].text

    def _open_brackets(self, start: int, end: int) -> list[str]:
        stack: list[str] = []
        for t in self.toks[start:end]:
            if t.kind is _PUNCT:
                if t.text in ("(", "[", "{"):
                    stack.append(t.text)
                elif t.text in (")", "]", "}") and stack:
                    stack.pop()
        return stack

    def _starts_top_level(self, i: int) -> bool:
        x = self.toks[i].text
        return x in self.types or x in _DECL_QUALIFIERS or x in ("struct", "typedef") or x in _TECHNIQUE

    # ------------------------------------------------------------------ the file
    def unit(self) -> ast.TranslationUnit:
        if not self.toks:
            return ast.TranslationUnit([])
        end = self.toks[-1].span
        try:
            while self.toks[self.pos].kind is not _EOF:
                start = self.pos
                self.depth = 0
                try:
                    item = self._top_level()
                    if item is not None:
                        self.items.append(item)
                except _Abort:
                    self._recover(start, top_level=True)
        except RecursionError:  # MAX_NESTING should make this unreachable; never a traceback
            self._fail("SZ0100", "shader nested too deeply to parse")
        return ast.TranslationUnit(self.items, end)

    def _top_level(self) -> ast.TopLevel | None:
        t = self.toks[self.pos]
        if t.kind is _PUNCT and t.text == ";":
            self.pos += 1
            return None
        if t.kind is _IDENT and (t.text in _TECHNIQUE or t.text.lower() == "technique"):  # fxc: any case
            self._skip_technique()
            return None
        attrs = self._attributes() if t.text == "[" else []
        if self._starts_orphan_statement():
            self._orphan_statements()
            return None
        if self._at("typedef"):
            return self._typedef()
        quals = self._qualifiers(_DECL_QUALIFIERS)
        if self._at_struct_definition():
            return self._struct_decl(t, quals)
        type_ = self._type()
        name = self._name()
        if self._at("("):
            return self._function(t, attrs, quals, type_, name)
        return self._var_decl_rest(t, quals, type_, name)

    def _starts_orphan_statement(self) -> bool:
        """A statement where a declaration should be: `while (...)`, `c.r = 1;`, `++i;`, `{`."""
        t = self.toks[self.pos]
        if t.kind is _PUNCT:
            return t.text in ("++", "--", "{")
        if t.kind is not _IDENT:
            return False
        x = t.text
        if x in _STATEMENT_KEYWORDS:
            return True
        if x in self.types or x in _RESERVED or x in _DECL_QUALIFIERS:
            return False
        n = self._peek(1).text
        return n in _ASSIGN_OPS or n in (".", "[", "++", "--")

    def _orphan_statements(self) -> None:
        """Statements at file level come from a block closed too early (a `{` is missing). After
        one error, they are read as statements, silently, through the `}` that ends them."""
        self._unexpected()  # reported; nothing to unwind
        diags, self.diags = self.diags, Diagnostics()
        toks = self.toks
        try:
            while True:
                t = toks[self.pos]
                if t.kind is _EOF or self._at_definition():
                    return
                if t.kind is _PUNCT and t.text == "}":
                    self.pos += 1
                    return
                self._recovering_statement()
        finally:
            self.diags = diags

    def _skip_technique(self) -> None:
        """`technique T < annotations > { pass P { ... } }`: effect-file state, parsed and dropped."""
        self._next()
        if self.toks[self.pos].kind is _IDENT:
            self.pos += 1
        if self._at("<"):
            self._annotations()
        if not self._at("{"):
            raise self._unexpected()
        depth = 0
        while True:
            t = self.toks[self.pos]
            if t.kind is _EOF:
                raise self._unexpected()
            self.pos += 1
            if t.text == "{":
                depth += 1
            elif t.text == "}":
                depth -= 1
                if depth == 0:
                    break
        self._accept(";")

    # ------------------------------------------------------------------ declarations
    def _qualifiers(self, allowed: frozenset[str]) -> list[str]:
        out: list[str] = []
        toks = self.toks
        while True:
            t = toks[self.pos]
            if t.kind is not _IDENT or t.text not in allowed:
                return out
            if t.text not in _HARD_QUALIFIERS:
                n = self._peek(1)
                follows_type = n.kind is _IDENT and (n.text in self.types or n.text in allowed or n.text == "struct")
                if not follows_type and n.kind is not _EOF:  # at the end (being typed) it may be either
                    return out
            out.append(t.text)
            self.pos += 1

    def _at_struct_definition(self) -> bool:
        if not self._at("struct"):
            return False
        n = self._peek(1)
        # `struct S {`, or `struct S` with S not yet a type (there are no forward declarations)
        return n.text == "{" or (n.kind is _IDENT and (self._peek(2).text == "{" or n.text not in self.types))

    def _type(self) -> ast.TypeName:
        t = self.toks[self.pos]
        if t.kind is _IDENT and t.text == "struct":  # `struct S s;`: C's elaborated type name
            self.pos += 1
            t = self.toks[self.pos]
            if t.kind is not _IDENT or t.text not in self.types:
                raise self._unexpected()
        if t.kind is not _IDENT or t.text not in self.types:
            if t.kind is _IDENT and t.text not in _RESERVED:
                raise self._fail("X3000", f"unrecognized identifier '{t.text}'")
            raise self._unexpected()
        self.pos += 1
        args: list[ast.TypeName | ast.Expr] = []
        if t.text in _TEMPLATED and self._at("<"):
            self.pos += 1
            self._enter()
            while True:
                n = self.toks[self.pos]
                if n.kind is _IDENT and n.text in self.types:
                    args.append(self._type())
                else:
                    args.append(self._binary(_SHIFT_PRECEDENCE))
                if not self._accept(","):
                    break
            self._expect(">")
            self.depth -= 1
        return ast.TypeName(t.text, _cover(t, self.toks[self.pos - 1]), args)

    def _name(self) -> Token:
        t = self.toks[self.pos]
        if t.kind is not _IDENT or t.text in _RESERVED or (t.text in self.types and t.text not in _SOFT_TYPES):
            raise self._unexpected()
        self.pos += 1
        return t

    def _array_dims(self) -> list[ast.Expr | None]:
        dims: list[ast.Expr | None] = []
        while self._accept("["):
            if self._accept("]"):
                dims.append(None)
            else:
                dims.append(self._assign())
                self._expect("]")
        return dims

    def _var_decl_rest(self, start: Token, quals: list[str], type_: ast.TypeName, name: Token) -> ast.VarDecl:
        declarators = [self._declarator(type_, name)]
        while self._accept(","):
            declarators.append(self._declarator(type_, self._name()))
        self._expect(";")
        return ast.VarDecl(quals, type_, declarators, _cover(start, self.toks[self.pos - 1]))

    def _declarator(self, type_: ast.TypeName, name: Token) -> ast.Declarator:
        toks = self.toks
        dims = self._array_dims() if toks[self.pos].text == "[" else []
        semantic: str | None = None
        semantic_span: Span | None = None
        register: ast.RegisterBinding | None = None
        while self._accept(":"):
            if self._at("register"):
                register = self._register()
            else:
                s = self._name()
                semantic, semantic_span = s.text, s
        if self._at("<"):
            self._annotations()
        initializer: ast.Expr | None = None
        if self._accept("="):
            initializer = self._initializer(allow_string=type_.name == "string")
        elif self._at("{") and type_.name in _SAMPLER_TYPES:  # D3D10 style: `SamplerState s { ... };`
            initializer = self._state_block(self.toks[self.pos])
        return ast.Declarator(
            name.text, name, dims, semantic, semantic_span, register, initializer,
            _cover(name, self.toks[self.pos - 1]),
        )

    def _register(self) -> ast.RegisterBinding:
        kw = self._next()
        self._expect("(")
        first = self._register_word()
        profile: str | None = None
        register = first
        if self._accept(","):
            profile, register = first, self._register_word()
        close = self._expect(")")
        return ast.RegisterBinding(profile, register, _cover(kw, close))

    def _register_word(self) -> str:
        t = self.toks[self.pos]
        if t.kind is not _IDENT:
            raise self._unexpected()
        self.pos += 1
        return t.text

    def _annotations(self) -> None:
        """`< string UIName = "x"; float UIMin = 0; >`: checked for syntax, then dropped."""
        self._expect("<")
        while True:
            t = self.toks[self.pos]
            if t.text == ">=":  # `float v <...>= 0;` lexes `>=`: split it back into `>` and `=`
                s = t
                if not self.toks_copied:  # the caller's tokens stay as they were
                    self.toks, self.toks_copied = list(self.toks), True
                self.toks[self.pos : self.pos + 1] = [
                    Token(_PUNCT, ">", s.file, s.start, s.start + 1, space_before=t.space_before, expanded_from=s.expanded_from),
                    Token(_PUNCT, "=", s.file, s.start + 1, s.end, expanded_from=s.expanded_from),
                ]
                t = self.toks[self.pos]
            if t.text == ">":
                self.pos += 1
                return
            self._qualifiers(_DECL_QUALIFIERS)
            type_ = self._type()
            while True:
                self._name()
                self._array_dims()
                self._expect("=")
                self._initializer(allow_string=type_.name == "string")
                if not self._accept(","):
                    break
            self._expect(";")

    def _initializer(self, *, allow_string: bool = False) -> ast.Expr | None:
        t = self.toks[self.pos]
        if t.text == "{":
            return self._init_list()
        if t.kind is _IDENT and t.text == "sampler_state":
            self.pos += 1
            return self._state_block(t)
        if allow_string and t.kind is TokenKind.STRING:
            # A `string` variable (effect-file metadata): the AST has no string values; dropped.
            while self.toks[self.pos].kind is TokenKind.STRING:
                self.pos += 1
            return None
        return self._assign()

    def _init_list(self) -> ast.InitList:
        self._enter()
        open_ = self._expect("{")
        items: list[ast.Expr] = []
        while not self._at("}"):
            item = self._initializer()
            if item is not None:
                items.append(item)
            if not self._accept(","):
                break
        close = self._expect("}")
        self.depth -= 1
        return ast.InitList(_cover(open_, close), items)

    def _state_block(self, start: Token) -> ast.StateBlock:
        """`{ Texture = <tex>; AddressU = Clamp; }`: names and values kept as their text."""
        self._expect("{")
        entries: list[tuple[str, str, Span]] = []
        toks = self.toks
        while not self._at("}"):
            if self._accept(";"):
                continue
            first = self.pos
            while not self._at("="):
                t = toks[self.pos]
                if t.kind is _EOF or (t.kind is _PUNCT and t.text in (";", "{", "}")) or self.pos - first > 8:
                    raise self._unexpected()
                self.pos += 1
            if self.pos == first:
                raise self._unexpected()
            name_end = self.pos
            self.pos += 1
            value_start = self.pos
            depth = 0
            while True:
                t = toks[self.pos]
                if t.kind is _EOF or (depth == 0 and t.text in (";", "}")):
                    break
                if t.text in ("(", "[", "{"):
                    depth += 1
                elif t.text in (")", "]", "}"):
                    depth -= 1
                self.pos += 1
            if self.pos == value_start or not self._at(";"):
                raise self._unexpected()
            value_end = self.pos
            self.pos += 1
            entries.append(
                (
                    _join(toks[first:name_end]),
                    _join(toks[value_start:value_end]),
                    _cover(toks[first], toks[value_end - 1]),
                )
            )
        close = self._next()
        return ast.StateBlock(_cover(start, close), entries)

    def _struct_body(self) -> ast.StructDecl:
        kw = self._expect("struct")
        name: str | None = None
        if self.toks[self.pos].kind is _IDENT:
            name = self._name().text
        open_ = self._expect("{")
        if name is not None:
            self._declare_type(name)  # known from here on, as in C
        fields: list[ast.StructField] = []
        while not self._at("}"):
            if self.toks[self.pos].kind is _EOF:
                raise self._unexpected()
            if self._at_file_level_start():
                self._unclosed(open_)
                return ast.StructDecl(name, fields, _cover(kw, self._prev()))
            start, depth = self.pos, self.depth
            try:
                self._struct_fields(fields)
            except _Abort:
                self.depth = depth
                self._recover(start, top_level=False)
        close = self._next()
        return ast.StructDecl(name, fields, _cover(kw, close))

    def _struct_fields(self, fields: list[ast.StructField]) -> None:
        start = self.toks[self.pos]
        quals = self._qualifiers(_FIELD_QUALIFIERS)
        type_ = self._type()
        while True:
            name = self._name()
            dims = self._array_dims()
            semantic: str | None = None
            while self._accept(":"):
                if self._at("register"):
                    self._register()
                else:
                    semantic = self._name().text
            fields.append(ast.StructField(quals, type_, name.text, dims, semantic, _cover(start, self._prev())))
            if not self._accept(","):
                break
        self._expect(";")

    def _struct_decl(self, start: Token, quals: list[str]) -> ast.StructDecl:
        decl = self._struct_body()
        t = self.toks[self.pos]
        if t.text == ";":
            self.pos += 1
        elif t.kind is _IDENT and t.text not in _RESERVED and t.text not in self.types:
            type_ = ast.TypeName(decl.name or "", decl.span)
            decl.variables = self._var_decl_rest(start, quals, type_, self._name())
        else:
            self._unexpected()  # the common missing `;`: reported, but the struct itself is kept
        decl.span = _cover(start, self._prev())
        return decl

    def _typedef(self) -> ast.TypedefDecl:
        kw = self._expect("typedef")
        quals = self._qualifiers(frozenset({"const"}))
        type_: ast.TypeName | ast.StructDecl = self._struct_body() if self._at_struct_definition() else self._type()
        names: list[tuple[str, list[ast.Expr | None], Span]] = []
        while True:
            name = self._name()
            dims = self._array_dims()
            names.append((name.text, dims, _cover(name, self._prev())))
            self._declare_type(name.text)
            if not self._accept(","):
                break
        self._expect(";")
        return ast.TypedefDecl(quals, type_, names, _cover(kw, self._prev()))

    def _function(
        self, start: Token, attrs: list[ast.Attribute], modifiers: list[str], return_type: ast.TypeName, name: Token
    ) -> ast.FunctionDecl:
        self._expect("(")
        params: list[ast.Param] = []
        if self._at("void") and self._peek(1).text == ")":
            self.pos += 1
        if not self._at(")"):
            while True:
                params.append(self._param())
                if not self._accept(","):
                    break
        self._expect(")")
        semantic: str | None = None
        semantic_span: Span | None = None
        if self._accept(":"):
            s = self._name()
            semantic, semantic_span = s.text, s
        body: ast.Block | None = None
        if self._at("{"):
            body = self._block()
        elif not self._accept(";"):
            t = self.toks[self.pos]
            if t.kind is not _IDENT or not self._first_on_line(self.pos) or self._at_definition():
                raise self._unexpected()
            self._unexpected()  # a statement on the next line: the body's `{` is missing; read it anyway
            body = self._block_rest(t)
        return ast.FunctionDecl(
            attrs, modifiers, return_type, name.text, name, params, semantic, semantic_span, body,
            _cover(start, self.toks[self.pos - 1]),
        )

    def _param(self) -> ast.Param:
        start = self.toks[self.pos]
        modifiers = self._qualifiers(_PARAM_MODIFIERS)
        type_ = self._type()
        t = self.toks[self.pos]
        if t.kind is _IDENT and t.text not in _RESERVED and (t.text not in self.types or t.text in _SOFT_TYPES):
            self.pos += 1
            name, name_span = t.text, t
        else:  # a prototype may leave its parameters unnamed
            name, name_span = "", type_.span
        dims = self._array_dims()
        semantic: str | None = None
        semantic_span: Span | None = None
        register: ast.RegisterBinding | None = None
        while self._accept(":"):
            if self._at("register"):
                register = self._register()  # `uniform sampler2D s : register(s0)` of an entry point
            else:
                s = self._name()
                semantic, semantic_span = s.text, s
        if self._at("<"):
            self._annotations()
        default = self._initializer() if self._accept("=") else None
        return ast.Param(
            modifiers, type_, name, name_span, dims, semantic, semantic_span, default,
            _cover(start, self.toks[self.pos - 1]), register,
        )

    def _attributes(self) -> list[ast.Attribute]:
        """`[unroll]`, `[unroll(8)]`, `[numthreads(8, 8, 1)]`, `[loop][fastopt]`."""
        out: list[ast.Attribute] = []
        while self._at("["):
            open_ = self._next()
            pending: list[tuple[str, list[ast.Expr]]] = []
            while True:
                name = self._register_word()
                args: list[ast.Expr] = []
                if self._accept("("):
                    if not self._at(")"):
                        args.append(self._assign())
                        while self._accept(","):
                            args.append(self._assign())
                    self._expect(")")
                pending.append((name, args))
                if not self._accept(","):
                    break
            close = self._expect("]")
            out.extend(ast.Attribute(n, a, _cover(open_, close)) for n, a in pending)
        return out

    # ------------------------------------------------------------------ statements
    def _block(self) -> ast.Block:
        return self._block_rest(self._expect("{"))

    def _block_rest(self, open_: Token) -> ast.Block:
        """The statements of a block whose `{` is `open_`, through its `}`."""
        body: list[ast.Stmt] = []
        while not self._braces_end(open_):
            stmt = self._recovering_statement()
            if stmt is not None:
                body.append(stmt)
        return ast.Block(_cover(open_, self.toks[self.pos - 1]), body)

    def _braces_end(self, open_: Token) -> bool:
        """Whether the statements inside the `{` `open_` end here: at their `}` (consumed), or,
        reported, at the end of the file or at the next top-level definition (the `}` is missing)."""
        t = self.toks[self.pos]
        if t.kind is _PUNCT and t.text == "}":
            self.pos += 1
            return True
        if t.kind is _EOF:
            self._unexpected()  # report only: the braces end with the file
            return True
        x = t.text
        if x not in self.types and x not in _DECL_QUALIFIERS and x[:1] not in "tT":
            return False  # the usual statement start (`x = ...`, `return`): no definition starts so
        if self._at_definition():
            self._unclosed(open_)
            return True
        return False

    def _recovering_statement(self) -> ast.Stmt | None:
        """A statement, or None after a syntax error in it (reported, and skipped)."""
        start, depth = self.pos, self.depth
        try:
            return self._statement()
        except _Abort:
            self.depth = depth
            self._recover(start, top_level=False)
            if self._keyword_after_attributes(start) == "if" and self._accept("else"):
                self._substatement()  # the broken if's else branch: parsed, and dropped with it
            return None

    def _substatement(self) -> ast.Stmt:
        """The body of an if/else/loop: a broken one becomes an empty statement, so that the
        `else` or the rest of the loop after it still parses."""
        start = self.toks[self.pos]
        stmt = self._recovering_statement()
        return stmt if stmt is not None else ast.Empty(_cover(start, self._prev()))

    def _at_definition(self) -> bool:
        """At a statement start: a `technique`, or `float4 f(` at the start of a line, which only
        begins a definition at file level; the enclosing block lacks its `}`."""
        toks = self.toks
        t = toks[self.pos]
        if t.kind is not _IDENT:
            return False
        if t.text in _TECHNIQUE or (len(t.text) == 9 and t.text.lower() == "technique"):  # no lower() per statement
            return True
        i = self.pos
        last = len(toks) - 1
        while i < last and toks[i].text in _DECL_QUALIFIERS:
            i += 1
        return (
            toks[i].text in self.types
            and i + 2 <= last
            and toks[i + 1].kind is _IDENT
            and toks[i + 2].text == "("
            and self._first_on_line(self.pos)
            and t.column == 1
        )

    def _at_file_level_start(self) -> bool:
        """Inside a struct: a line that starts in column 1 with what only begins file-level code."""
        t = self.toks[self.pos]
        if self._at_definition():
            return True
        return (
            t.text in ("typedef", "struct", "[", "static", "uniform", "extern")
            and self._first_on_line(self.pos)
            and t.column == 1
        )

    def _unclosed(self, open_: Token) -> None:
        t = self.toks[self.pos]
        self._fail("X3000", f"syntax error: unexpected token '{t.text}'", ("this '{' is never closed", open_))

    def _statement(self) -> ast.Stmt:
        self.depth += 1  # `_enter`, inlined: once per statement
        if self.depth > MAX_NESTING:
            raise self._too_deep()
        try:  # one function, not two: this runs once per statement
            t = self.toks[self.pos]
            attrs: list[ast.Attribute] = []
            if t.text == "[":
                attrs = self._attributes()
                t = self.toks[self.pos]
            if t.kind is _PUNCT:
                if t.text == "{":
                    return self._block()
                if t.text == ";":
                    self.pos += 1
                    return ast.Empty(t)
            elif t.kind is _IDENT:
                x = t.text
                if x in _STATEMENT_KEYWORDS:  # (one test for the usual statement, which starts with none)
                    if x == "if":
                        return self._if(attrs)
                    if x == "for":
                        return self._for(attrs)
                    if x == "while":
                        return self._while(attrs)
                    if x == "do":
                        return self._do(attrs)
                    if x == "switch":
                        return self._switch(attrs)
                    if x in ("break", "continue", "discard"):
                        self.pos += 1
                        end = self._expect(";")
                        cls = ast.Break if x == "break" else ast.Continue if x == "continue" else ast.Discard
                        return cls(_cover(t, end))
                    if x == "return":
                        self.pos += 1
                        value = None if self._at(";") else self._expr()
                        end = self._expect(";")
                        return ast.Return(_cover(t, end), value)
                if (x in self.types or x in _DECL_WORDS) and self._starts_decl():  # no call for `x = ...`
                    decl = self._local_decl()
                    return ast.DeclStmt(decl.span, decl)
                if x not in _RESERVED and self.toks[self.pos + 1].kind is _IDENT:  # an IDENT is no EOF: pos + 1 exists
                    raise self._fail("X3000", f"unrecognized identifier '{x}'")
            expr = self._expr()
            end = self._expect(";")
            return ast.ExprStmt(_cover(t, end), expr)
        finally:
            self.depth -= 1

    def _starts_decl(self) -> bool:
        t = self.toks[self.pos]
        if t.kind is not _IDENT:
            return False
        x = t.text
        if x in _SOFT_TYPES:
            return self._peek(1).kind is _IDENT and self._peek(1).text not in _RESERVED
        if x in self.types:
            return self.toks[self._after_type(self.pos)].text != "("  # `float4(...)` starts an expression
        if x in ("struct", "typedef") or x in _HARD_QUALIFIERS:
            return True
        if x in _SOFT_QUALIFIERS:
            n = self._peek(1)
            return n.kind is _IDENT and (n.text in self.types or n.text in _DECL_QUALIFIERS)
        return False

    def _local_decl(self) -> ast.VarDecl | ast.StructDecl | ast.TypedefDecl:
        start = self.toks[self.pos]
        if start.text == "typedef":
            return self._typedef()
        quals = self._qualifiers(_DECL_QUALIFIERS)
        if self._at_struct_definition():
            return self._struct_decl(start, quals)
        type_ = self._type()
        return self._var_decl_rest(start, quals, type_, self._name())

    def _paren_condition(self) -> ast.Expr:
        """`( expr )` of if/while/switch. A broken condition is skipped to its `)` so that the
        statement around it still parses (the placeholder is never checked: errors stop that)."""
        open_at = self.pos
        open_ = self._expect("(")
        depth = self.depth
        try:
            cond = self._expr()
            self._expect(")")
            return cond
        except _Abort:
            close = self._matching_paren(open_at)
            if close is None:
                raise
            self.depth = depth
            self.pos = close + 1
            return ast.BoolLiteral(_cover(open_, self.toks[close]), False)

    def _matching_paren(self, i: int) -> int | None:
        toks = self.toks
        depth = 0
        for j in range(i, len(toks) - 1):
            x = toks[j].text
            if x == "(":
                depth += 1
            elif x == ")":
                depth -= 1
                if depth == 0:
                    return j
            elif x in (";", "{", "}"):
                return None
        return None

    def _if(self, attrs: list[ast.Attribute]) -> ast.If:
        kw = self._next()
        cond = self._paren_condition()
        then = self._substatement()
        otherwise = self._substatement() if self._accept("else") else None
        return ast.If(_cover(kw, self.toks[self.pos - 1]), cond, then, otherwise, attrs)

    def _for(self, attrs: list[ast.Attribute]) -> ast.For:
        kw = self._next()
        self._expect("(")
        init: ast.Stmt | None = None
        t = self.toks[self.pos]
        if t.text == ";":
            self.pos += 1
        elif self._starts_decl():
            decl = self._local_decl()
            init = ast.DeclStmt(decl.span, decl)
        else:
            e = self._expr()
            init = ast.ExprStmt(_cover(t, self._expect(";")), e)
        cond = None if self._at(";") else self._expr()
        self._expect(";")
        step = None if self._at(")") else self._expr()
        self._expect(")")
        body = self._substatement()
        return ast.For(_cover(kw, self.toks[self.pos - 1]), init, cond, step, body, attrs)

    def _while(self, attrs: list[ast.Attribute]) -> ast.While:
        kw = self._next()
        cond = self._paren_condition()
        body = self._substatement()
        return ast.While(_cover(kw, self.toks[self.pos - 1]), cond, body, attrs)

    def _do(self, attrs: list[ast.Attribute]) -> ast.DoWhile:
        kw = self._next()
        body = self._substatement()
        self._expect("while")
        cond = self._paren_condition()
        end = self._expect(";")
        return ast.DoWhile(_cover(kw, end), body, cond, attrs)

    def _switch(self, attrs: list[ast.Attribute]) -> ast.Switch:
        kw = self._next()
        selector = self._paren_condition()
        open_ = self._expect("{")
        cases: list[ast.Case] = []
        while not self._braces_end(open_):
            t = self.toks[self.pos]
            start, depth = self.pos, self.depth
            try:
                if t.kind is _IDENT and t.text in ("case", "default"):
                    labels: list[ast.Expr | None] = []
                    while self._at("case") or self._at("default"):
                        if self._next().text == "case":
                            labels.append(self._cond())
                        else:
                            labels.append(None)
                        self._expect(":")
                    cases.append(ast.Case(labels, [], _cover(t, self._prev())))
                else:
                    stmt = self._statement()
                    if not cases:  # a statement before any label: reported (once it parsed), then kept
                        end, self.pos = self.pos, start
                        self._unexpected()
                        self.pos = end
                        cases.append(ast.Case([], [], t))
                    case = cases[-1]
                    case.body.append(stmt)
                    case.span = _cover(case.span, stmt.span)
            except _Abort:
                self.depth = depth
                self._recover(start, top_level=False)
        return ast.Switch(_cover(kw, self._prev()), selector, cases, attrs)

    # ------------------------------------------------------------------ expressions
    def _expr(self) -> ast.Expr:
        first = self._assign()
        if self.toks[self.pos].text != ",":
            return first
        exprs = [first]
        while self._accept(","):
            exprs.append(self._assign())
        return ast.Comma(_cover(first.span, exprs[-1].span), exprs)

    def _assign(self) -> ast.Expr:
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise self._too_deep()
        toks = self.toks
        target = self._primary() if toks[self.pos].kind is not _PUNCT else self._unary()  # as in _binary_rest
        t = toks[self.pos]
        if t.text in _BINARY_PRECEDENCE:  # (no call where none follows: `x = 1`, `f(a, b)`)
            target = self._binary_rest(target, 1)
            t = toks[self.pos]
        if t.text == "?":  # `_cond`, with one call less on the usual path
            target = self._cond_rest(target)
            t = toks[self.pos]
        if t.kind is _PUNCT and t.text in _ASSIGN_OPS:
            self.pos += 1
            value = self._assign()  # right-associative
            target = ast.Assign(_cover(target.span, value.span), t.text, target, value)
        self.depth -= 1
        return target

    def _cond(self) -> ast.Expr:
        cond = self._binary(1)
        return self._cond_rest(cond) if self.toks[self.pos].text == "?" else cond

    def _cond_rest(self, cond: ast.Expr) -> ast.Expr:
        """`? a : b` after the condition `cond`."""
        self.pos += 1
        if_true = self._assign()
        self._expect(":")
        if_false = self._assign()
        return ast.Conditional(_cover(cond.span, if_false.span), cond, if_true, if_false)

    def _binary(self, min_prec: int) -> ast.Expr:
        """Every binary operator of precedence >= `min_prec`, left-associative."""
        return self._binary_rest(self._unary(), min_prec)

    def _binary_rest(self, left: ast.Expr, min_prec: int) -> ast.Expr:
        """Precedence climbing from the operand `left`: a loop over operators of one level, and a
        call only where the next operator binds tighter (at most one per precedence level, so the
        recursion is bounded however long the expression), so `a + b + ... + z` costs no call
        per operator and builds no operator stack."""
        toks = self.toks
        t = toks[self.pos]
        prec = _BINARY_PRECEDENCE.get(t.text)  # texts cannot collide across token kinds
        while prec is not None and prec >= min_prec:
            self.pos += 1
            # `_unary`'s test, made here: the usual operand has no prefix, and costs one call less
            right = self._primary() if toks[self.pos].kind is not _PUNCT else self._unary()
            n = toks[self.pos]
            next_prec = _BINARY_PRECEDENCE.get(n.text)
            if next_prec is not None and next_prec > prec:
                right = self._binary_rest(right, prec + 1)
                n = toks[self.pos]
                next_prec = _BINARY_PRECEDENCE.get(n.text)
            left = ast.Binary(_cover(left.span, right.span), t.text, left, right)
            t, prec = n, next_prec
        return left

    def _unary(self) -> ast.Expr:
        # Prefix operators and casts are gathered in a loop (not by recursion) so that `- - - x`
        # or a chain of casts costs no stack.
        toks = self.toks
        if toks[self.pos].kind is not _PUNCT:  # no prefix: the usual operand
            return self._primary()
        prefixes: list[tuple[Token, ast.TypeName | None, list[ast.Expr | None]]] = []
        while True:
            t = toks[self.pos]
            if t.kind is not _PUNCT:
                break
            if len(prefixes) + self.depth > MAX_NESTING:  # the checker recurses through each one
                raise self._too_deep()
            if t.text in _PREFIX_OPS:
                self.pos += 1
                prefixes.append((t, None, []))
            elif t.text == "(" and self._at_cast():
                self.pos += 1
                type_ = self._type()
                dims = self._array_dims()
                self._expect(")")
                prefixes.append((t, type_, dims))
            else:
                break
        expr = self._primary()
        for t, type_, dims in reversed(prefixes):
            span = _cover(t, expr.span)
            if type_ is None:
                expr = ast.Unary(span, t.text, expr)
            else:
                expr = ast.Cast(span, type_, [d for d in dims if d is not None], expr)
        return expr

    def _at_cast(self) -> bool:
        """At `(`: a type name follows, and after the type comes `)` or `[` (not a constructor's `(`)."""
        t = self._peek(1)
        if t.kind is not _IDENT or t.text not in self.types or t.text in _SOFT_TYPES:
            return False
        return self.toks[self._after_type(self.pos + 1)].text in (")", "[")

    def _after_type(self, i: int) -> int:
        """Index of the token after the type name at `i`, template arguments included (a scan,
        not a parse: only to decide between a type and an expression)."""
        toks = self.toks
        last = len(toks) - 1
        i += 1
        if i < last and toks[i].text == "<" and toks[i - 1].text in _TEMPLATED:
            while i < last and toks[i].text != ">":
                i += 1
            i += 1
        return min(i, last)

    def _postfix_ops(self, expr: ast.Expr) -> ast.Expr:
        """`expr` with the member accesses, indexes, calls and `++`/`--` that follow it."""
        toks = self.toks
        while True:
            t = toks[self.pos]
            if t.kind is not _PUNCT or t.text not in _POSTFIX_OPS:
                return expr
            x = t.text
            if x == ".":
                self.pos += 1
                name = self._register_word()  # any word: swizzles, fields
                member = toks[self.pos - 1]
                if toks[self.pos].text == "(":  # `tex.Sample(s, uv)`
                    args = self._call_args()
                    expr = ast.MethodCall(_cover(expr.span, self.toks[self.pos - 1]), expr, name, member, args)
                    continue
                expr = ast.Member(_cover(expr.span, member), expr, name, member)
            elif x == "[":
                self.pos += 1
                index = self._expr()
                close = self._expect("]")
                expr = ast.Index(_cover(expr.span, close), expr, index)
            elif x in ("++", "--"):
                self.pos += 1
                expr = ast.Unary(_cover(expr.span, t), x, expr, postfix=True)
            else:
                return expr

    def _primary(self) -> ast.Expr:
        """An operand (a literal, a name, a call, a constructor, a parenthesised expression) with
        the postfix operators after it."""
        toks = self.toks
        t = toks[self.pos]
        kind = t.kind
        expr: ast.Expr
        if kind is _INT:  # (the lexer gives an INT token its int value, a FLOAT its float)
            self.pos += 1
            expr = ast.IntLiteral(t, t.value, t.suffix)  # type: ignore[arg-type]
        elif kind is _FLOAT:
            self.pos += 1
            expr = ast.FloatLiteral(t, t.value, t.suffix)  # type: ignore[arg-type]
        elif kind is _IDENT:
            x = t.text
            if x in self.types and x != "sampler_state" and x not in _SOFT_TYPES:
                type_ = self._type()
                args = self._call_args()
                expr = ast.Construct(_cover(t, self.toks[self.pos - 1]), type_, args)
            elif x in _RESERVED:  # ("true" and "false" are reserved: one test for the usual name)
                if x != "true" and x != "false":
                    raise self._unexpected()
                self.pos += 1
                expr = ast.BoolLiteral(t, x == "true")
            else:
                self.pos += 1
                if toks[self.pos].text == "(":
                    args = self._call_args()
                    expr = ast.Call(_cover(t, self.toks[self.pos - 1]), x, t, args)
                else:
                    expr = ast.Name(t, x)
        elif kind is _PUNCT and t.text == "(":
            self.pos += 1
            expr = self._expr()
            close = self._expect(")")
            expr.span = _cover(t, close)  # so that enclosing spans cover the parentheses
        else:
            raise self._unexpected()
        # Only punctuators have these texts: no kind test needed.
        return self._postfix_ops(expr) if toks[self.pos].text in _POSTFIX_OPS else expr

    def _call_args(self) -> list[ast.Expr]:
        self._expect("(")
        args: list[ast.Expr] = []
        if not self._at(")"):
            args.append(self._assign())
            while self._accept(","):
                args.append(self._assign())
        self._expect(")")
        return args


def _cover(a: Span, b: Span) -> Span:
    """The span from `a` to `b`. Tokens out of one macro expansion stay in the macro body; mixing
    expanded and written tokens covers the macro's use site instead, never the text in between."""
    expanded_from = a.expanded_from
    if expanded_from is b.expanded_from:  # written text, or one macro expansion's tokens
        if a.file is b.file and a.start <= b.start and a.end <= b.end:  # the usual case, made cheap
            return Span(a.file, a.start, b.end, expanded_from)
        if expanded_from is None:
            return a.to(b)
    site_a, site_b = _use_site(a), _use_site(b)
    if site_a == site_b:
        return a.to(b)
    return site_a.to(site_b)


def _use_site(s: Span) -> Span:
    while s.expanded_from is not None:
        s = s.expanded_from
    return s


def _join(tokens: list[Token]) -> str:
    """Token texts as written, one space where the source had whitespace."""
    return "".join((" " + t.text) if t.space_before and i else t.text for i, t in enumerate(tokens))
