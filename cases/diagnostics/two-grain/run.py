#!/usr/bin/env python3
"""Two-grain study of the tangential spring's frame: which native frame does YADE follow?

Runs case.toml (two grains, one rolling off the other, both contacts sticking, the upper grain
spinning at W rad/s about the vertical) natively with pkdgrav's spring frame (turned with the
normal and the mean spin) and LIGGGHTS' (projected onto the new tangent plane), and in YADE, from
the same two-grain bed. Prints grain 1's position (mm) and velocity (mm/s) at each snapshot per run,
and the largest difference of each native run from YADE in position (µm) and velocity (mm/s).
If YADE's ScGeom::rotate is pkdgrav's frame, the pkdgrav run should be the nearer one.

Usage (from the repository root; yade on PATH):
    cargo build --release
    python3 cases/diagnostics/two-grain/run.py [OUT_DIR] [--spin W] [--offset DX]
W in rad/s (default 5000), DX the upper grain's horizontal offset in m (default 5e-4); OUT_DIR
defaults to /tmp/ejecta-two-grain. See docs/diagnostics.md.
"""
import csv, hashlib, json, os, subprocess, sys

here = os.path.dirname(os.path.abspath(__file__))
args = sys.argv[1:]
def opt(name, default):
    if name in args:
        i = args.index(name)
        v = args[i + 1]
        del args[i:i + 2]
        return float(v)
    return default
spin = opt('--spin', 5000.0)
dx = opt('--offset', 5e-4)
out = args[0] if args else '/tmp/ejecta-two-grain'
exe = os.path.join('target', 'release', 'ejecta')
os.makedirs(out, exist_ok=True)

# The bed: grain 0 on the floor, grain 1 on it, both overlapping their support by 1.6 nm.
R, m = 0.0025, 0.000163
rows = ['id,x,y,z,vx,vy,vz,wx,wy,wz,radius,mass',
        '0,0.01,0.0,%r,0,0,0,0,0,0,%r,%r' % (R - 1.6e-9, R, m),
        '1,%r,0.0,%r,0,0,0,0,0,%r,%r,%r' % (0.01 + dx, R + (4 * R * R - dx * dx) ** 0.5 - 1.6e-9, spin, R, m)]
text = '\n'.join(rows) + '\n'
# The metadata of the case's own (cached) bed, with the two grains' content hash and count.
meta = json.loads(subprocess.run([exe, 'bed', os.path.join(here, 'case.toml'), '--json', '--quiet'],
                                 check=True, capture_output=True, text=True).stdout)
meta['content_hash'] = hashlib.sha256(text.encode()).hexdigest()
meta['n_grains'] = 2
meta.setdefault('notes', []).append('diagnostic: two grains (cases/diagnostics/two-grain), not a prepared bed')
bed = os.path.join(out, 'two.bed.csv')
open(bed, 'w').write(text)
json.dump(meta, open(os.path.join(out, 'two.bed.json'), 'w'), indent=1)

case = open(os.path.join(here, 'case.toml')).read()
runs = {}
for frame in ('pkdgrav', 'project'):
    path = os.path.join(out, frame + '.toml')
    open(path, 'w').write(case.replace('spring_frame = "pkdgrav"', 'spring_frame = "%s"' % frame))
    runs['native-' + frame] = (path, 'native')
runs['yade'] = (os.path.join(here, 'case.toml'), 'yade')
states = {}
for name, (path, engine) in runs.items():
    d = os.path.join(out, name)
    subprocess.run([exe, 'run', path, '--engine', engine, '--bed', bed, '--out', d, '--threads', '1', '--quiet'],
                   check=True, stdout=subprocess.DEVNULL)
    states[name] = {}
    for snap in ('t0.005000', 't0.010000', 't0.020000', 'final'):
        g = [r for r in csv.DictReader(open(os.path.join(d, 'snapshots', snap + '.csv'))) if r['id'] == '1'][0]
        states[name][snap] = [float(g[k]) for k in ('x', 'y', 'z', 'vx', 'vy', 'vz')]
print('grain 1, spin %.0f rad/s, offset %.2f mm: x y z (mm), vx vy vz (mm/s)' % (spin, dx * 1e3))
for snap in states['yade']:
    for name in runs:
        s = states[name][snap]
        print('%-10s %-15s' % (snap, name) + ''.join('%12.5f' % (v * 1e3) for v in s))
for name in ('native-pkdgrav', 'native-project'):
    dp = max(max(abs(a - b) for a, b in zip(states[name][s][:3], states['yade'][s][:3])) for s in states['yade'])
    dv = max(max(abs(a - b) for a, b in zip(states[name][s][3:], states['yade'][s][3:])) for s in states['yade'])
    print('%s vs yade: largest position difference %.4f µm, velocity %.4f mm/s' % (name, dp * 1e6, dv * 1e3))
