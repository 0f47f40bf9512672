"""Shazzam tags: the XML-like `///` comments that describe an effect and its parameters.

    /// <class>Swirl</class>                      class level: <class> <namespace> <description> <target>
    /// <profile>ps_3_0</profile>                 <profile> <entry>
    /// <summary>How far it swirls</summary>      parameter level, in the `///` block right above
    /// <minValue>0</minValue>                    a global declaration: <summary> <minValue>
    /// <maxValue>10</maxValue>                   <maxValue> <defaultValue> <type>,
    float Amount : register(c0);                  and ours: <property> (the property's name)

As in Shazzam, blank lines and `//` comment lines may stand between a block and its declaration,
and class-level tags may be anywhere in the file's `///` lines. A tag may run over several `///`
lines. Tag text is data: XML's five entities and character references are decoded, nothing else
is interpreted. Malformed tags get a warning at the tag and are ignored; this module never fails.
Checking a value against the parameter's type is compiler.effect's job (it knows the type).
`<profile>` and `<entry>` (the entry point, fxc's /E) are read here (`declared_profile`,
`declared_entry`) because the driver needs them before type checking: each overrides a default
(the editor's setting, `--profile` / `--entry`).
"""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass, field

from .diagnostics import Diagnostic, Diagnostics
from .source import SourceFile, Span

CLASS_TAGS = ("class", "namespace", "description", "target", "profile", "entry")
PARAMETER_TAGS = ("summary", "minValue", "maxValue", "defaultValue", "type", "property")
KNOWN_TAGS = CLASS_TAGS + PARAMETER_TAGS
_KNOWN = frozenset(KNOWN_TAGS)
_CLASS = frozenset(CLASS_TAGS)

W_UNKNOWN_TAG = "SZ3001"
W_UNCLOSED_TAG = "SZ3002"
W_STRAY_CLOSING_TAG = "SZ3003"
W_DUPLICATE_TAG = "SZ3004"
W_BAD_PROFILE = "SZ3005"
W_BAD_ENTRY = "SZ3006"

PROFILES = ("ps_2_0", "ps_3_0")  # the values <profile> takes

_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
# `///` and the rest of its line. Starting with the literal lets the engine skip from one `///` to
# the next in C; a line-anchored pattern is tried at every character (`_doc_blocks` checks that
# only blanks come before it on its line).
_DOC_MARK = re.compile(r"///(.*)")
# A `///` line's text that is one complete tag of plain text (no markup, no entity) and blanks:
# most lines of most blocks (`/// <summary>How far it swirls</summary>`).
_SIMPLE_LINE = re.compile(r"[ \t]*<([A-Za-z_][\w.\-]*)>([^<&\n]*)</\1>[ \t]*\Z")
_OPEN = re.compile(r"<([A-Za-z_][\w.\-]*)\s*(/?)>")
_CLOSE = re.compile(r"</\s*([A-Za-z_][\w.\-]*)\s*>")
_ENTITY = re.compile(r"&(lt|gt|amp|quot|apos|#[0-9]{1,8}|#x[0-9A-Fa-f]{1,8});")  # longer numbers stay as written
_ENTITIES = {"lt": "<", "gt": ">", "amp": "&", "quot": '"', "apos": "'"}


# Not frozen (nothing mutates one): a frozen dataclass's __init__ costs three times as much, and
# a sample's every compile reads a dozen tags. Hashable all the same.
@dataclass(slots=True, unsafe_hash=True)
class Tag:
    name: str
    value: str  # decoded, white space collapsed to single spaces
    span: Span  # from the opening `<` to the end of the closing tag


@dataclass(frozen=True)
class TagSet:
    """The tags of one block (or the class-level tags of a file), first of each name only."""

    tags: tuple[Tag, ...] = ()
    # name -> the first tag of that name: compiler.effect asks for every tag name of every parameter
    _by_name: dict[str, Tag] = field(init=False, repr=False, compare=False, hash=False)

    def __post_init__(self) -> None:
        by_name: dict[str, Tag] = {}
        for t in self.tags:
            by_name.setdefault(t.name, t)
        object.__setattr__(self, "_by_name", by_name)

    def get(self, name: str) -> Tag | None:
        return self._by_name.get(name)

    def value(self, name: str) -> str | None:
        tag = self.get(name)
        return tag.value if tag else None


@dataclass(frozen=True)
class FileTags:
    """Every `///` block of one file, parsed once (so each malformed tag is reported once)."""

    source: SourceFile
    class_tags: TagSet
    blocks: dict[int, TagSet] = field(default_factory=dict)  # last line of the block -> its parameter tags

    def for_declaration(self, line: int) -> TagSet:
        """The parameter tags of the `///` block directly above a declaration starting on `line`."""
        above = line - 1
        while above >= 1 and _is_skippable(self.source.line_text(above)):
            above -= 1
        return self.blocks.get(above, TagSet())


def read_tags(source: SourceFile, diags: Diagnostics) -> FileTags:
    """Parse every `///` block of `source`; warnings for malformed tags go to `diags`."""
    class_tags: list[Tag] = []
    blocks: dict[int, TagSet] = {}
    first_class: dict[str, Tag] = {}  # name -> the class-level tag of that name that counts
    for last, lines in _doc_blocks(source):
        params: list[Tag] = []
        first_param: dict[str, Tag] = {}
        block = _simple_block(source, lines)
        for tag in _parse_block(source, lines, diags) if block is None else block:
            target, first = (class_tags, first_class) if tag.name in _CLASS else (params, first_param)
            earlier = first.get(tag.name)
            if earlier is not None:
                hint = "; a parameter's text goes in <summary>" if tag.name == "description" else ""
                where = f"the one on line {earlier.span.line} counts"
                diags.warning(W_DUPLICATE_TAG, f"a second <{tag.name}> tag is ignored ({where}{hint})", tag.span)
            else:
                target.append(tag)
                first[tag.name] = tag
        blocks[last] = TagSet(tuple(params))
    return FileTags(source, TagSet(tuple(class_tags)), blocks)


def _doc_blocks(source: SourceFile) -> list[tuple[int, list[tuple[int, str]]]]:
    """The runs of consecutive `///` lines: (last line, [(file offset of a line's text after
    `///`, that text), ...]). One regular-expression scan of the file, not a test per line."""
    runs: list[list[tuple[int, int, str]]] = []  # (line, offset, text) of each line of a run
    text = source.text
    for m in _DOC_MARK.finditer(text):
        at = m.start()
        if text[text.rfind("\n", 0, at) + 1 : at].strip(" \t"):
            continue  # code or a `//` before it on its line: no `///` line
        line = source.line_col(at)[0]
        if not runs or runs[-1][-1][0] != line - 1:
            runs.append([])
        runs[-1].append((line, m.start(1), m.group(1)))
    return [(run[-1][0], [(offset, text) for _, offset, text in run]) for run in runs]


@dataclass(frozen=True)
class EarlyTags:
    """A file's tags read before type checking (for `<profile>` and `<entry>`), with the warnings
    about their syntax: compiler.effect reports those when it needs the same tags, and reuses
    this reading instead of parsing every `///` block again (compiler.driver keeps it)."""

    tags: FileTags
    warnings: tuple[Diagnostic, ...]


def early_tags(source: SourceFile) -> EarlyTags | None:
    """The file's tags where a `<profile>` or `<entry>` tag may be among them; None for the
    other files (most: no read of the tags on every keystroke pause before type checking)."""
    if "<profile" not in source.text and "<entry" not in source.text:
        return None
    warnings = Diagnostics()
    return EarlyTags(read_tags(source, warnings), tuple(warnings))


def declared_profile(source: SourceFile, default: str, diags: Diagnostics, early: EarlyTags | None = None) -> str:
    """The shader model the file's `<profile>` tag names, else `default` (the editor's setting,
    `--profile`). A value that is no profile warns at the tag and falls back to `default`.
    `early`: `early_tags(source)` where the caller has it (else the tags are read here).

    Only that warning goes to `diags`: the tags' own syntax is reported once, by compiler.effect.
    """
    tag = _class_tag(source, "profile", early)
    if tag is None:
        return default
    if tag.value in PROFILES:
        return tag.value
    near = next((p for p in PROFILES if p == tag.value.lower().replace(".", "_")), None)
    hint = f"did you mean {near}?" if near else f"it takes {' or '.join(PROFILES)}"
    diags.warning(W_BAD_PROFILE, f"<profile> '{tag.value}' is no shader model ({hint}); compiling for {default}, the default", tag.span)
    return default


def declared_entry(source: SourceFile, default: str, diags: Diagnostics, early: EarlyTags | None = None) -> str:
    """The entry point the file's `<entry>` tag names (`/// <entry>PS</entry>`, as `fxc /E PS`),
    else `default`. A value that is no identifier warns at the tag and falls back to `default`.
    `early`: as for declared_profile."""
    tag = _class_tag(source, "entry", early)
    if tag is None:
        return default
    if _IDENTIFIER.fullmatch(tag.value):
        return tag.value
    diags.warning(W_BAD_ENTRY, f"<entry> '{tag.value}' is no function name; compiling '{default}', the default", tag.span)
    return default


def _class_tag(source: SourceFile, name: str, early: EarlyTags | None) -> Tag | None:
    """One class-level tag, read before type checking (its syntax warnings are compiler.effect's)."""
    if f"<{name}" not in source.text:  # most files: no second read of the tags on every keystroke pause
        return None
    if early is not None:
        return early.tags.class_tags.get(name)
    return read_tags(source, Diagnostics()).class_tags.get(name)


def decode_entities(text: str) -> str:
    """XML's entities and character references; anything else (`&nbsp;`, bad numbers) stays as written."""

    def one(m: re.Match[str]) -> str:
        ref = m.group(1)
        if ref in _ENTITIES:
            return _ENTITIES[ref]
        code = int(ref[2:], 16) if ref.startswith("#x") else int(ref[1:])
        if code == 0 or code > 0x10FFFF or 0xD800 <= code <= 0xDFFF:
            return m.group(0)
        return chr(code)

    return _ENTITY.sub(one, text) if "&" in text else text  # most tag text has no entity


def _is_skippable(text: str) -> bool:
    s = text.strip()
    return not s or (s.startswith("//") and not s.startswith("///"))


def _simple_block(source: SourceFile, lines: list[tuple[int, str]]) -> list[Tag] | None:
    """The tags of a block whose every line is one complete known tag of plain text or holds no
    tag at all (most blocks), read line by line by one match each; None for any other block,
    which `_parse_block` reads as a whole. A tag of such a line is the one `_parse_block` would
    find there: no tag begun on another line runs into it, and nothing follows it on its line."""
    tags: list[Tag] = []
    for origin, body in lines:
        if "<" not in body:
            continue
        m = _SIMPLE_LINE.match(body)
        if m is None or m.group(1) not in _KNOWN:
            return None
        name, value = m.groups()
        end = origin + m.end(2) + len(name) + 3  # past `</name>`
        tags.append(Tag(name, _tidy(value), Span(source, origin + m.start(1) - 1, end)))
    return tags


def _parse_block(source: SourceFile, lines: list[tuple[int, str]], diags: Diagnostics) -> list[Tag]:
    # The block's text without the `///` prefixes, a line break after each line; a position in
    # it maps back to the file through the line it falls in (`starts`: where each line begins
    # in `text`, `origins`: where that line's text begins in the file). Most blocks are one line,
    # whose positions are its origin plus the offset: no search.
    text = "".join(body + "\n" for _, body in lines)
    if len(lines) == 1:
        base = lines[0][0]
        starts = origins = None
    else:
        base = 0
        starts, origins = [], []
        at = 0
        for origin, body in lines:
            starts.append(at)
            origins.append(origin)
            at += len(body) + 1

    def span(a: int, b: int) -> Span:
        if starts is None:
            return Span(source, base + a, base + b)
        return Span(source, _offset(starts, origins, a), _offset(starts, origins, b - 1) + 1 if b > a
                    else _offset(starts, origins, a))

    tags: list[Tag] = []
    append = tags.append
    pos = 0
    find = text.find
    while (lt := find("<", pos)) >= 0:
        if text.startswith("</", lt):  # most are opening tags
            close = _CLOSE.match(text, lt)
            if close:
                diags.warning(W_STRAY_CLOSING_TAG, f"closing tag </{close.group(1)}> without an opening tag", span(lt, close.end()))
                pos = close.end()
                continue
        opening = _OPEN.match(text, lt)
        if not opening:  # a plain '<' in a comment, e.g. `/// a < b`
            pos = lt + 1
            continue
        name, slash = opening.groups()
        value_start = opening.end()
        end = -1 if slash else find(f"</{name}>", value_start)
        after = value_start if slash or end < 0 else end + len(name) + 3
        if end >= 0 and name in _KNOWN:  # the usual tag, `<summary>text</summary>`, first
            append(Tag(name, _tidy(decode_entities(text[value_start:end])), span(lt, after)))
        elif name not in _KNOWN:
            hint = next((k for k in KNOWN_TAGS if k.lower() == name.lower()), None)
            known = f"did you mean <{hint}>?" if hint else f"Shazzam knows <{'>, <'.join(KNOWN_TAGS)}>"
            diags.warning(W_UNKNOWN_TAG, f"unknown tag <{name}> ignored ({known})", span(lt, value_start))
        elif slash:  # `<summary/>`: an empty value
            append(Tag(name, "", span(lt, after)))
        else:
            rest = text[value_start : find("\n", value_start)]
            typo = next((t for t in (f"/<{name}>", f"/{name}>", f"<{name}/>") if t in rest), None)
            hint = f" (is '{typo}' meant to be '</{name}>'?)" if typo else ""
            diags.warning(W_UNCLOSED_TAG, f"tag <{name}> is not closed: expected </{name}>{hint}", span(lt, value_start))
        if end < 0 and not slash:
            after = find("\n", value_start) + 1  # the rest of the line belongs to the broken tag
        pos = after
    return tags


def _offset(starts: list[int], origins: list[int], a: int) -> int:
    """The file offset of position `a` of a block's text (`_parse_block`)."""
    k = bisect.bisect_right(starts, a) - 1
    return origins[k] + a - starts[k]


def _tidy(value: str) -> str:
    """Collapse white space (line breaks included): a multi-line tag's `///` layout is not its text."""
    return " ".join(value.split())
