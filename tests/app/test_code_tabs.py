"""The code tabs: completion with signature tips, find/replace, generated-code views, markers."""

from __future__ import annotations

import threading
import time

from PySide6.QtCore import Qt
from PySide6.QtGui import QGuiApplication, QTextCursor
from shazzam.app.code_tabs import CodeTabs, markers_for
from shazzam.app.compile_controller import CompileController
from shazzam.app.completion import CompletionWords, word_before
from shazzam.compiler.pipeline import BuildOptions, build_effect
from shell_helpers import SHADER


def _tabs(qtbot, text: str = "") -> CodeTabs:
    tabs = CodeTabs()
    qtbot.addWidget(tabs)
    tabs.show()
    tabs.editor.setPlainText(text)
    tabs.editor.moveCursor(QTextCursor.MoveOperation.End)
    tabs.editor.setFocus()
    return tabs


def test_completion_words_include_intrinsics_types_and_the_files_own_names() -> None:
    words = CompletionWords()
    listed = words.words(SHADER)
    assert {"tex2D", "float4", "sampler2D", "return", "Gain", "TEXCOORD"} <= set(listed)
    assert "float4 tex2D(sampler2D x, float2 y)" in words.signature("tex2D")
    assert words.signature("float3") == "float3: built-in type"
    assert word_before("    return te") == "te" and word_before("x = 1.5") == ""


def test_typing_a_prefix_pops_up_completions_with_the_signature_tip(qtbot) -> None:
    tabs = _tabs(qtbot, SHADER + "\nfloat4 f(float2 uv) { return ")
    qtbot.keyClicks(tabs.editor, "tex2")
    completion = tabs.editor.completion
    assert completion.popup_visible()
    assert completion.completer.currentCompletion() == "tex2D"
    assert completion.tip_text.startswith("float4 tex2D(sampler2D x, float2 y)")
    qtbot.keyClick(completion.completer.popup(), Qt.Key.Key_Return)
    assert tabs.editor.toPlainText().endswith("return tex2D")


def test_completion_offers_the_files_own_identifiers(qtbot) -> None:
    tabs = _tabs(qtbot, SHADER + "\n")
    qtbot.keyClicks(tabs.editor, "Ga")
    completion = tabs.editor.completion
    assert completion.popup_visible() and completion.completer.currentCompletion() == "Gain"
    qtbot.keyClick(tabs.editor, Qt.Key.Key_Tab)
    assert tabs.editor.toPlainText().endswith("\nGain")
    assert not completion.popup_visible()


def test_an_opening_parenthesis_shows_the_call_signature(qtbot) -> None:
    tabs = _tabs(qtbot, "float4 main(float2 uv : TEXCOORD) : COLOR { return lerp")
    qtbot.keyClicks(tabs.editor, "(")
    assert tabs.editor.completion.tip_text == "T lerp(T x, T y, T z)"


def test_find_wraps_around_and_replace_all_is_one_undo_step(qtbot) -> None:
    tabs = _tabs(qtbot, "a uv b uv c UV")
    bar = tabs.find_bar
    bar.show_find()
    assert bar.isVisible() and not bar.replace_edit.isVisible()
    bar.find_edit.setText("uv")
    assert bar.find_next() and tabs.editor.textCursor().selectionStart() == 2  # wrapped from the end
    bar.case.setChecked(True)
    bar.show_replace()
    bar.replace_edit.setText("xy")
    assert bar.replace_all() == 2
    assert tabs.editor.toPlainText() == "a xy b xy c UV"
    tabs.editor.undo()
    assert tabs.editor.toPlainText() == "a uv b uv c UV"
    bar.find_edit.setText("nothing")
    assert not bar.find_next() and "not found" in bar.message.text()
    qtbot.keyClick(bar.find_edit, Qt.Key.Key_Escape)
    assert not bar.isVisible()


def test_replace_one_replaces_the_current_match_and_moves_on(qtbot) -> None:
    tabs = _tabs(qtbot, "one two one")
    tabs.editor.moveCursor(QTextCursor.MoveOperation.Start)
    bar = tabs.find_bar
    bar.show_replace()
    bar.find_edit.setText("one")
    bar.replace_edit.setText("1")
    assert bar.replace_one()
    assert tabs.editor.toPlainText() == "1 two one"
    assert tabs.editor.textCursor().selectedText() == "one"


def test_generated_views_are_read_only_and_copy_to_the_clipboard(qtbot) -> None:
    tabs = _tabs(qtbot)
    build = build_effect(SHADER, "Gain.fx", BuildOptions())
    tabs.csharp.set_code(build.csharp)
    assert tabs.csharp.text.isReadOnly()
    tabs.csharp.copy_button.click()
    assert QGuiApplication.clipboard().text() == build.csharp
    tabs.csharp.set_code(None, "errors")
    assert tabs.csharp.code() == build.csharp and tabs.csharp.note.text() == "errors"
    assert [tabs.tabText(i) for i in range(tabs.count())] == [
        "HLSL", "Tryout (adjust settings)", "Generated C#", "Generated VB", "GLSL"]


def test_markers_come_only_from_the_edited_file(qtbot) -> None:
    build = build_effect("float4 main(float2 uv : TEXCOORD) : COLOR { return nope; }", "Mine.fx", BuildOptions())
    (marker,) = markers_for(build.diagnostics, "Mine.fx")
    assert (marker.line, marker.column, marker.severity) == (1, 52, "error")
    assert markers_for(build.diagnostics, "Other.fx") == []


def test_enter_keeps_indentation_from_settings(qtbot) -> None:
    tabs = _tabs(qtbot, "")
    tabs.editor.indent_text = "\t"
    qtbot.keyClicks(tabs.editor, "{")
    qtbot.keyClick(tabs.editor, Qt.Key.Key_Return)
    assert tabs.editor.toPlainText() == "{\n\t"


def test_compile_results_older_than_the_latest_edit_are_dropped(qtbot) -> None:
    release = threading.Event()

    def slow_first(text: str, filename: str, options: BuildOptions):
        if "first" in text:
            release.wait(5)
        return build_effect(SHADER, filename, options)

    controller = CompileController(compile_fn=slow_first, delay_ms=10)
    delivered = []
    controller.delivered.connect(delivered.append)
    controller.compile_now("// first", "a.fx", BuildOptions())
    assert controller.state.busy
    with qtbot.waitSignal(controller.delivered, timeout=10000):
        controller.request("// second", "a.fx", BuildOptions())
        time.sleep(0.05)
        release.set()
    controller.wait()
    qtbot.wait(50)
    assert [r.text for r in delivered] == ["// second"]
    assert not controller.state.busy and controller.state.last_good.text == "// second"


def test_requests_are_debounced_into_one_compile(qtbot) -> None:
    calls = []

    def counting(text: str, filename: str, options: BuildOptions):
        calls.append(text)
        return build_effect(SHADER, filename, options)

    controller = CompileController(compile_fn=counting, delay_ms=80)
    with qtbot.waitSignal(controller.delivered, timeout=10000):
        for i in range(5):
            controller.request(f"// {i}", "a.fx", BuildOptions())
    controller.wait()
    assert calls == ["// 4"]


def _colour_at(view, block: int, column: int) -> str:
    layout = view.text.document().findBlockByNumber(block).layout()
    for r in layout.formats():
        if r.start <= column < r.start + r.length:
            return r.format.foreground().color().name()
    return ""


def test_generated_code_colours_comments_and_keywords(qtbot) -> None:
    tabs = _tabs(qtbot)
    tabs.csharp.set_code("// made by this tool from a file\npublic class Foo { }\n")
    tabs.vb.set_code("' made by this tool\nPublic Class Foo\nEnd Class\n")
    comment = _colour_at(tabs.csharp, 0, 0)
    assert comment and _colour_at(tabs.csharp, 0, 8) == comment  # 'by' inside the comment
    assert _colour_at(tabs.csharp, 1, 0) not in ("", comment)  # 'public' is a keyword
    assert _colour_at(tabs.vb, 0, 7) == _colour_at(tabs.vb, 0, 0) != ""


def test_ctrl_space_asks_for_completions_without_a_prefix(qtbot) -> None:
    tabs = _tabs(qtbot, SHADER + "\n")
    qtbot.keyClick(tabs.editor, Qt.Key.Key_Space, Qt.KeyboardModifier.ControlModifier)
    completion = tabs.editor.completion
    assert completion.popup_visible() and completion.completer.completionCount() > 100
    assert tabs.editor.toPlainText() == SHADER + "\n"


def test_a_dropped_file_is_opened_not_pasted(qtbot, tmp_path) -> None:
    from PySide6.QtCore import QMimeData, QUrl

    tabs = _tabs(qtbot, "text")
    dropped = []
    tabs.editor.file_dropped.connect(dropped.append)
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(tmp_path / "a.fx"))])
    assert tabs.editor.canInsertFromMimeData(mime)
    tabs.editor.insertFromMimeData(mime)
    assert dropped == [str(tmp_path / "a.fx")] and tabs.editor.toPlainText() == "text"
    plain = QMimeData()
    plain.setText(" more")
    tabs.editor.insertFromMimeData(plain)
    assert tabs.editor.toPlainText().endswith(" more")


def test_the_call_tip_stays_while_arguments_are_typed_and_goes_at_the_close(qtbot) -> None:
    tabs = _tabs(qtbot, SHADER + "\nfloat4 f(float2 uv) : COLOR { return lerp")
    qtbot.keyClicks(tabs.editor, "(u")
    assert tabs.editor.completion.tip_text == "T lerp(T x, T y, T z)"
    qtbot.keyClicks(tabs.editor, "v, 0, 1)")
    assert tabs.editor.completion.tip_text == ""
