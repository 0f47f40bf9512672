"""The renderer follows the ABI and WPF's semantics, and does each piece of GL work only once."""

from __future__ import annotations

import numpy as np
import pytest
from runtime_helpers import constant
from shazzam.runtime.images import premultiply

PASS_THROUGH = "shz_color = texture(shz_s0, shz_uv);"


def random_premultiplied(h: int, w: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    straight = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
    straight[0, :, 3] = 255  # an opaque row
    straight[1, :, 3] = 0  # a transparent row
    return premultiply(straight)


@pytest.mark.parametrize("size", [(7, 5), (64, 33), (301, 157)])
def test_pass_through_returns_every_8bit_input_pixel_exactly(make_effect, size):
    effect = make_effect(PASS_THROUGH, samplers=1)
    image = random_premultiplied(size[1], size[0])
    effect.set_input("input", image)
    assert np.array_equal(effect.render(size), image)


def test_float_input_pass_through_keeps_float_precision(make_effect):
    effect = make_effect(PASS_THROUGH, samplers=1)
    image = np.random.default_rng(3).random((9, 11, 4), dtype=np.float32)
    effect.set_input(0, image)
    out = effect.render((11, 9), float_output=True)
    assert out.dtype == np.float32
    np.testing.assert_allclose(out, image, atol=1e-6)


def test_uv_is_the_pixel_centre_with_the_top_row_first(make_effect):
    effect = make_effect("shz_color = vec4(shz_uv, 0.0, 1.0);")
    w, h = 8, 4
    out = effect.render((w, h), float_output=True)
    xs = (np.arange(w) + 0.5) / w
    ys = (np.arange(h) + 0.5) / h
    np.testing.assert_allclose(out[..., 0], np.broadcast_to(xs, (h, w)), atol=1e-6)
    np.testing.assert_allclose(out[..., 1], np.broadcast_to(ys[:, None], (h, w)), atol=1e-6)


def test_input_is_stretched_to_the_output_size(make_effect):
    effect = make_effect(PASS_THROUGH, samplers=1)
    image = np.zeros((2, 2, 4), np.uint8)
    image[0, 0] = image[1, 1] = (255, 255, 255, 255)  # white top-left and bottom-right
    effect.set_input("input", image, filter="nearest")
    out = effect.render((6, 4))
    assert (out[:2, :3] == 255).all() and (out[2:, 3:] == 255).all()
    assert (out[:2, 3:] == 0).all() and (out[2:, :3] == 0).all()


def test_unset_input_reads_transparent_black(make_effect):
    effect = make_effect(PASS_THROUGH, samplers=1)
    assert (effect.render((3, 3)) == 0).all()


# ---- WPF register rules, read back through a shader


def read_register(make_effect, info, value, *, kind_body="shz_color = shz_c[2];", **counts):
    effect = make_effect(kind_body, constants=(info,), constant_count=3, **counts)
    effect.set(info.name, value)
    return effect.render((1, 1), float_output=True)[0, 0]


def test_double_fills_all_four_components_of_its_register(make_effect):
    info = constant("amount", "Double", 2, (0.0,))
    np.testing.assert_allclose(read_register(make_effect, info, 0.25), [0.25] * 4)


def test_point_size_and_vector_give_x_y_1_1(make_effect):
    for dotnet in ("Point", "Size", "Vector"):
        info = constant("centre", dotnet, 2, (0.0, 0.0))
        np.testing.assert_allclose(read_register(make_effect, info, (0.25, -3.0)), [0.25, -3.0, 1.0, 1.0])


def test_point3d_gives_x_y_z_1_and_point4d_all_four(make_effect):
    info = constant("p", "Point3D", 2, (0.0, 0.0, 0.0))
    np.testing.assert_allclose(read_register(make_effect, info, (0.1, 0.2, 0.3)), [0.1, 0.2, 0.3, 1.0], atol=1e-7)
    info = constant("q", "Point4D", 2, (0.0,) * 4)
    np.testing.assert_allclose(read_register(make_effect, info, (0.1, 0.2, 0.3, 0.4)), [0.1, 0.2, 0.3, 0.4], atol=1e-7)


def test_color_is_not_premultiplied(make_effect):
    info = constant("tint", "Color", 2, (0.0,) * 4)
    value = (1.0, 102 / 255, 51 / 255, 128 / 255)
    np.testing.assert_allclose(read_register(make_effect, info, value), value, atol=1e-7)


def test_color_is_quantized_to_bytes_like_a_wpf_color(make_effect):
    info = constant("tint", "Color", 2, (0.0,) * 4)
    np.testing.assert_allclose(read_register(make_effect, info, (0.5, 0.0, 1.0, 0.3)), [128 / 255, 0, 1, 77 / 255], atol=1e-7)
    with pytest.raises(ValueError, match="'Tint' .Color. takes components in 0..1"):
        read_register(make_effect, info, (1.5, 0.0, 0.0, 1.0))


def test_int32_fills_an_int_register_and_boolean_a_bool_register(make_effect):
    count = constant("count", "Int32", 1, (0.0,), kind="i")
    flag = constant("flag", "Boolean", 3, (0.0,), kind="b")
    body = "shz_color = vec4(vec3(shz_i[1].xyz) / 8.0, float(shz_i[1].w) / 8.0 + float(shz_b[3]) * 0.5);"
    effect = make_effect(body, constants=(count, flag), int_count=2, bool_count=4, profile="ps_3_0")
    effect.set("Count", 2)
    np.testing.assert_allclose(effect.render((1, 1), float_output=True)[0, 0], [0.25, 0.25, 0.25, 0.25])
    effect.set("Flag", True)
    np.testing.assert_allclose(effect.render((1, 1), float_output=True)[0, 0], [0.25, 0.25, 0.25, 0.75])


def test_defaults_from_metadata_are_loaded_before_any_set(make_effect):
    info = constant("amount", "Double", 0, (0.75,))
    effect = make_effect("shz_color = shz_c[0];", constants=(info,), constant_count=1)
    np.testing.assert_allclose(effect.render((1, 1), float_output=True)[0, 0], [0.75] * 4)


def test_set_accepts_property_name_tuple_and_numpy(make_effect):
    info = constant("centre", "Point", 0, (0.0, 0.0))
    effect = make_effect("shz_color = shz_c[0];", constants=(info,), constant_count=1)
    effect.set("Centre", np.array([0.5, 0.25]))
    assert effect.get("centre") == (0.5, 0.25)


@pytest.mark.parametrize(
    ("dotnet", "value", "words"),
    [
        ("Point", 0.5, "2 values"),
        ("Point", (1.0, 2.0, 3.0), "2 values"),
        ("Double", "high", "1 value"),
        ("Color", (1, 1, 1), "4 values"),
        ("Int32", 1.5, "whole number"),
    ],
)
def test_wrong_value_raises_value_error_naming_the_parameter(make_effect, dotnet, value, words):
    n = {"Point": 2, "Double": 1, "Color": 4, "Int32": 1}[dotnet]
    info = constant("amount", dotnet, 0, (0.0,) * n, kind="i" if dotnet == "Int32" else "c")
    effect = make_effect("shz_color = vec4(1.0);", constants=(info,))
    with pytest.raises(ValueError, match=f"'Amount'.*{words}"):
        effect.set("amount", value)


def test_unknown_parameter_and_input_raise_value_error(make_effect):
    effect = make_effect(PASS_THROUGH, samplers=1)
    with pytest.raises(ValueError, match="unknown parameter 'Nope'"):
        effect.set("Nope", 1.0)
    with pytest.raises(ValueError, match="unknown input 'nothing'"):
        effect.set_input("nothing", np.zeros((1, 1, 4), np.uint8))
    with pytest.raises(ValueError, match="address"):
        effect.set_input("input", np.zeros((1, 1, 4), np.uint8), address="repeat-ish")


# ---- sampler state


def edge_image() -> np.ndarray:
    """4x1: red, green, blue, white (opaque)."""
    image = np.zeros((1, 4, 4), np.uint8)
    image[0, :, 3] = 255
    image[0, 0, 0] = image[0, 1, 1] = image[0, 2, 2] = 255
    image[0, 3, :3] = 255
    return image


def sample_at(make_effect, u: float, address: str, filter: str = "nearest") -> np.ndarray:
    effect = make_effect(f"shz_color = texture(shz_s0, vec2({u}, 0.5));", samplers=1)
    effect.set_input("input", edge_image(), filter=filter, address=address)
    return effect.render((1, 1))[0, 0]


def test_default_address_mode_is_clamp_like_wpf(make_effect):
    effect = make_effect("shz_color = texture(shz_s0, vec2(1.6, 0.5));", samplers=1)
    effect.set_input("input", edge_image())
    assert effect.render((1, 1))[0, 0].tolist() == [255, 255, 255, 255]  # the last (white) texel


@pytest.mark.parametrize(
    ("address", "expected"),
    [
        ("clamp", [255, 255, 255, 255]),  # u=1.375 → the last texel
        ("border", [0, 0, 0, 0]),  # transparent border
        ("wrap", [0, 255, 0, 255]),  # 0.375 → texel 1
        ("mirror", [0, 0, 255, 255]),  # 2 - 1.375 = 0.625 → texel 2
    ],
)
def test_address_modes(make_effect, address, expected):
    assert sample_at(make_effect, 1.375, address).tolist() == expected


def test_linear_filter_blends_neighbours_and_nearest_does_not(make_effect):
    u = 0.25  # the boundary between texel 0 (red) and texel 1 (green)
    linear = sample_at(make_effect, u, "clamp", "linear")
    nearest = sample_at(make_effect, u + 0.01, "clamp", "nearest")
    assert abs(int(linear[0]) - 128) <= 1 and abs(int(linear[1]) - 128) <= 1
    assert nearest.tolist() == [0, 255, 0, 255]


def test_mipmaps_are_built_only_for_mipmapped_samplers(make_effect, renderer):
    body = "shz_color = textureLod(shz_s0, shz_uv, 3.0) + texture(shz_s1, shz_uv) * 0.0;"
    effect = make_effect(body, samplers=2, mipmapped=frozenset({0}))
    image = np.zeros((8, 8, 4), np.uint8)
    image[:4] = 255  # top half white: level 3 is the 1x1 average, 50% grey
    effect.set_input(0, image)
    effect.set_input(1, image)
    out = effect.render((2, 2))
    assert renderer.stats.mipmaps_built == 1
    assert abs(int(out[0, 0, 0]) - 128) <= 1
    effect.render((2, 2))
    assert renderer.stats.mipmaps_built == 1


# ---- caching, proven by the counters


def test_program_is_compiled_once_per_source(make_effect, renderer):
    a = make_effect(PASS_THROUGH, samplers=1)
    b = make_effect(PASS_THROUGH, samplers=1)
    assert renderer.stats.programs_compiled == 1
    assert a.program is b.program


def test_texture_is_uploaded_once_and_reused(make_effect, renderer):
    effect = make_effect(PASS_THROUGH, samplers=1)
    before = renderer.stats.texture_uploads
    texture = renderer.texture(random_premultiplied(4, 4))
    for _ in range(3):
        effect.set_input("input", texture)
        effect.render((4, 4))
    assert renderer.stats.texture_uploads == before + 1


def test_update_texture_rewrites_pixels_in_place(make_effect, renderer):
    effect = make_effect(PASS_THROUGH, samplers=1)
    texture = renderer.texture(random_premultiplied(4, 6, seed=1))
    effect.set_input("input", texture)
    effect.render((6, 4))
    frame = random_premultiplied(4, 6, seed=2)
    renderer.update_texture(texture, frame)
    assert np.array_equal(effect.render((6, 4)), frame)
    assert renderer.stats.texture_uploads == 3  # the blank input, the texture, its update
    with pytest.raises(ValueError, match="6x4 uint8"):
        renderer.update_texture(texture, np.zeros((4, 5, 4), np.uint8))


def test_constants_are_uploaded_only_when_they_change(make_effect, renderer):
    info = constant("amount", "Double", 0, (0.0,))
    effect = make_effect("shz_color = shz_c[0];", constants=(info,), constant_count=1)
    effect.render((2, 2))
    assert renderer.stats.uniform_uploads == 1
    effect.render((2, 2))
    effect.set("Amount", 0.0)  # same value: still clean
    effect.render((2, 2))
    assert renderer.stats.uniform_uploads == 1
    effect.set("Amount", 0.5)
    effect.render((2, 2))
    assert renderer.stats.uniform_uploads == 2
    assert renderer.stats.renders == 4


def test_two_effects_sharing_a_program_keep_their_own_values(make_effect, renderer):
    info = constant("amount", "Double", 0, (0.0,))
    a = make_effect("shz_color = shz_c[0];", constants=(info,), constant_count=1)
    b = make_effect("shz_color = shz_c[0];", constants=(info,), constant_count=1)
    a.set("Amount", 0.2)
    b.set("Amount", 0.8)
    assert abs(a.render((1, 1), float_output=True)[0, 0, 0] - 0.2) < 1e-6
    assert abs(b.render((1, 1), float_output=True)[0, 0, 0] - 0.8) < 1e-6
    assert abs(a.render((1, 1), float_output=True)[0, 0, 0] - 0.2) < 1e-6
    assert renderer.stats.programs_compiled == 1


def test_framebuffers_are_reused_per_size_and_format(make_effect, renderer):
    effect = make_effect("shz_color = vec4(0.5);")
    for _ in range(2):
        effect.render((5, 3))
        effect.render((5, 3), float_output=True)
    effect.render((6, 3))
    assert renderer.stats.framebuffers_created == 3


def test_only_the_most_recently_used_framebuffers_are_kept(make_effect, renderer):
    from shazzam.runtime.effect import MAX_FRAMEBUFFERS

    effect = make_effect("shz_color = vec4(0.25);")
    for width in range(1, MAX_FRAMEBUFFERS + 4):  # a window being resized
        effect.render((width, 2))
    assert renderer.framebuffers_kept == MAX_FRAMEBUFFERS
    created = renderer.stats.framebuffers_created
    effect.render((MAX_FRAMEBUFFERS + 3, 2))  # the latest size is still there
    assert renderer.stats.framebuffers_created == created
    assert effect.render((1, 2))[0, 0, 0] == 64  # the oldest was released and is made again
    assert renderer.stats.framebuffers_created == created + 1


def test_render_into_a_preallocated_array(make_effect):
    effect = make_effect("shz_color = vec4(1.0, 0.0, 0.0, 1.0);")
    out = np.zeros((3, 5, 4), np.uint8)
    assert effect.render((5, 3), out=out) is out
    assert (out[..., 0] == 255).all() and (out[..., 1] == 0).all()
    with pytest.raises(ValueError, match="out must be"):
        effect.render((5, 3), out=np.zeros((3, 5, 4), np.float32))


def test_render_to_an_editor_framebuffer(make_effect, gl_context):
    effect = make_effect("shz_color = vec4(0.0, 1.0, 0.0, 1.0);")
    target = gl_context.simple_framebuffer((4, 2), components=4)
    effect.render_to(target)
    pixels = np.frombuffer(target.read(components=4), np.uint8).reshape(2, 4, 4)
    assert (pixels[..., 1] == 255).all() and (pixels[..., 0] == 0).all()
    target.release()


def test_output_is_clamped_in_8bit_and_raw_in_float(make_effect):
    effect = make_effect("shz_color = vec4(2.0, -1.0, 0.5, 1.0);")
    assert effect.render((1, 1))[0, 0].tolist() == [255, 0, 128, 255]
    np.testing.assert_allclose(effect.render((1, 1), float_output=True)[0, 0], [2.0, -1.0, 0.5, 1.0])
