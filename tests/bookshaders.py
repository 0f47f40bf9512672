"""The complete pixel shaders printed in the book, read out of its text at test time.

The book (HLSL and Pixel Shaders for XAML Developers) is the domain specification; its text lives
beside the repository in ``../shared/reference/`` and none of its code is copied into the
project: tests call `book_shaders()` and get the listings straight from the book.

How listings appear in the text: a caption line ``Example 8-21. The complete ...`` (sometimes in
``*...*``, sometimes followed by a ``[C#]`` label) and then one or more ``` fenced blocks. Page
breaks split a listing into several blocks with only blank lines or a figure caption
(``Figure 8-6. ...``) between them; those blocks are joined back. A listing is a *complete shader*
when it defines an entry function that returns float4 with the COLOR semantic and has a body.
Chapter 3's listings are pseudocode and chapters 2-8 show many fragments (a function body alone,
declarations alone); those are not complete and are left out.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

BOOK_NAME = "hlsl-and-pixel-shaders-for-xaml-developers.txt"
REPO_ROOT = Path(__file__).resolve().parent.parent

# Complete shaders the book prints with mistakes, on purpose or from its typesetting. A compiler
# must reject (or warn about) these exactly as fxc would; every other complete shader compiles.
BOOK_ERRORS: dict[str, str] = {
    "ch4_example_4_23": "page break: a stray '}' ends main before its 'else' branch (syntax error)",
    "ch6_example_6_9": "uses samplers inputA/inputB declared in Example 6-8, not in this listing",
    "ch7_example_7_1": "a skeleton: main has no return statement",
    "ch7_example_7_3": "calls GetBlackColor, which only Example 7-5 declares (undeclared identifier)",
    "ch8_example_8_12": "a line break was lost: 'float grey = ...' sits inside a comment, so 'grey' is undeclared",
    "ch8_example_8_13": "a comment line lost its '//' ('pre-multiply alpha channel'): syntax error",
    "ch8_example_8_18": "a /// <summary> tag goes on over a line without '///': syntax error",
    "ch8_example_8_21": "returns 'conv0' where the variable is 'convo' (undeclared identifier)",
}

# Shaders that compile but where fxc warns X3206 (implicit truncation of vector type).
BOOK_WARNINGS: dict[str, str] = {
    "ch8_example_8_21": "float4 results stored into float3x3 elements (currentPixels._11 = ...)",
    "ch8_example_8_28": "float3 initialised from tex2D's float4",
}

# Shazzam tag mistakes (the HLSL is unaffected: `///` lines are comments to the compiler).
BOOK_TAG_MISTAKES: dict[str, str] = {
    "ch8_example_8_21": "'<minValue>0,0/minValue>' and '<minValue>0/minValue>': the closing tags lack '<'",
    "ch8_example_8_23": "float Offset gets float2 values ('0,0', '1,1', '0.9,0.6')",
    "ch8_example_8_24": "'<minValue>0/<minValue>': a second opening tag instead of a closing one",
    "ch8_example_8_28": "'<minValue>0/<minValue>' twice: a second opening tag instead of a closing one",
    "ch8_example_8_29": "'<maxLength>' is no Shazzam tag (meant <maxValue>)",
}


@dataclass(frozen=True)
class BookShader:
    name: str  # "ch8_example_8_21", from the listing's caption
    chapter: int
    line: int  # 1-based line of the listing's first source line in the book text
    source: str


def book_path(repo_root: str | Path = REPO_ROOT) -> Path:
    return Path(repo_root).parent / "shared" / "reference" / BOOK_NAME


def book_shaders(repo_root: str | Path = REPO_ROOT) -> list[BookShader]:
    """The book's complete shaders, or pytest.skip when the book is not beside the repository.

    The skip works both inside a test and at collection time (a parametrised module skips whole).
    """
    path = book_path(repo_root)
    if not path.is_file():
        import pytest

        pytest.skip(f"the book is not at {path}", allow_module_level=True)
    return extract_shaders(path.read_text(encoding="utf-8"))


def extract_shaders(book_text: str) -> list[BookShader]:
    """Every complete shader listing in the book's text, in book order."""
    return [s for s in extract_listings(book_text) if is_complete_shader(s.source)]


def extract_listings(book_text: str) -> list[BookShader]:
    """Every captioned code listing (page-break pieces joined), complete or not."""
    lines = book_text.split("\n")
    blocks = _fenced_blocks(lines)
    listings: list[BookShader] = []
    b = 0
    while b < len(blocks):
        start, end = blocks[b]
        caption = _caption_before(lines, start)
        b += 1
        if caption is None:
            continue
        chapter, number = caption
        parts = [lines[start + 1 : end]]
        # Continuation pieces: the next block follows with only blanks or figure captions between.
        while b < len(blocks) and _only_filler(lines[blocks[b - 1][1] + 1 : blocks[b][0]]):
            nstart, nend = blocks[b]
            parts.append(lines[nstart + 1 : nend])
            b += 1
        source = "\n".join(line.rstrip() for part in parts for line in part).strip("\n") + "\n"
        name = f"ch{chapter}_example_{chapter}_{number}"
        listings.append(BookShader(name, chapter, start + 2, source))
    return listings


def is_complete_shader(source: str) -> bool:
    """Does the listing define `float4 name(...) : COLOR` with a body?"""
    at = 0
    while True:
        at = source.find("float4", at)
        if at < 0:
            return False
        at += len("float4")
        rest = source[at:]
        name_end = len(rest) - len(rest.lstrip())
        if name_end == 0:
            continue  # `float4x4`, `float4(`...
        head = rest[name_end:]
        paren = head.find("(")
        close = head.find(")")
        if paren <= 0 or close < paren or not head[:paren].strip().isidentifier():
            continue
        after = head[close + 1 :].lstrip()
        if not after.startswith(":"):
            continue
        semantic = after[1:].lstrip()
        if semantic.upper().startswith("COLOR") and semantic[5:].lstrip("0123456789").lstrip().startswith("{"):
            return True


def _fenced_blocks(lines: list[str]) -> list[tuple[int, int]]:
    """(opening fence index, closing fence index) of every ``` block."""
    blocks = []
    i = 0
    while i < len(lines):
        if lines[i].strip().startswith("```"):
            j = i + 1
            while j < len(lines) and not lines[j].strip().startswith("```"):
                j += 1
            blocks.append((i, j))
            i = j + 1
        else:
            i += 1
    return blocks


def _caption_before(lines: list[str], fence: int) -> tuple[int, int] | None:
    """(chapter, number) of an `Example C-N.` caption just above the fence (blanks, labels between)."""
    k = fence - 1
    while k >= 0 and (not lines[k].strip() or _is_label(lines[k])):
        k -= 1
    if k < 0:
        return None
    text = lines[k].strip().strip("*").strip()
    if not text.startswith("Example "):
        return None
    ref = text[len("Example ") :].split(".", 1)[0]
    chapter, _, number = ref.partition("-")
    if not (chapter.isdigit() and number.isdigit()):
        return None
    return int(chapter), int(number)


def _is_label(line: str) -> bool:
    s = line.strip()
    return s.startswith("[") and s.endswith("]") and " " not in s  # `[C#]`


def _only_filler(between: list[str]) -> bool:
    """Only blank lines and figure captions: what a page break leaves between two pieces."""
    for line in between:
        s = line.strip()
        if s and not (s.startswith("Figure ") and s[7:8].isdigit()):
            return False
    return True
