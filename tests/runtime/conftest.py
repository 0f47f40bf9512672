"""Fixtures for the runtime tests: one EGL context per session, a fresh renderer per test, and
an effect factory over hand-written GLSL."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from runtime_helpers import fragment, metadata
from shazzam.compiler.back.glsl import GlslShader
from shazzam.compiler.metadata import ConstantInfo
from shazzam.compiler.types import SamplerDim
from shazzam.runtime.context import create_context
from shazzam.runtime.effect import Effect, Renderer


@pytest.fixture(scope="session")
def gl_context():
    return create_context("egl")


@pytest.fixture
def renderer(gl_context) -> Renderer:
    r = Renderer(gl_context)
    yield r
    r.release()


MakeEffect = Callable[..., Effect]


@pytest.fixture
def make_effect(renderer: Renderer) -> MakeEffect:
    """make_effect(body, constants=(ConstantInfo...), samplers=n, constant_count=..., ...)"""

    def make(
        body: str, *, constants: tuple[ConstantInfo, ...] = (), samplers: int = 0, mipmapped: frozenset[int] = frozenset(),
        constant_count: int = 0, int_count: int = 0, bool_count: int = 0, profile: str = "ps_2_0",
    ) -> Effect:  # fmt: skip
        source = fragment(body, constants=constant_count, ints=int_count, bools=bool_count, samplers=samplers)
        shader = GlslShader(
            source,
            constant_count=constant_count,
            int_count=int_count,
            bool_count=bool_count,
            samplers={n: SamplerDim.D2 for n in range(samplers)},
            mipmapped_samplers=mipmapped,
            uses_vpos=False,
            uses_derivatives=False,
        )
        return renderer.effect(shader, metadata(constants, samplers, profile))

    return make
