"""criminowl.check: library functions against their cpu64 mirror, and any function against the
user's expected values."""
import numpy as np
import pytest

import criminowl

ROW_KEYS = {"function", "backend", "reference", "samples", "checked", "max_ulp", "mean_ulp", "max_abs", "max_rel",
            "max_ulp_nonzero", "max_tolerance_ratio",
            "max_abs_vs_cpu32", "nan", "inf", "out_of_range", "over_tolerance", "tolerance", "pass",
            "derived_max_width", "derived_median_width", "derived_max_width_ulp", "derived_median_width_ulp",
            "tightness", "undecided", "outside_envelope", "ill_conditioned", "widest_cause", "widened",
            "widened_needed", "worst_index",
            "worst_reason", "worst_input", "worst_value", "worst_reference", "seconds"}
# What ring.glsl is held to: safelength's 4 ULP at |p| < 8 and the subtraction's rounding are
# below 2e-6 (test_user_source.py derives the bound).
RING_TOLERANCE = "ulp:4,abs:2e-6"


def ring_inputs(rng, n):
    p = rng.uniform(-5.0, 5.0, (n, 2)).astype(np.float32)
    r = rng.uniform(0.0, 3.0, n).astype(np.float32)
    p64 = p.astype(np.float64)
    return {"p": p, "r": r}, np.abs(np.hypot(p64[:, 0], p64[:, 1]) - r)


def test_a_library_function_against_its_mirror():
    rows = criminowl.check("safelength", samples=2000)
    # vk too: CI has lavapipe (a machine without a Vulkan driver gets the four)
    assert [row["backend"] for row in rows] == ["cpu64", "cpu32", "gl", "gl-frag", "vk"]
    for row in rows:
        assert set(row) == ROW_KEYS
        assert row["function"] == "safelength" and row["reference"] == "cpu64"
        assert row["pass"] is True and row["over_tolerance"] == 0 and row["nan"] == 0
        assert row["samples"] > row["checked"] >= 2000  # the random samples, a grid, the extremes
        assert row["tolerance"] == "4 ulp" and row["max_ulp"] <= 4
    assert rows[0]["max_ulp"] == 0  # cpu64 against itself
    assert rows[2]["max_abs_vs_cpu32"] is not None and rows[0]["max_abs_vs_cpu32"] is None


def test_a_tolerance_given_replaces_the_registered_one():
    rows = criminowl.check("safelength", tolerance="abs:1e-30", backends=["cpu64", "cpu32"], samples=2000)
    assert [row["tolerance"] for row in rows] == ["abs 1e-30"] * 2
    exact, float32 = rows
    assert exact["pass"] is True
    assert float32["pass"] is False and float32["over_tolerance"] > 0
    assert float32["worst_reason"] == "over tolerance" and float32["worst_index"] is not None


def test_several_functions_one_backend():
    rows = criminowl.check(["safelength", "safesmoothstep", "safelength"], backends="cpu32", samples=500)
    assert [(row["function"], row["backend"]) for row in rows] == [("safelength", "cpu32"),
                                                                    ("safesmoothstep", "cpu32")]
    assert all(row["pass"] for row in rows)


@pytest.mark.parametrize("text", ["ulp", "ulp:", "abs:-1", "foo:1", "ulp:4,,abs:1", "ulp:4,ulp:2", ""])
def test_a_bad_tolerance_is_a_value_error_naming_it(text):
    with pytest.raises(ValueError, match="tolerance"):
        criminowl.check("safelength", tolerance=text, backends=["cpu32"], samples=10)


def test_user_source_against_expected_values(data, rng):
    inputs, expected = ring_inputs(rng, 5000)
    rows = criminowl.check("ring", inputs, expected, tolerance=RING_TOLERANCE, source=data / "ring.glsl")
    assert [row["backend"] for row in rows] == ["gl", "gl-frag"]  # no mirror: the GPU backends
    for row in rows:
        assert row["pass"] is True and row["reference"] == "expected"
        assert row["samples"] == row["checked"] == 5000
        assert row["tolerance"] == "4 ulp | abs 2e-06"


def test_a_wrong_expected_value_fails_at_its_row(data, rng):
    inputs, expected = ring_inputs(rng, 5000)
    expected[1234] += 0.5
    rows = criminowl.check("ring", inputs, expected, tolerance=RING_TOLERANCE, source=data / "ring.glsl")
    for row in rows:
        assert row["pass"] is False and row["over_tolerance"] == 1
        assert row["worst_index"] == 1234 and row["worst_reason"] == "over tolerance"
        assert row["worst_reference"] == expected[1234]
        assert abs(row["worst_value"] - (expected[1234] - 0.5)) < 1e-5
        assert f"r={float(inputs['r'][1234]):.9g}" in row["worst_input"]  # as the table prints it


def test_a_vector_result_against_expected_values(data, rng):
    p = rng.uniform(-10.0, 10.0, (1000, 3)).astype(np.float32)
    s = rng.uniform(-2.0, 2.0, 1000).astype(np.float32)
    expected = p.astype(np.float64) * s.astype(np.float64)[:, None]
    rows = criminowl.check("scale", {"p": p, "s": s}, expected, tolerance="ulp:0.5", source=data / "scale.glsl")
    assert all(row["pass"] for row in rows) and len(rows) == 2
    with pytest.raises(ValueError, match=r"returns a vec3: expected must have shape \(N, 3\), got \(1000,\)"):
        criminowl.check("scale", {"p": p, "s": s}, expected[:, 0], tolerance="ulp:1", source=data / "scale.glsl")


def test_expected_of_the_wrong_length_is_refused(data, rng):
    inputs, expected = ring_inputs(rng, 100)
    with pytest.raises(ValueError, match="expected has 99 rows, the inputs have 100"):
        criminowl.check("ring", inputs, expected[:99], tolerance=RING_TOLERANCE, source=data / "ring.glsl")


def test_a_library_function_against_expected_values_keeps_its_tolerance(rng):
    p = rng.uniform(-4.0, 4.0, (3000, 2)).astype(np.float32)
    p64 = p.astype(np.float64)
    rows = criminowl.check("safelength", {"p": p}, np.hypot(p64[:, 0], p64[:, 1]))
    assert [row["backend"] for row in rows] == ["cpu64", "cpu32", "gl", "gl-frag"]
    assert all(row["pass"] and row["tolerance"] == "4 ulp" and row["reference"] == "expected" for row in rows)


def test_the_modes_refuse_what_they_cannot_do(data, rng):
    inputs, expected = ring_inputs(rng, 10)
    ring = data / "ring.glsl"
    with pytest.raises(ValueError, match="no registered tolerance"):
        criminowl.check("ring", inputs, expected, source=ring)
    with pytest.raises(ValueError, match="no mirror to check against"):
        criminowl.check("ring", source=ring)
    with pytest.raises(ValueError, match="inputs= needs expected="):
        criminowl.check("safelength", {"p": [[1.0, 2.0]]})
    with pytest.raises(ValueError, match="expected= needs inputs="):
        criminowl.check("safelength", expected=[1.0])
    with pytest.raises(ValueError, match="not on cpu32"):
        criminowl.check("ring", inputs, expected, tolerance="abs:1", backends=["gl", "cpu32"], source=ring)
    with pytest.raises(ValueError, match='unknown backend "metal"'):
        criminowl.check("safelength", backends=["metal"], samples=10)
    with pytest.raises(ValueError, match='unknown function "nope"'):
        criminowl.check("nope", samples=10)


def test_a_library_function_against_its_derived_envelope():
    rows = criminowl.check("smoothpulse", samples=2000, backends=["cpu32", "gl"], tolerance="derived")
    assert [row["backend"] for row in rows] == ["cpu32", "gl"]
    for row in rows:
        assert row["tolerance"] == "derived"
        assert row["pass"] and row["outside_envelope"] == 0
        # the envelope of a few roundings of values in [0, 1]: wider than nothing, narrower than 1e-5
        assert 0 < row["derived_max_width"] < 1e-5
        assert row["derived_median_width"] <= row["derived_max_width"]
        assert row["undecided"] >= 0 and row["ill_conditioned"] >= 0
        # what makes the widest envelope: shares of its width by allowance class, none of them trigonometry
        assert row["widest_cause"] and all(0 < share <= 1 for share in row["widest_cause"].values())
        assert not any("sin/cos" in what for what in row["widest_cause"])
    # without it, the derived figures are None
    plain = criminowl.check("smoothpulse", samples=500, backends=["cpu32"])[0]
    assert plain["tightness"] is None and plain["derived_max_width"] is None and plain["widest_cause"] is None


def test_a_tolerance_widened_at_decisions_counts_its_samples():
    # turbulenced's gradient may jump next to an octave's zero surface: those samples are widened
    # and counted (0.7% of the random ones; the grid's corners lie on lattice points, where the first
    # octave's noise is 0); without the widening the figures are None
    row = criminowl.check("turbulenced", samples=20000, backends=["cpu32"])[0]
    assert row["tolerance"].endswith("+ decisions") and row["pass"]
    assert 0 < row["widened"] < row["checked"] // 20 and 0 <= row["widened_needed"] <= row["widened"]
    plain = criminowl.check("fbmd", samples=500, backends=["cpu32"])[0]
    assert plain["widened"] is None and plain["widened_needed"] is None
