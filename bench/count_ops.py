"""Count the work in the compiled generated C and the hand-written C of bench/handwritten.c.

Run: ``.venv/bin/python bench/count_ops.py [--strip-null-checks]`` (needs cc
and objdump).  Compiles generated/slopesim_arm.c and bench/handwritten.c with
``-O3`` into a temporary folder and prints, per function, the libm calls
(sincos / sin / cos), double multiplies, adds/subtracts, divisions,
conditional branches and instructions of the object code: docs/PERFORMANCE.md
uses it to show where the generated code does more work than the hand-written.

``--strip-null-checks`` also compiles a copy of the generated file without
CasADi's per-input NULL tests (``arg[i]? arg[i][j] : 0``) and per-output
tests (``if (res[i]!=0)``), to show what they cost: with them, GCC fuses only
two of the three sin/cos pairs of G and D, h, G into sincos calls.
``--time`` (with ``--strip-null-checks``) also builds bench/c_loop.c against
the original and the stripped copy and prints their C-loop medians side by side.
Nothing in generated/ is changed.
"""

import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

from slopesim.generated import c_include_dirs, c_library_sources

ROOT = Path(__file__).resolve().parent.parent
GENERATED_FUNCS = ("slopesim_cg_gravity_torque", "slopesim_cg_gravity_swing_from_pitch_roll",
                   "slopesim_cg_all_terms", "slopesim_cg_forward_dynamics")
HAND_FUNCS = ("hw_gravity_torque", "hw_gravity_update", "hw_all_terms", "hw_forward_dynamics")
COLUMNS = ("sincos", "sin", "cos", "mul", "add/sub", "div", "branches", "instructions")


def functions(obj):
    """{function name: list of instruction lines and 'CALL <symbol>' entries} from objdump."""
    text = subprocess.run(["objdump", "-dr", "--no-show-raw-insn", str(obj)], capture_output=True,
                          text=True, check=True).stdout
    out, cur = {}, None
    for line in text.splitlines():
        m = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
        if m:
            cur = out.setdefault(m.group(1), [])
        elif cur is not None and "R_X86_64_PLT32" in line:
            cur.append("CALL " + line.split()[-1].split("-")[0])
        elif cur is not None and "R_X86_64" in line:
            continue
        elif cur is not None and re.match(r"^\s+[0-9a-f]+:\s", line):
            cur.append(line)
    return out


def count(lines):
    c = dict.fromkeys(COLUMNS, 0)
    for line in lines:
        if line.startswith("CALL "):
            sym = line[5:]
            if sym in ("sincos", "sin", "cos"):
                c[sym] += 1
            continue
        c["instructions"] += 1
        ins = line.split(":", 1)[1].split()[0]
        if re.match(r"v?mul[sp]d", ins):
            c["mul"] += 1
        elif re.match(r"v?(add|sub)[sp]d", ins):
            c["add/sub"] += 1
        elif re.match(r"v?div[sp]d", ins):
            c["div"] += 1
        elif re.match(r"j[a-z]+$", ins) and ins != "jmp":
            c["branches"] += 1
    return c


def compile_obj(src, out, cc, include):
    subprocess.run([*shlex.split(cc), "-std=c99", "-O3", "-c", f"-I{include}", str(src), "-o", str(out)],
                   check=True)
    return out


def strip_null_checks(text):
    text = re.sub(r"arg\[(\d+)\]\? (arg\[\d+\]\[\d+\]) : 0", r"\2", text)
    return re.sub(r"if \(res\[(\d+)\]!=0\) ", "", text)


def time_variants(tmp, cc, stripped_src):
    """C-loop medians (ns) of the harness built on the original and on the stripped generated C."""
    gen, bench = ROOT / "generated", ROOT / "bench"
    out = {}
    for label, arm_c in (("original", gen / "slopesim_arm.c"), ("NULL tests stripped", stripped_src)):
        exe = tmp / f"c_loop_{len(out)}"
        others = [str(f) for f in c_library_sources() if f.name != "slopesim_arm.c"]
        subprocess.run([*shlex.split(cc), "-std=c99", "-O3", *(f"-I{d}" for d in c_include_dirs()),
                        str(bench / "c_loop.c"), str(bench / "handwritten.c"), str(arm_c), *others,
                        "-lm", "-o", str(exe)], check=True)
        lines = subprocess.run([str(exe), "--rounds", "11", "--calls", "100000"], capture_output=True,
                               text=True, check=True).stdout.splitlines()
        out[label] = {(r["operation"], r["path"]): r["median_ns"]
                      for r in map(json.loads, lines) if "meta" not in r}
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--strip-null-checks", action="store_true",
                    help="also count a copy of the generated code without CasADi's NULL tests")
    ap.add_argument("--time", action="store_true",
                    help="with --strip-null-checks: also time both in the C loop harness")
    args = ap.parse_args(argv)
    cc = os.environ.get("CC", "cc")
    gen = ROOT / "generated"
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        g = functions(compile_obj(gen / "slopesim_arm.c", tmp / "arm.o", cc, gen))
        h = functions(compile_obj(ROOT / "bench" / "handwritten.c", tmp / "hw.o", cc, gen))
        rows += [(f, count(g[f])) for f in GENERATED_FUNCS]
        rows += [(f, count(h[f])) for f in HAND_FUNCS]
        if args.strip_null_checks:
            src = tmp / "arm_stripped.c"
            src.write_text(strip_null_checks((gen / "slopesim_arm.c").read_text()))
            s = functions(compile_obj(src, tmp / "arm_stripped.o", cc, gen))
            rows += [(f + " (NULL tests stripped)", count(s[f])) for f in GENERATED_FUNCS]
            timing = time_variants(tmp, cc, src) if args.time else None
    print("| function | " + " | ".join(COLUMNS) + " |")
    print("|---|" + "---:|" * len(COLUMNS))
    for name, c in rows:
        print(f"| {name} | " + " | ".join(str(c[k]) for k in COLUMNS) + " |")
    if args.strip_null_checks and args.time:
        a, b = timing["original"], timing["NULL tests stripped"]
        print("\n| operation | path | original [ns] | NULL tests stripped [ns] | hand-written [ns] |")
        print("|---|---|---:|---:|---:|")
        for (op, path), v in a.items():
            if path in ("c_loop", "c_loop_raw"):
                hw = a.get((op, "c_handwritten"))
                print(f"| {op} | {path} | {v:.1f} | {b[op, path]:.1f} | {hw:.1f} |" if hw else
                      f"| {op} | {path} | {v:.1f} | {b[op, path]:.1f} | - |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
