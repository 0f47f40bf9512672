"""Render GLSL fragment shaders of our ABI headless (EGL, Mesa llvmpipe) for the compiler tests.

A full-screen triangle writes `shz_uv` (0,0 top-left = framebuffer row 0, as the ABI says), the
target is float32 so nothing is clamped or quantised, and images come back as numpy arrays
(rows, cols, 4), row 0 first. Only moderngl: no dependency on the runtime package.
"""

from __future__ import annotations

import functools

import moderngl
import numpy as np
from shazzam.compiler.back.glsl import GlslShader, emit_glsl
from shazzam.compiler.driver import compile_hlsl

VERTEX = """#version 330 core
out vec2 shz_uv;
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    shz_uv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
"""


@functools.cache
def gl_context() -> moderngl.Context:
    return moderngl.create_standalone_context(backend="egl")


def render(
    shader: GlslShader | str,
    size: tuple[int, int] = (8, 8),
    constants: np.ndarray | list | None = None,
    ints: np.ndarray | list | None = None,
    bools: list[int] | None = None,
    textures: dict[int, np.ndarray] | None = None,
    nearest: bool = True,
    constant_count: int | None = None,
) -> np.ndarray:
    """Render at size (width, height) and return float32 (height, width, 4). Registers: rows of 4."""
    ctx = gl_context()
    source = shader.source if isinstance(shader, GlslShader) else shader
    prog = ctx.program(vertex_shader=VERTEX, fragment_shader=source)
    owned: list = [prog]
    try:
        for name, values, dtype in (("shz_c", constants, "f4"), ("shz_i", ints, "i4"), ("shz_b", bools, "i4")):
            if name not in prog:
                continue
            uniform = prog[name]
            count = uniform.array_length
            data = np.zeros((count, 4 if name != "shz_b" else 1), dtype)
            if values is not None:
                given = np.asarray(values, dtype).reshape(-1, data.shape[1])[:count]
                data[: len(given)] = given
            uniform.write(data.tobytes())
        for unit, image in (textures or {}).items():
            name = f"shz_s{unit}"
            image = np.ascontiguousarray(image, dtype="f4")
            tex = ctx.texture((image.shape[1], image.shape[0]), 4, image.tobytes(), dtype="f4")
            tex.repeat_x = tex.repeat_y = False
            filt = moderngl.NEAREST if nearest else moderngl.LINEAR
            tex.filter = (filt, filt)
            owned.append(tex)
            tex.use(unit)
            if name in prog:
                prog[name].value = unit
        target = ctx.texture(size, 4, dtype="f4")
        fbo = ctx.framebuffer(color_attachments=[target])
        vao = ctx.vertex_array(prog, [])
        owned += [target, fbo, vao]
        fbo.use()
        fbo.clear(0.0, 0.0, 0.0, 0.0)
        vao.render(moderngl.TRIANGLES, vertices=3)
        data = fbo.read(components=4, dtype="f4")
        return np.frombuffer(data, dtype="f4").reshape(size[1], size[0], 4).copy()
    finally:
        for obj in reversed(owned):
            obj.release()


def compile_glsl(hlsl: str, profile: str = "ps_3_0", entry: str = "main", precision: str = "fp32") -> GlslShader:
    """HLSL text -> GlslShader, failing the test with the diagnostics if it does not compile."""
    comp = compile_hlsl(hlsl, "Test.fx", profile=profile, entry=entry)
    errors = [d.format() for d in comp.diagnostics if d.is_error]
    assert comp.module is not None and not errors, "\n".join(errors)
    return emit_glsl(comp.module, precision=precision)


def run_hlsl(
    hlsl: str, profile: str = "ps_3_0", size: tuple[int, int] = (8, 8), precision: str = "fp32", **kwargs
) -> np.ndarray:
    return render(compile_glsl(hlsl, profile, precision=precision), size, **kwargs)


def uv_grid(size: tuple[int, int] = (8, 8)) -> tuple[np.ndarray, np.ndarray]:
    """float64 (u, v) of every pixel centre, shape (height, width): the values shz_uv takes."""
    w, h = size
    u = (np.arange(w) + 0.5) / w
    v = (np.arange(h) + 0.5) / h
    return np.meshgrid(u, v)
