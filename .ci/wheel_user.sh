# Run by check_wheel.sh as a new user: outside the clone, no C compiler, read-only HOME.
set -eu
say() { echo "check-wheel (user): $*"; }
if command -v cc > /dev/null || command -v gcc > /dev/null || [ -n "${CC:-}" ]; then
  say "FAILED: a C compiler is reachable"; exit 1
fi
slopesim --version
slopesim eval --backend c --q=35,-50,10 --qd=0.1,-0.05,0.02 --pitch 10 --json > eval.json
python -c "
import json; d = json.load(open('eval.json')); assert abs(d['G'][0] - 1807.9358) < 1e-3, d['G']
print('check-wheel (user): slopesim eval --backend c: G =', [round(v, 3) for v in d['G']])"
python -c "
import numpy as np, slopesim
from slopesim import FastArm
assert 'site-packages' in slopesim.__file__, slopesim.__file__
G = FastArm().gravity_update(np.radians([35.0, -50.0, 10.0]), np.radians(10.0), 0.0)
assert abs(G[0] - 1807.9358) < 1e-3, G
print('check-wheel (user): FastArm.gravity_update:', G.round(3), 'from', slopesim.__file__)"
slopesim eval --model swing --q=30,35,-50,10 --pitch 10 --roll 5 --base-omega=0,0.1,0 --json > eval_swing.json
python -c "
import json; d = json.load(open('eval_swing.json')); assert len(d['tau']) == 4 and len(d['D']) == 4, d
print('check-wheel (user): slopesim eval --model swing: tau =', [round(v, 3) for v in d['tau']])"
slopesim traverse --quick --out traverse > traverse.log
grep -q "p95 > 0.5 cm" traverse/summary.md && test -s traverse/map.png && say "slopesim traverse --quick: ok"
slopesim mc --n 1000 > mc.json
grep -q '"tip_cm"' mc.json && say "slopesim mc --n 1000: ok"
slopesim c-sources --copy csrc > /dev/null
python -c "
import pathlib, slopesim
files = slopesim.c_library_files()
got = sorted(p.name for p in pathlib.Path('csrc').iterdir())
assert got == sorted(f.name for f in files) and all(f.stat().st_size for f in files), got
print('check-wheel (user): slopesim c-sources --copy: the', len(files), 'files of the C library')"
slopesim reproduce --quick --out results > reproduce.log
python - <<'PY'
# tables.md has the paper column filled for every key of the shipped paper values
from slopesim.paper.reproduce import flat_values, paper_values
paper, source = paper_values()
rows = {}
for line in open("results/tables.md"):
    if line.startswith("| table"):
        cells = [c.strip() for c in line.split("|")]
        rows[cells[1]] = cells[3]
n = 0
for key, v in flat_values(paper):
    for label in ([f"{key}[{j}]" for j in range(len(v))] if isinstance(v, list) else [key]):
        assert rows.get(label) not in (None, "", "–"), f"tables.md: no paper value for {label}"
        n += 1
print(f"check-wheel (user): slopesim reproduce --quick: tables.md has the paper column for all {n} values ({source})")
PY
for ex in "$SLOPESIM_EXAMPLES"/*.py; do
  python "$ex" > "example.log" || { cat example.log; say "FAILED: $ex"; exit 1; }
  say "example $(basename "$ex"): ok ($(tail -n 1 example.log | cut -c1-90))"
done
