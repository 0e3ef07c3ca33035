"""criminowl.eval on a user's own GLSL file (source=): vectors, includes, ints and uints, overloads,
include directories, and the errors that name the user's file and line."""
import os

import numpy as np
import pytest

import criminowl

GPU = ("gl", "gl-frag", "vk")  # vk: CI has lavapipe
# ring() is |safelength(p) - r| with |p| < 8: safelength's 4 ULP at 8 (4 * 2^-20), plus the
# subtraction's rounding at the same magnitude (half an ULP).
RING_ABS = 4.5 * np.spacing(np.float32(8.0))


@pytest.mark.parametrize("backend", GPU)
def test_vector_argument_and_vector_result(data, rng, backend):
    p = rng.uniform(-100.0, 100.0, (3000, 3)).astype(np.float32)
    s = rng.uniform(-2.0, 2.0, 3000).astype(np.float32)
    out = criminowl.eval("scale", {"p": p, "s": s}, backend=backend, source=data / "scale.glsl")
    assert out.dtype == np.float32 and out.shape == (3000, 3)
    assert np.array_equal(out, p * s[:, None])  # one IEEE multiply: exact on both sides


@pytest.mark.parametrize("backend", GPU)
def test_a_user_function_that_includes_criminowls_library(data, rng, backend):
    p = rng.uniform(-5.0, 5.0, (3000, 2)).astype(np.float32)
    r = rng.uniform(0.0, 3.0, 3000).astype(np.float32)
    out = criminowl.eval("ring", {"p": p, "r": r}, backend=backend, source=data / "ring.glsl")
    p64 = p.astype(np.float64)
    expected = np.abs(np.hypot(p64[:, 0], p64[:, 1]) - r)
    assert np.abs(out - expected).max() <= RING_ABS


@pytest.mark.parametrize("backend", GPU)
def test_int_and_uint_parameters_and_results(data, backend):
    source = data / "integers.glsl"
    out = criminowl.eval("affine", {"x": [1.5, -2.0, 0.25], "n": [2, -3, 8], "m": [7, 0, 3000000]},
                         backend=backend, source=source)
    assert out.dtype == np.float32
    assert np.array_equal(out, np.float32([1.5 * 2 + 7, 6.0, 2 + 3000000]))

    diff = criminowl.eval("difference", {"a": [5, -2147483648, 2147483647], "b": [7, 1, -1]},
                          backend=backend, source=source)
    assert diff.dtype == np.int32 and diff.shape == (3,)
    assert diff.tolist() == [-2, 2147483647, -2147483648]  # GLSL int arithmetic wraps

    swapped = criminowl.eval("swapped", {"v": np.array([[1, 4294967295], [7, 0]], dtype=np.uint32)},
                             backend=backend, source=source)
    assert swapped.dtype == np.uint32 and swapped.shape == (2, 2)
    assert swapped.tolist() == [[4294967295, 1], [0, 7]]


def test_int_and_uint_columns_must_hold_integers_in_range(data):
    source = data / "integers.glsl"
    with pytest.raises(ValueError, match=r"column n, row 1: 2\.5 is not an int"):
        criminowl.eval("affine", {"x": [1.0, 1.0], "n": [1, 2.5], "m": [0, 0]}, source=source)
    with pytest.raises(ValueError, match=r"column m, row 0: -1 is not a uint"):
        criminowl.eval("affine", {"x": [1.0], "n": [1], "m": [-1]}, source=source)


def test_the_signature_picks_an_overload(data):
    source = data / "twice.glsl"
    # Back and forth: each overload is its own program, however the calls alternate.
    for _ in range(2):
        scalar = criminowl.eval("twice", {"x": [1.0, -3.0]}, source=source, signature="float(float)")
        assert scalar.shape == (2,) and scalar.tolist() == [2.0, -6.0]
        vector = criminowl.eval("twice", {"v": [[1.0, 2.0]]}, source=source, signature="vec2(vec2)")
        assert vector.shape == (1, 2) and vector.tolist() == [[2.0, 5.0]]
    # Spaces in the signature are ignored.
    assert criminowl.eval("twice", {"x": [4.0]}, source=source, signature="float( float )").tolist() == [8.0]


def test_an_overloaded_name_without_a_signature_lists_the_candidates(data):
    with pytest.raises(ValueError, match="overloaded") as error:
        criminowl.eval("twice", {"x": [1.0]}, source=data / "twice.glsl")
    message = str(error.value)
    assert "twice.glsl" in message and "line 2" in message and "line 6" in message
    assert "(float)" in message and "(vec2)" in message
    with pytest.raises(ValueError, match=r"float\(vec3\)"):
        criminowl.eval("twice", {"x": [1.0]}, source=data / "twice.glsl", signature="float(vec3)")


def test_include_dirs_are_searched_for_the_sources_includes(data):
    source = data / "elsewhere" / "shifted.glsl"
    out = criminowl.eval("shifted", {"x": [1.0, 2.0]}, source=source, include_dirs=[data / "include"])
    assert out.tolist() == [1.25, 2.25]
    with pytest.raises(criminowl.ShaderError, match=r"shifted\.glsl:2: .*mine/offset\.glsl.* not found"):
        criminowl.eval("shifted", {"x": [1.0]}, source=source)


def test_a_compile_error_names_the_users_file_and_line(data):
    with pytest.raises(criminowl.ShaderError) as error:
        criminowl.eval("broken", {"x": [1.0]}, source=data / "broken.glsl")
    message = str(error.value)
    assert f"{data / 'broken.glsl'}:4" in message and "not_declared" in message
    assert isinstance(error.value, RuntimeError)


def test_an_include_not_found_names_the_users_file_and_line(data):
    with pytest.raises(criminowl.ShaderError, match=r"missing_include\.glsl:2: .*no_such_file\.glsl"):
        criminowl.eval("lost", {"x": [1.0]}, source=data / "missing_include.glsl")


def test_a_user_function_runs_on_the_gpu_backends_only(data):
    with pytest.raises(ValueError, match="no C\\+\\+ mirror.*not on cpu64"):
        criminowl.eval("scale", {"p": [[1.0, 2.0, 3.0]], "s": [1.0]}, backend="cpu64", source=data / "scale.glsl")


def test_a_missing_file_or_function_is_named(data):
    with pytest.raises(ValueError, match=r"nowhere\.glsl"):
        criminowl.eval("f", {"x": [1.0]}, source=data / "nowhere.glsl")
    with pytest.raises(ValueError, match=r"absent") as error:
        criminowl.eval("absent", {"x": [1.0]}, source=data / "scale.glsl")
    assert "scale.glsl" in str(error.value)


def test_user_columns_are_checked_as_a_library_functions_are(data):
    with pytest.raises(ValueError, match=r"scale takes the columns p\.x,p\.y,p\.z,s: missing s; unknown t"):
        criminowl.eval("scale", {"p": [[1.0, 2.0, 3.0]], "t": [1.0]}, source=data / "scale.glsl")


def test_source_as_str_or_pathlike_and_an_edited_file_is_recompiled(tmp_path):
    shader = tmp_path / "edited.glsl"
    shader.write_text("float edited(float x) { return x + 1.0; }\n")
    assert criminowl.eval("edited", {"x": [1.0]}, source=shader).tolist() == [2.0]
    assert criminowl.eval("edited", {"x": [1.0]}, source=os.fspath(shader)).tolist() == [2.0]
    shader.write_text("float edited(float x) { return x + 2.0; }\n")
    assert criminowl.eval("edited", {"x": [1.0]}, source=shader).tolist() == [3.0]


def test_a_user_function_named_like_a_library_function_is_its_own(tmp_path, rng):
    shader = tmp_path / "mine.glsl"
    shader.write_text("float safelength(vec2 p) { return p.x - p.y; }\n")
    p = rng.uniform(-4.0, 4.0, (100, 2)).astype(np.float32)
    library = criminowl.eval("safelength", {"p": p})
    mine = criminowl.eval("safelength", {"p": p}, source=shader)
    assert np.array_equal(mine, p[:, 0] - p[:, 1])
    assert np.array_equal(criminowl.eval("safelength", {"p": p}), library)
