"""criminowl.eval on library functions: backends, dtypes, shapes, column forms and their errors."""
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import criminowl
from conftest import ulp_distance

# safelength's registered tolerance (harness/library/tolerances.hpp, kSafeLengthUlp): the dot
# product's three roundings and sqrt through inversesqrt.
SAFELENGTH_ULP = 4


def test_safelength_on_gl_agrees_with_cpu64_within_its_tolerance(rng):
    p = rng.uniform(-4.0, 4.0, (50000, 2))
    reference = criminowl.eval("safelength", {"p": p}, backend="cpu64")
    assert reference.dtype == np.float64 and reference.shape == (50000,)
    for backend in ("gl", "gl-frag", "vk", "cpu32"):
        out = criminowl.eval("safelength", {"p": p}, backend=backend)
        assert out.dtype == np.float32 and out.shape == (50000,), backend
        assert ulp_distance(out, reference).max() <= SAFELENGTH_ULP, backend


def test_the_half_backends_round_the_inputs_and_agree_with_each_other(rng):
    p = rng.uniform(-4.0, 4.0, (20000, 2))
    p16 = p.astype(np.float16).astype(np.float64)  # what the half backends receive
    mirror = criminowl.eval("safelength", {"p": p}, backend="cpu16")
    shader = criminowl.eval("safelength", {"p": p}, backend="vk-f16")
    assert mirror.dtype == np.float32 and shader.dtype == np.float32
    # Every result is a half.
    assert np.array_equal(mirror, mirror.astype(np.float16).astype(np.float32))
    assert np.array_equal(shader, shader.astype(np.float16).astype(np.float32))
    exact = np.hypot(p16[:, 0], p16[:, 1])
    # Half's display accuracy (1/255 relative: 4 to 8 half ULP) on the half inputs.
    assert (np.abs(mirror - exact) / exact).max() < 1.0 / 255.0
    assert (np.abs(shader - exact) / exact).max() < 1.0 / 255.0
    # The mirror in half and the GLSL in float16_t: a few half ULP (2^-10 relative each) apart.
    assert (np.abs(mirror - shader) / exact).max() <= 4.0 / 1024.0


def test_cpu64_is_the_exact_result_at_the_float32_inputs(rng):
    p = rng.uniform(-4.0, 4.0, (1000, 2))
    p32 = p.astype(np.float32).astype(np.float64)  # what every backend receives
    reference = criminowl.eval("safelength", {"p": p}, backend="cpu64")
    exact = np.hypot(p32[:, 0], p32[:, 1])
    assert np.array_equal(reference, exact) or np.abs(reference - exact).max() <= 1e-15 * exact.max()
    # 0.1 is not a float: the input is rounded to float32 first, as the CLI's eval does.
    tenth = criminowl.eval("safelength", {"p.x": [0.1], "p.y": [0.0]}, backend="cpu64")
    assert tenth[0] == float(np.float32(0.1)) != 0.1


def test_a_vector_argument_as_one_2d_array_or_as_its_columns(rng):
    p = rng.uniform(-4.0, 4.0, (1000, 2)).astype(np.float32)
    whole = criminowl.eval("safelength", {"p": p})
    columns = criminowl.eval("safelength", {"p.x": p[:, 0], "p.y": p[:, 1]})
    assert np.array_equal(whole, columns)
    # Any sequence of numbers will do, and a float64 or an int array converts as float32 would.
    assert np.array_equal(criminowl.eval("safelength", {"p": [[3, 4], [6, 8]]}), [5.0, 10.0])


def test_a_vector_result_has_shape_n_k(rng):
    v = rng.uniform(-4.0, 4.0, (2000, 3))
    out = criminowl.eval("safenormalize", {"v": v})
    assert out.shape == (2000, 3) and out.dtype == np.float32
    reference = criminowl.eval("safenormalize", {"v": v}, backend="cpu64")
    assert reference.shape == (2000, 3) and reference.dtype == np.float64
    # Its own registered tolerance, through check against the cpu64 values.
    (row,) = criminowl.check("safenormalize", {"v": v}, reference, backends=["gl"])
    assert row["pass"] and row["samples"] == 2000


def test_no_samples_give_an_empty_result():
    out = criminowl.eval("safenormalize", {"v": np.zeros((0, 3))})
    assert out.shape == (0, 3) and out.dtype == np.float32
    assert criminowl.eval("safelength", {"p.x": [], "p.y": []}, backend="cpu64").shape == (0,)


def test_missing_and_unknown_columns_are_named():
    with pytest.raises(ValueError, match=r"missing p\.y") as error:
        criminowl.eval("safelength", {"p.x": [1.0]})
    assert "p.x,p.y" in str(error.value)
    with pytest.raises(ValueError, match=r"unknown q") as error:
        criminowl.eval("safelength", {"p": [[1.0, 2.0]], "q": [1.0]})
    with pytest.raises(ValueError, match=r"missing p\.x, p\.y; unknown P, z"):
        criminowl.eval("safelength", {"P": [[1.0, 2.0]], "z": [1.0]})
    with pytest.raises(ValueError, match=r"given twice p\.x"):
        criminowl.eval("safelength", {"p": [[1.0, 2.0]], "p.x": [1.0]})


def test_wrong_shapes_and_lengths_are_named():
    with pytest.raises(ValueError, match=r"p is a vec2: give an array of shape \(N, 2\)"):
        criminowl.eval("safelength", {"p": [1.0, 2.0]})
    with pytest.raises(ValueError, match=r"p is a vec2: its array must have shape \(N, 2\), got \(4, 3\)"):
        criminowl.eval("safelength", {"p": np.zeros((4, 3))})
    with pytest.raises(ValueError, match=r"column p\.y has 2 values, column p\.x has 3"):
        criminowl.eval("safelength", {"p.x": [1.0, 2.0, 3.0], "p.y": [1.0, 2.0]})
    with pytest.raises(ValueError, match=r"has shape \(2, 2, 2\)"):
        criminowl.eval("safelength", {"p.x": np.zeros((2, 2, 2)), "p.y": [1.0]})


def test_bad_values_and_types():
    with pytest.raises(ValueError, match=r"column p\.x, row 1: 1e\+39 is out of float range"):
        criminowl.eval("safelength", {"p.x": [0.0, 1e39], "p.y": [0.0, 0.0]})
    with pytest.raises(TypeError, match="mapping"):
        criminowl.eval("safelength", [[1.0, 2.0]])
    with pytest.raises(TypeError, match=r'inputs\["p.x"\] is not an array of numbers'):
        criminowl.eval("safelength", {"p.x": ["one"], "p.y": [1.0]})


def test_unknown_function_and_backend_are_named():
    with pytest.raises(ValueError, match=r'unknown function "no_such_function"'):
        criminowl.eval("no_such_function", {"x": [1.0]})
    with pytest.raises(ValueError, match=r'unknown backend "vulkan" \(expected one of cpu64, cpu32, gl, gl-frag, vk, cpu16, vk-f16\)'):
        criminowl.eval("safelength", {"p": [[1.0, 2.0]]}, backend="vulkan")
    with pytest.raises(ValueError, match="signature= picks an overload in a GLSL source"):
        criminowl.eval("safelength", {"p": [[1.0, 2.0]]}, signature="float(vec2)")


def test_calls_from_several_threads_share_the_context(rng):
    """The GL work runs on one thread of the module's: calls from any Python thread are served."""
    p = rng.uniform(-4.0, 4.0, (8, 5000, 2))
    serial = [criminowl.eval("safelength", {"p": chunk}) for chunk in p]
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = list(pool.map(lambda chunk: criminowl.eval("safelength", {"p": chunk}), p))
    for a, b in zip(serial, parallel):
        assert np.array_equal(a, b)
