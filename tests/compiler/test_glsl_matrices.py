"""HLSL matrices (row-major notation) on GLSL's column-major matrices, every shape of mul."""

import numpy as np
import pytest
from glsl_harness import run_hlsl, uv_grid

U, V = uv_grid()


def values(rows: int, cols: int, start: int) -> np.ndarray:
    return np.arange(start, start + rows * cols, dtype=float).reshape(rows, cols) - 3.0


def hlsl_matrix(name: str, m: np.ndarray, scale: str) -> str:
    rows, cols = m.shape
    nums = ", ".join(f"{x:g}" for x in m.ravel())
    return f"float{rows}x{cols} {name} = float{rows}x{cols}({nums}) * {scale};"


def render_elements(decls: str, result: str, shape: tuple[int, ...]) -> np.ndarray:
    """Every element of `result` (a vector or matrix expression), four per render."""
    index = [f"[{i}]" for i in range(shape[0])] if len(shape) == 1 else [
        f"._m{i}{j}" for i in range(shape[0]) for j in range(shape[1])]  # fmt: skip
    planes = []
    for k in range(0, len(index), 4):
        chunk = index[k : k + 4]
        comps = ", ".join(f"r{ix}" for ix in chunk) + ", 0" * (4 - len(chunk))
        src = f"float4 main(float2 uv : TEXCOORD) : COLOR {{ {decls} {result} return float4({comps}); }}"
        img = run_hlsl(src)
        planes.extend(img[..., c] for c in range(len(chunk)))
    return np.stack(planes, axis=-1).reshape(U.shape + shape)


@pytest.mark.parametrize("r,k,c", [(2, 2, 2), (2, 3, 4), (4, 3, 2), (3, 3, 3), (4, 4, 4), (1, 3, 2), (3, 1, 2), (2, 3, 1)])
def test_mul_of_two_matrices_is_the_row_major_product(r, k, c):
    a, b = values(r, k, 0), values(k, c, 5)
    decls = hlsl_matrix("A", a, "uv.x") + hlsl_matrix("B", b, "uv.y")
    got = render_elements(decls, f"float{r}x{c} r = mul(A, B);", (r, c))
    expect = np.einsum("hw,rk,kc->hwrc", U * V, a, b)
    np.testing.assert_allclose(got, expect, rtol=1e-5, atol=1e-4)


@pytest.mark.parametrize("r,c", [(2, 2), (2, 3), (3, 2), (4, 4), (3, 4), (4, 3), (1, 3), (3, 1)])
def test_mul_vector_times_matrix_treats_the_vector_as_a_row(r, c):
    m = values(r, c, 1)
    vec = np.arange(1, r + 1, dtype=float)
    decls = hlsl_matrix("M", m, "uv.x") + f"float{r} v = float{r}({', '.join(f'{x:g}' for x in vec)}) * uv.y;"
    got = render_elements(decls, f"float{c} r = mul(v, M);", (c,))
    expect = np.einsum("hw,r,rc->hwc", U * V, vec, m)
    np.testing.assert_allclose(got, expect, rtol=1e-5, atol=1e-4)


@pytest.mark.parametrize("r,c", [(2, 2), (2, 3), (3, 2), (4, 4), (3, 4), (4, 3), (1, 3), (3, 1)])
def test_mul_matrix_times_vector_treats_the_vector_as_a_column(r, c):
    m = values(r, c, 2)
    vec = np.arange(1, c + 1, dtype=float)
    decls = hlsl_matrix("M", m, "uv.x") + f"float{c} v = float{c}({', '.join(f'{x:g}' for x in vec)}) * uv.y;"
    got = render_elements(decls, f"float{r} r = mul(M, v);", (r,))
    expect = np.einsum("hw,rc,c->hwr", U * V, m, vec)
    np.testing.assert_allclose(got, expect, rtol=1e-5, atol=1e-4)


def test_rows_indexing_and_one_based_and_zero_based_element_names():
    m = values(3, 4, 0)
    decls = hlsl_matrix("M", m, "uv.x")
    img = run_hlsl(f"float4 main(float2 uv : TEXCOORD) : COLOR {{ {decls} float4 row = M[1];"
                   "return float4(row.z, M._12, M._m21, M[2].w + M._34); }")  # fmt: skip
    expect = np.stack([m[1, 2] * U, m[0, 1] * U, m[2, 1] * U, 2 * m[2, 3] * U], axis=-1)
    np.testing.assert_allclose(img, expect, rtol=1e-6)


def test_matrix_element_selections_read_and_write():
    img = run_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR { float3x3 M = 0; M._m01_m10 = float2(7, uv.x);"
                   "M._33 = 5; M._11_22.y = 2; float2 d = M._m00_m11; float3 s = M._12_21_33;"
                   "return float4(s.x, s.y + d.x, s.z, d.y); }")  # fmt: skip
    expect = np.stack([np.full_like(U, 7), U, np.full_like(U, 5), np.full_like(U, 2)], axis=-1)
    np.testing.assert_allclose(img, expect, rtol=1e-6)


def test_uniform_matrices_read_column_major_registers():
    m = values(3, 2, 0) + 0.5
    regs = np.zeros((4, 4))
    regs[0, :3] = m[:, 0]  # register k holds column k
    regs[1, :3] = m[:, 1]
    regs[2] = [0.25, 0.5, 0.75, 1.0]
    regs[3, 0] = 9
    img = run_hlsl("float3x2 M : register(c0); float4 f4 : register(c2); float f : register(c3);"
                   "float4 main(float2 uv : TEXCOORD) : COLOR { return float4(M._m00 + f, M._m21, M[1].x,"
                   "dot(f4, float4(1, 10, 100, 1000))); }", constants=regs)  # fmt: skip
    np.testing.assert_allclose(img[0, 0], [m[0, 0] + 9, m[2, 1], m[1, 0], 0.25 + 5 + 75 + 1000], rtol=1e-6)


def test_uniform_matrix_product_with_a_row_vector_like_a_colour_matrix():
    m = np.random.default_rng(1).uniform(-1, 1, (4, 4))
    regs = m.T.copy()  # column k of M in register k
    img = run_hlsl("float4x4 M : register(c0); float4 main(float2 uv : TEXCOORD) : COLOR {"
                   "return mul(float4(uv, 0.5, 1), M); }", constants=regs)  # fmt: skip
    px = np.stack([U, V, np.full_like(U, 0.5), np.ones_like(U)], axis=-1)
    np.testing.assert_allclose(img, px @ m, rtol=1e-5, atol=1e-5)


def test_splat_truncate_reshape_transpose_and_determinant():
    img = run_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR { float2x2 s = uv.x; float4x4 big = float4x4("
                   "1,2,3,4, 5,6,7,8, 9,10,11,12, 13,14,15,17) * uv.y; float3x3 t = (float3x3)big;"
                   "float2x2 r = (float2x2)float4(1, 2, 3, uv.x); float3x2 n = { 1, 2, 3, 4, 5, 6 };"
                   "float2x3 tt = transpose(n); return float4(s._21 + t._32, r._12 + r._22, tt._m01,"
                   "determinant(float2x2(1, 2, 3, 4) * 2)); }")  # fmt: skip
    expect = np.stack([U + 10 * V, 2 + U, np.full_like(U, 3.0), np.full_like(U, -8.0)], axis=-1)
    np.testing.assert_allclose(img, expect, rtol=1e-5)


def test_matrix_operators_and_intrinsics_are_component_wise():
    img = run_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR { float2x2 a = float2x2(1, 2, 3, 4) * uv.x;"
                   "float2x2 b = float2x2(-1, 0.5, 2, 3); float2x2 p = a * b; float2x2 q = a % b;"
                   "float2x2 s = abs(b) + max(a, b); return float4(p._12, q._21, s._11, p._22 + s._22); }")  # fmt: skip
    a = np.array([[1, 2], [3, 4]])[None, None] * U[..., None, None]
    b = np.array([[-1, 0.5], [2, 3]])
    p, q, s = a * b, np.fmod(a, b), np.abs(b) + np.maximum(a, b)
    expect = np.stack([p[..., 0, 1], q[..., 1, 0], s[..., 0, 0], p[..., 1, 1] + s[..., 1, 1]], axis=-1)
    np.testing.assert_allclose(img, expect, rtol=1e-5, atol=1e-6)


def test_an_int_vector_reshapes_into_a_float_matrix():
    img = run_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR { int4 iv = int4(1, 2, 3, uv.x * 8);"
                   "float2x2 m = (float2x2)iv; return float4(m[0], m._21, m._22); }")  # fmt: skip
    np.testing.assert_array_equal(img, np.stack([np.ones_like(U), 2 + 0 * U, 3 + 0 * U, np.trunc(U * 8)], -1))


def test_post_increment_of_matrix_elements_yields_the_old_values():
    img = run_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR { float2x2 m = float2x2(1, 2, 3, 4); float a = m._22++;"
                   "float2 b = m._11_12++; return float4(a, m._22, b.y, m._12); }")  # fmt: skip
    np.testing.assert_array_equal(img[0, 0], [4, 5, 2, 3])


def test_constructor_with_a_matrix_argument_and_shape_changing_casts():
    img = run_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR {"
                   "float3x3 m = float3x3(float2x2(1, 2, 3, uv.x), 5, 6, 7, 8, 9);"
                   "float3x2 b = (float3x2)float2x3(1, 2, 3, 4, 5, uv.y); float4 first = (float4)float4x4("
                   "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16); return float4(m._m10 + m._m12, b._m21, first.w, b._m10); }")  # fmt: skip
    np.testing.assert_allclose(img, np.stack([U + 6, V, 4 + 0 * U, 3 + 0 * U], -1), rtol=1e-6)


def test_column_times_row_is_the_outer_product():
    img = run_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR { float3 v = float3(1, 2, uv.x);"
                   "float3x3 o = mul((float3x1)v, (float1x3)v); return float4(o._m21, o._m12, o._m22, o._m00); }")  # fmt: skip
    np.testing.assert_allclose(img, np.stack([2 * U, 2 * U, U * U, 1 + 0 * U], -1), rtol=1e-6)
