#!/usr/bin/env python3
"""Restart study: do the three engines' grain–grain and grain–wall laws agree on the same state?

Runs at5ms.toml natively to t = 5 ms, writes its final grains as a bed file (statebed.py: the CI
bed's metadata with the content hash of the new CSV), continues them for 200 steps (step.toml) in
the native engine, LIGGGHTS and YADE with the projectile parked above the bed, and prints, for each
pair of engines, the RMS difference of the change of every grain's velocity and spin as a share of
the native change.

Usage (from the repository root; liggghts and yade on PATH):
    cargo build --release
    python3 cases/diagnostics/restart/run.py [OUT_DIR] [--steps-case FILE]
OUT_DIR defaults to /tmp/ejecta-restart; --steps-case replaces step.toml. See docs/diagnostics.md.
"""
import csv, math, os, subprocess, sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(here))
from statebed import write_state_bed
out = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith('--') else '/tmp/ejecta-restart'
step_case = os.path.join(here, 'step.toml')
if '--steps-case' in sys.argv:
    step_case = sys.argv[sys.argv.index('--steps-case') + 1]
exe = os.path.join('target', 'release', 'ejecta')
os.makedirs(out, exist_ok=True)

def run(*args):
    subprocess.run([exe, *args], check=True)

state = os.path.join(out, 'at5ms')
run('run', os.path.join(here, 'at5ms.toml'), '--out', state, '--threads', '1', '--quiet')
bed = write_state_bed(state, out, 'diagnostic: the native state of diag-state-5ms at t = 5 ms, not a prepared bed')

engines = ('native', 'liggghts', 'yade')
for e in engines:
    run('run', step_case, '--engine', e, '--bed', bed, '--out', os.path.join(out, 'step-' + e), '--threads', '1', '--quiet')

def load(p):
    return {int(r['id']): [float(r[k]) for k in ('vx', 'vy', 'vz', 'wx', 'wy', 'wz')] for r in csv.DictReader(open(p))}

initial = load(bed)
final = {e: load(os.path.join(out, 'step-' + e, 'snapshots', 'final.csv')) for e in engines}
ids = sorted(set(initial).intersection(*[set(f) for f in final.values()]))
print('grains', len(ids))
for label, sl in (('velocity', slice(0, 3)), ('spin', slice(3, 6))):
    change = {e: {i: [a - b for a, b in zip(final[e][i][sl], initial[i][sl])] for i in ids} for e in engines}
    rms = lambda f: math.sqrt(sum(f(i) for i in ids) / len(ids))
    native = rms(lambda i: sum(x * x for x in change['native'][i]))
    for a, b in (('liggghts', 'native'), ('yade', 'native'), ('yade', 'liggghts')):
        d = rms(lambda i: sum((x - y) ** 2 for x, y in zip(change[a][i], change[b][i])))
        print('%-8s %-8s - %-8s RMS difference of the change %.4g = %.1f %% of the native change (%.4g)'
              % (label, a, b, d, 100 * d / native, native))
