#!/usr/bin/env python3
"""Restart-with-impact study: from one state with the projectile buried, do the engines brake it alike?

Runs state.toml (the YADE-matched cone) in one engine to t = 1.0 ms, writes its grains (velocities
and spins included) as a bed file (statebed.py), and continues them in the native engine, LIGGGHTS
and YADE with the projectile where the state run left it (`impact.tip_height`) at its speed then,
all contacts fresh, for WINDOW seconds. It prints the projectile's speed every 0.1 ms in each engine
and the speed each takes off the cone over the window. If an engine brakes the cone differently
from the same state, the cause is in what acts at that instant (the grain–facet contacts); if not,
it is in the history before it (the springs, the bed's state).

Usage (from the repository root; liggghts and yade on PATH):
    cargo build --release
    python3 cases/diagnostics/restart-impact/run.py [OUT_DIR] [--window SECONDS] [--engines a,b,c]
        [--state-engine native|liggghts|yade]

OUT_DIR defaults to /tmp/ejecta-restart-impact, WINDOW to 1.0e-3 s, the engines to all three.
--state-engine runs state.toml in that engine instead of the native one (its grains and projectile
at 1.0 ms become the restart state), to tell whether what differs is in the grains' state or in the
contacts' springs. See docs/diagnostics.md.
"""
import csv, os, subprocess, sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(here))
from statebed import write_state_bed
args = [a for a in sys.argv[1:]]
def opt(name, default):
    if name in args:
        i = args.index(name)
        v = args[i + 1]
        del args[i:i + 2]
        return v
    return default
window = float(opt('--window', '1.0e-3'))
engines = opt('--engines', 'native,liggghts,yade').split(',')
state_engine = opt('--state-engine', 'native')
out = args[0] if args else '/tmp/ejecta-restart-impact'
exe = os.path.join('target', 'release', 'ejecta')
os.makedirs(out, exist_ok=True)

def run(*a):
    subprocess.run([exe, *a], check=True)

state = os.path.join(out, 'state')
run('run', os.path.join(here, 'state.toml'), '--engine', state_engine, '--out', state, '--threads', '1', '--quiet')
series = list(csv.DictReader(open(os.path.join(state, 'series.csv'))))
last = series[-1]
t0, tip, vz = float(last['t_s']), float(last['tip_z_m']), float(last['vz_m_s'])
print('restart state: ' + state_engine + ' at t = %.6f s, tip at %.6f m, v_z = %.4f m/s, depth %.3f mm'
      % (t0, tip, vz, float(last['depth_mm'])))
bed = write_state_bed(state, out, 'diagnostic: the ' + state_engine + ' state of diag-impact-state-1ms at t = 1 ms, not a prepared bed')

step = open(os.path.join(here, 'state.toml')).read()
step = step.replace('name = "diag-impact-state-1ms"', 'name = "diag-impact-step"')
step = step.replace('speed = 11.0            # m/s',
                    'speed = %r  # m/s: the state run\'s at t = 1 ms\ntip_height = %r  # m' % (-vz, tip))
step = step.replace('max_time = 1.0e-3       # s', 'max_time = %r # s' % window)
step_path = os.path.join(out, 'step.toml')
open(step_path, 'w').write(step)

rows = {}
for e in engines:
    d = os.path.join(out, 'step-' + e)
    run('run', step_path, '--engine', e, '--bed', bed, '--out', d, '--threads', '1', '--quiet')
    rows[e] = [(float(r['t_s']), float(r['vz_m_s'])) for r in csv.DictReader(open(os.path.join(d, 'series.csv')))]

def at(e, t):
    return min(rows[e], key=lambda r: abs(r[0] - t))

print('time after restart (ms) ' + ' '.join('%10s' % e for e in engines) + '   (projectile v_z, m/s)')
k = 0
while k * 1e-4 <= window + 1e-9:
    t = k * 1e-4
    print('%23.2f ' % (t * 1e3) + ' '.join('%10.4f' % at(e, t)[1] for e in engines))
    k += 1
for w in sorted({min(5e-4, window), window}):
    print('speed taken off the cone in the first %.2f ms: ' % (w * 1e3)
          + ', '.join('%s %.4f m/s' % (e, at(e, w)[1] - at(e, 0.0)[1]) for e in engines))
