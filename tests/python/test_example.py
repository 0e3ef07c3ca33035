"""examples/user-shader/python_example.py, run as the README shows it: from the repository root."""
import os
import subprocess
import sys


def test_the_readme_example_runs_and_passes(repo):
    result = subprocess.run([sys.executable, "examples/user-shader/python_example.py"], cwd=repo,
                            env=dict(os.environ), capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr
    lines = result.stdout.splitlines()
    assert [line.split()[0] for line in lines] == ["gl", "gl-frag"]
    assert all(line.endswith(": pass") for line in lines), result.stdout
