"""The health map sees the shader's raw output: NaN, infinities and out-of-range values."""

from __future__ import annotations

import numpy as np
from runtime_helpers import constant
from shazzam.runtime.health import INF, NAN, OUT_OF_RANGE, classify, health, overlay


def test_division_by_zero_shows_as_nan_on_the_pixels_it_happens(make_effect):
    # The left half computes 0/0; the right half is healthy.
    info = constant("zero", "Double", 0, (0.0,))
    body = "float z = shz_c[0].x; shz_color = shz_uv.x < 0.5 ? vec4(z / z) : vec4(0.5);"
    effect = make_effect(body, constants=(info,), constant_count=1)
    report = health(effect, (8, 2))
    assert report.nan_count == 8
    assert report.inf_count == 0 and report.out_of_range_count == 0
    assert (report.mask[:, :4] == NAN).all() and (report.mask[:, 4:] == 0).all()
    assert not report.healthy


def test_infinity_and_out_of_range_are_counted_separately(make_effect):
    info = constant("zero", "Double", 0, (0.0,))
    body = "shz_color = shz_uv.y < 0.5 ? vec4(1.0 / shz_c[0].x) : vec4(1.5, 0.0, 0.0, 1.0);"
    effect = make_effect(body, constants=(info,), constant_count=1)
    report = health(effect, (3, 4))
    assert report.inf_count == 6 and report.out_of_range_count == 6 and report.nan_count == 0
    assert (report.mask[:2] == INF).all() and (report.mask[2:] == OUT_OF_RANGE).all()


def test_a_healthy_render_reports_nothing(make_effect):
    report = health(make_effect("shz_color = vec4(shz_uv, 0.0, 1.0);"), (5, 5))
    assert report.healthy and not report.mask.any()


def test_classify_flags_every_category_on_one_pixel():
    pixels = np.array([[[np.nan, np.inf, -0.5, 1.0]]], np.float32)
    report = classify(pixels)
    assert report.mask[0, 0] == NAN | INF | OUT_OF_RANGE


def test_overlay_colours_problems_and_leaves_healthy_pixels_clear():
    pixels = np.array([[[np.nan, 0, 0, 1], [np.inf, 0, 0, 1], [2.0, 0, 0, 1], [0.5, 0.5, 0.5, 1], [np.nan, np.inf, 0, 1]]], np.float32)
    image = overlay(classify(pixels))
    assert image[0].tolist() == [[255, 0, 0, 255], [255, 0, 255, 255], [255, 255, 0, 255], [0, 0, 0, 0], [255, 0, 0, 255]]
