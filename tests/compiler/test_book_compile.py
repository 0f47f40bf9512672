"""Every complete shader the book prints goes through the whole front end.

The correct ones compile; those the book prints with a mistake (tests/bookshaders.BOOK_ERRORS)
fail with the error fxc gives, at the line and column of the mistake in the listing.
"""


from bookshaders import BOOK_ERRORS, book_shaders
from shazzam.compiler.driver import compile_hlsl

# name -> (line, column, code, message) of the first error
EXPECTED_ERRORS = {
    "ch4_example_4_23": (13, 5, "X3000", "syntax error: unexpected token 'else'"),
    "ch6_example_6_9": (5, 27, "X3004", "undeclared identifier 'inputA'"),
    "ch7_example_7_1": (3, 8, "X3507", "'main': Not all control paths return a value"),
    "ch7_example_7_3": (8, 12, "X3004", "undeclared identifier 'GetBlackColor'"),
    "ch8_example_8_12": (32, 17, "X3004", "undeclared identifier 'grey'"),
    "ch8_example_8_13": (9, 18, "X3000", "syntax error: unexpected token 'alpha'"),
    "ch8_example_8_18": (6, 1, "X3000", "syntax error: unexpected token '('"),
    "ch8_example_8_21": (52, 24, "X3004", "undeclared identifier 'conv0'"),
}

# Listings that compile but, like fxc, warn: name -> (line, column) of each X3206
EXPECTED_WARNINGS = {
    "ch8_example_8_28": [(18, 26)],  # float3 = tex2D(...): a float4 implicitly truncated
}


def test_every_deliberately_wrong_listing_has_an_expected_error():
    assert set(EXPECTED_ERRORS) == set(BOOK_ERRORS)


def test_correct_book_shaders_compile():
    problems = []
    compiled = 0
    for shader in book_shaders():
        if shader.name in BOOK_ERRORS:
            continue
        c = compile_hlsl(shader.source, f"{shader.name}.fx")
        if not c.ok:
            problems.append("\n".join(d.format() for d in c.diagnostics))
            continue
        compiled += 1
        warnings = [(d.span.line, d.span.column) for d in c.warnings if d.code == "X3206"]
        if warnings != EXPECTED_WARNINGS.get(shader.name, []):
            problems.append(f"{shader.name}: unexpected truncation warnings at {warnings}")
    assert problems == []
    assert compiled >= 20


def test_wrong_book_shaders_fail_where_the_mistake_is():
    shaders = {s.name: s for s in book_shaders()}
    seen = {}
    for name in EXPECTED_ERRORS:
        c = compile_hlsl(shaders[name].source, f"{name}.fx")
        first = c.errors[0] if c.errors else None
        seen[name] = first and (first.span.line, first.span.column, first.code, first.message)
    assert seen == EXPECTED_ERRORS
