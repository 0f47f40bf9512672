"""Animation: a parameter ping-pongs between its minimum and maximum, easing at both ends."""

from __future__ import annotations

import pytest
from runtime_helpers import constant
from shazzam.runtime.animation import animate, phase


def test_period_starts_at_minimum_peaks_half_way_and_returns():
    info = constant("amount", "Double", 0, (0.5,), minimum=(-1.0,), maximum=(3.0,))
    assert animate(info, 0.0, 2.0) == pytest.approx((-1.0,))
    assert animate(info, 1.0, 2.0) == pytest.approx((3.0,))
    assert animate(info, 2.0, 2.0) == pytest.approx((-1.0,))
    assert animate(info, 0.5, 2.0) == pytest.approx((1.0,))


def test_motion_eases_in_and_out_at_the_ends():
    small = 0.01
    assert phase(small, 1.0) < small  # slower than linear near the start
    assert 1.0 - phase(0.5 - small, 1.0) < small  # and near the turn


def test_vectors_animate_per_component_and_ints_round():
    point = constant("centre", "Point", 0, (0.0, 0.0), minimum=(0.0, 1.0), maximum=(1.0, 0.0))
    assert animate(point, 0.25, 1.0) == pytest.approx((0.5, 0.5))
    count = constant("count", "Int32", 0, (0.0,), kind="i", minimum=(0.0,), maximum=(5.0,))
    assert animate(count, 0.3, 1.0) == (3.0,)  # 3.27 rounds to 3
    assert animate(count, 0.5, 1.0) == (5.0,)


def test_booleans_keep_their_default():
    flag = constant("flag", "Boolean", 0, (1.0,), kind="b")
    assert animate(flag, 0.3, 1.0) == (1.0,)


def test_duration_must_be_positive():
    with pytest.raises(ValueError, match="positive"):
        phase(0.0, 0.0)
