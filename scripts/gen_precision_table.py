#!/usr/bin/env python3
"""Writes the README's summary of the two compiler paths, of half precision and of the derived
envelopes, from the recorded checks in bench/results/<machine>/: check_gl_vk.txt (`criminowl check
--backend gl --backend vk`, whose second table compares the two GPU paths), check_half.txt
(`criminowl check --backend cpu16 --backend vk-f16`), check_derived.csv (`criminowl check
--tolerance derived --backend gl --backend gl-frag`) and datasheet.csv (criminowl-bench: each hand
tolerance against its envelope, envelope_over_hand). A half row's verdict: `keeps` when it passes, `range` when its worst
failure is a NaN or Inf or a cpu64 value past half's 65504, `precision` otherwise (the datasheet's
half_verdict, bench/section_datasheet.cpp, by the same rule). The summary sits between the README's
`<!-- precision -->` and `<!-- /precision -->`. With --check it writes nothing and exits 1 when the
README differs (a ctest runs it).

Usage: scripts/gen_precision_table.py [--check]
"""
import csv
import pathlib
import re
import sys

from gen_functions import glsl_files
from readme_block import update

ROOT = pathlib.Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results" / "llvmpipe-llvm15"
# The goal for an envelope: its max width at most 10 times the observed max error.
TIGHT = 10
BEGIN, END = "<!-- precision -->", "<!-- /precision -->"


def fail(message):
    sys.exit(f"gen_precision_table.py: {message}")


def differential():
    """function -> (differing samples, max abs difference, beyond tolerance), from check_gl_vk.txt."""
    path = RESULTS / "check_gl_vk.txt"
    lines = path.read_text().splitlines()
    start = next((i for i, l in enumerate(lines) if l.startswith("GPU paths against each other")), None)
    if start is None:
        fail(f"{path}: no table of the GPU paths against each other")
    rows = {}
    for line in lines[start + 2:]:
        fields = line.split()
        if len(fields) < 9 or fields[1] != "gl/vk":
            break
        rows[fields[0]] = (int(fields[3]), float(fields[4]), int(fields[8]))
    if not rows:
        fail(f"{path}: the table of the GPU paths has no rows")
    samples = int(lines[start + 2].split()[2])
    return rows, samples


def half():
    """function -> {backend: verdict}, and the samples per function, from check_half.txt."""
    path = RESULTS / "check_half.txt"
    text = path.read_text()
    verdicts, samples = {}, {}
    for line in text.splitlines():
        fields = line.split()
        if len(fields) >= 10 and fields[1] in ("cpu16", "vk-f16") and fields[-1] in ("pass", "FAIL"):
            verdicts.setdefault(fields[0], {})[fields[1]] = "keeps" if fields[-1] == "pass" else None
            samples[fields[0]] = int(fields[2])
    for m in re.finditer(r"^  (\w+) on (cpu16|vk-f16): (.*?) at sample", text, re.M):
        name, backend, reason = m.groups()
        if verdicts.get(name, {}).get(backend, "keeps") is None:
            ranged = reason in ("NaN", "Inf") or "past half's" in reason
            verdicts[name][backend] = "range" if ranged else "precision"
    missing = [f"{n} on {b}" for n, v in verdicts.items() for b in ("cpu16", "vk-f16") if v.get(b) is None]
    if missing:
        fail(f"{path}: no failure note for {', '.join(missing)}")
    if not verdicts:
        fail(f"{path}: no cpu16 or vk-f16 rows")
    return verdicts, min(samples.values())


def derived():
    """function -> (passes on every backend, worst tightness, the widest envelope's first cause), and
    the samples per function, from check_derived.csv."""
    path = RESULTS / "check_derived.csv"
    rows = {}
    samples = None
    with path.open(newline="") as f:
        for r in csv.DictReader(f):
            if r["tightness"] == "" and r["derived_max_width"] == "":
                fail(f"{path}: {r['function']} on {r['backend']} has no derived figures (not --tolerance derived?)")
            tight = float(r["tightness"]) if r["tightness"] else 0.0
            cause = r["widest_cause"].split(", ")[0].rsplit(" ", 1)[0] if r["widest_cause"] else "-"
            passed, worst, first = rows.get(r["function"], (True, 0.0, cause))
            if tight > worst:
                first = cause
            rows[r["function"]] = (passed and r["pass"] == "pass", max(worst, tight), first)
            samples = int(r["samples"]) if samples is None else min(samples, int(r["samples"]))
    if not rows:
        fail(f"{path}: no rows")
    return rows, samples


def doc_envelopes():
    """function -> whether its GLSL doc block's `envelope:` field names it (the field that says its
    hand tolerance is tighter than the GLSL envelope), for every function a doc block's `name:` lists
    or its file defines."""
    defined = {}  # file -> the functions it defines (gen_functions.py's reading of the library)
    for name, file in glsl_files().items():
        defined.setdefault(file, set()).add(name)
    named = {}
    for path in sorted((ROOT / "glsl" / "criminowl").rglob("*.glsl")):
        text = path.read_text()
        block = text[:text.find("*/")] if text.startswith("/*") else ""
        listed = re.search(r"^name: (.*)$", block, re.M)
        if not listed:
            continue
        # the names the block lists and the functions the file defines
        names = {n.strip() for n in listed.group(1).split(",")}
        names |= defined.get(path.relative_to(ROOT).as_posix(), set())
        field = re.search(r"^envelope: (.*?)(?=^\S|\Z)", block, re.M | re.S)
        for name in sorted(names):
            named[name] = bool(field and re.search(rf"\b{re.escape(name)}\b", field.group(1)))
    return named


def hand_against_envelope():
    """The functions whose hand tolerance is tighter than the envelope, from datasheet.csv; each must
    say so in its doc block's `envelope:` field, and no other may."""
    path = RESULTS / "datasheet.csv"
    lines = [l for l in path.read_text().splitlines() if not l.startswith("#")]
    named = doc_envelopes()
    tighter, wrong = [], []
    for r in csv.DictReader(lines):
        if "envelope_over_hand" not in r:
            fail(f"{path}: no envelope_over_hand column (run criminowl-bench again)")
        is_tighter = r["hand_vs_derived"] == "tighter"
        if is_tighter:
            tighter.append(f"{r['function']} ({float(r['envelope_over_hand']):.3g})")
        doc_name = r["function"] if r["function"] in named else re.sub(r"Default$", "", r["function"])
        if named.get(doc_name, False) != is_tighter:
            wrong.append(f"{r['function']} ({'tighter' if is_tighter else 'not tighter'} in datasheet.csv, "
                         f"{'named' if named.get(doc_name) else 'not named'} in its doc block's envelope: field)")
    if wrong:
        fail("the GLSL doc blocks' envelope: fields disagree with datasheet.csv: " + "; ".join(wrong))
    return tighter


def count(n):
    for power, name in ((10**6, "e6"), (10**5, "e5")):
        if n >= power:
            return f"{n / power:.2g}{name}".replace(".0e", "e")
    return str(n)


def table():
    paths, path_samples = differential()
    verdicts, half_samples = half()
    total = len(paths)
    identical = [n for n, (d, _, _) in paths.items() if d == 0]
    differing = [f"{n} ({a:g})" for n, (d, a, b) in paths.items() if d > 0 and b == 0]
    beyond = [n for n, (_, _, b) in paths.items() if b > 0]
    both = lambda v: [n for n, k in verdicts.items() if k["cpu16"] == v and k["vk-f16"] == v]
    split = [f"{n} (cpu16 {k['cpu16']}, vk-f16 {k['vk-f16']})" for n, k in verdicts.items()
             if k["cpu16"] != k["vk-f16"]]
    rows = [
        (f"gl and vk bit-identical ({count(path_samples)} samples each)", f"{len(identical)} of {total}"),
        ("gl and vk differ, within the tolerance (largest abs difference)", f"{len(differing)}: " + ", ".join(differing)),
        ("gl and vk differ beyond the tolerance", ", ".join(beyond) if beyond else "none"),
        (f"half keeps 1/255 on cpu16 and vk-f16 ({count(half_samples)} samples)",
         f"{len(both('keeps'))}: " + ", ".join(both("keeps"))),
        ("half breaks by precision, on both", f"{len(both('precision'))}: " + ", ".join(both("precision"))),
        ("half breaks by range (inf, or past 65504), on both", f"{len(both('range'))}: " + ", ".join(both("range"))),
        ("the two half paths disagree", ", ".join(split) if split else "none"),
    ]
    envelopes, derived_samples = derived()
    outside = [n for n, (ok, _, _) in envelopes.items() if not ok]
    tight = [n for n, (_, t, _) in envelopes.items() if t <= TIGHT]
    rows.append((f"inside the derived GLSL envelope on gl and gl-frag ({count(derived_samples)} samples)",
                 f"{len(envelopes) - len(outside)} of {len(envelopes)}" + (": not " + ", ".join(outside) if outside else "")))
    rows.append((f"envelope within {TIGHT:g}x the observed error (tightness)", f"{len(tight)} of {len(envelopes)}"))
    causes = {}
    for n, (_, t, cause) in envelopes.items():
        if t > TIGHT:
            causes.setdefault(cause, []).append(f"{n} ({t:.3g})")
    for cause, names in sorted(causes.items(), key=lambda kv: -len(kv[1])):
        rows.append((f"wider, the widest envelope mostly from {cause}", f"{len(names)}: " + ", ".join(names)))
    tighter = hand_against_envelope()
    rows.append(("hand tolerance tighter than the envelope (a claim about llvmpipe; envelope over hand)",
                 f"{len(tighter)}: " + ", ".join(tighter) if tighter else "none"))
    out = [BEGIN,
           "<!-- Generated by scripts/gen_precision_table.py from bench/results/llvmpipe-llvm15/check_gl_vk.txt,"
           " check_half.txt, check_derived.csv and datasheet.csv; do not edit. -->",
           "| on lavapipe and llvmpipe | functions |", "|---|---|"]
    out += [f"| {a} | {b} |" for a, b in rows]
    out.append(END)
    return "\n".join(out)


def main():
    if sys.argv[1:] not in ([], ["--check"]):
        sys.exit(__doc__)
    return update(BEGIN, END, table(), sys.argv[1:] == ["--check"], "precision summary",
                  "scripts/gen_precision_table.py")


if __name__ == "__main__":
    sys.exit(main())
