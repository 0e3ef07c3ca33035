#!/usr/bin/env python3
"""Runs the README's "Testing your own shader function" examples exactly as they are written.

Each example is a fenced block preceded by a marker comment:
  <!-- readme-test: sh -->      run with bash -e; `build` is the build folder, `python3` this Python
  <!-- readme-test: python -->  run with this Python, PYTHONPATH at the build's python/ folder
  <!-- readme-test: file PATH --> the block's text must appear verbatim in PATH (a file that CI builds
                                   and runs: examples/downstream, through scripts/check_install.sh)
Each runs in a fresh folder where `examples` is the repository's and `build` the build folder (the
one holding --cli), as if from the repository root.

    run_readme_examples.py README.md --cli build/criminowl --python-dir build/python [--only sh|python|file]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

MARKER = re.compile(r"<!-- readme-test: (sh|python|file)(?: (\S+))? -->\s*\n```[a-z+]*\n(.*?)\n```", re.S)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("readme")
    parser.add_argument("--cli", required=True)
    parser.add_argument("--python-dir", required=True)
    parser.add_argument("--only", choices=["sh", "python", "file"])
    args = parser.parse_args()
    root = os.path.dirname(os.path.abspath(args.readme))
    with open(args.readme) as f:
        blocks = MARKER.findall(f.read())
    blocks = [b for b in blocks if args.only is None or b[0] == args.only]
    if not blocks:
        sys.exit(f"{args.readme}: no readme-test block{' of kind ' + args.only if args.only else ''}")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.abspath(args.python_dir) + os.pathsep + env.get("PYTHONPATH", "")
    # The README says `python3`: make it this interpreter (the one with numpy and the module's ABI).
    shim = tempfile.mkdtemp(prefix="criminowl-readme-bin-")
    os.symlink(sys.executable, os.path.join(shim, "python3"))
    env["PATH"] = shim + os.pathsep + env["PATH"]
    failures = 0
    for kind, path, text in blocks:
        title = text.splitlines()[0][:70]
        if kind == "file":
            with open(os.path.join(root, path)) as f:
                ok = text.strip() in f.read()
            print(f"{'ok  ' if ok else 'FAIL'} file {path}: {title}")
            failures += not ok
            continue
        with tempfile.TemporaryDirectory(prefix="criminowl-readme-") as work:
            os.symlink(os.path.join(root, "examples"), os.path.join(work, "examples"))
            os.symlink(os.path.dirname(os.path.abspath(args.cli)), os.path.join(work, "build"))
            command = ["bash", "-e", "-o", "pipefail", "-c", text] if kind == "sh" else [sys.executable, "-c", text]
            done = subprocess.run(command, cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  text=True, timeout=600)
        print(f"{'ok  ' if done.returncode == 0 else 'FAIL'} {kind}: {title}")
        print("    " + done.stdout.replace("\n", "\n    ").rstrip())
        failures += done.returncode != 0
    print(f"{len(blocks) - failures} of {len(blocks)} README examples ran as written")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
