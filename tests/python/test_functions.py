"""criminowl.functions(), backends() and the module's face."""
import criminowl


def test_functions_lists_safelength_with_its_columns():
    by_name = {f["name"]: f for f in criminowl.functions()}
    spec = by_name["safelength"]
    assert spec["inputs"] == ["p.x", "p.y"]
    assert spec["outputs"] == ["out"]
    assert "overflow" in spec["summary"]
    assert spec["tolerance"] == "4 ulp"


def test_functions_lists_vector_results_and_each_name_once():
    functions = criminowl.functions()
    names = [f["name"] for f in functions]
    assert len(names) == len(set(names)) > 20
    by_name = {f["name"]: f for f in functions}
    assert by_name["safenormalize"]["inputs"] == ["v.x", "v.y", "v.z"]
    assert by_name["safenormalize"]["outputs"] == ["out.x", "out.y", "out.z"]
    for f in functions:
        assert set(f) == {"name", "inputs", "outputs", "summary", "tolerance"}
        assert f["inputs"] and f["outputs"], f["name"]


def test_backends_and_renderer():
    assert criminowl.backends() == ["cpu64", "cpu32", "gl", "gl-frag", "vk", "cpu16", "vk-f16"]
    assert " | Vulkan 1." in criminowl.vulkan()
    # One line: "<renderer> | <version> | <platform>" (llvmpipe through EGL in CI).
    assert criminowl.renderer().count(" | ") == 2


def test_shader_error_is_a_runtime_error():
    assert issubclass(criminowl.ShaderError, RuntimeError)
    assert criminowl.__version__.count(".") == 2
