#!/usr/bin/env python3
"""One trial of the runner on the issue's turn (or any TUNE_PATH) with constants overridden:
prints the time without a fall and the worst distance off the path after 1 s (tune.py's
path_distance, the acceptance test's measure); --steps also a per-stance table of the turn
(stance leg, times, COM velocity heading, pelvis yaw and roll, the stance foot's offset from
the COM across the velocity, the distance off the path).
usage: turn.py SPEED SECONDS [key=value ...] [stand.key=value ...] [--steps]
The trial's files (shot, run.yaml, cache c.h5 or the failed run f.h5) stay in the printed directory.
env: TUNE_PATH ([[0,0],[20,0],[20,30]]), TUNE_CORNER (6), RUNYAML, EXE; BASE_DELTA (0): start speed offset
`athletics check` rejects the issue's turn (4^2/6 = 2.67 m/s^2 > kRunMaxLateralAcceleration, 0.5 m/s^2), so
the trial's actor says beyond_limits: true (TUNE_BEYOND_LIMITS, tune.py; before round 17, rounds 8 and 15
used a private build with that constant raised). The measure agrees with the acceptance test's, which
uses the same key: 5.35 s, 0.46 m with round 17's constants (docs/running.md)."""
import csv, io, json, math, os, subprocess, sys, tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
os.environ.setdefault('TUNE_PATH', '[[0, 0], [20, 0], [20, 30]]')
os.environ.setdefault('TUNE_CORNER', '6')
os.environ.setdefault('TUNE_BEYOND_LIMITS', '1')
import tune
from cache_events import touchdowns_and_liftoffs

args = [a for a in sys.argv[1:] if not a.startswith('--')]
speed, seconds = float(args[0]), float(args[1])
text = tune.read_yaml(os.environ.get('RUNYAML', os.path.join(tune.ROOT, 'assets/behaviours/run.yaml')))
text, stand_text = tune.apply_overrides(text, args[2:])  # KEY=VALUE, vSPEED:KEY=VALUE, stand.KEY=VALUE
tmp = tempfile.mkdtemp(prefix='turn_')
exe = os.environ.get('EXE', os.path.join(tune.ROOT, 'build-run/bin/athletics'))
tune.last_sideways_max = 0.0
result = tune.trial(exe, tmp, text, speed + float(os.environ.get('BASE_DELTA', '0')), seconds, stand_text)
print(f'{" ".join(args[2:]) or "run.yaml"}: time {result[0]:.2f} s, worst off the path {tune.last_sideways_max:.2f} m, mean {tune.last_sideways:.2f} m', flush=True)
print(f'files: {tmp}', flush=True)
if '--steps' in sys.argv:
    out = os.path.join(tmp, 'c.h5') if os.path.exists(os.path.join(tmp, 'c.h5')) else os.path.join(tmp, 'f.h5')
    chan = ['actors/man/com', 'actors/man/com_velocity', 'actors/man/bodies/pelvis/orientation',
            'actors/man/bodies/foot_l/position', 'actors/man/bodies/foot_r/position']
    rows = list(csv.reader(io.StringIO(subprocess.run([exe, 'inspect', out, '--csv'] + chan, capture_output=True, text=True, check=True).stdout)))
    col = {h.split('/')[-1]: i for i, h in enumerate(rows[0])}
    col.update({h: i for i, h in enumerate(rows[0])})
    data = [[float(x) for x in r] for r in rows[1:]]
    t = [r[0] for r in data]
    at = lambda time: min(range(len(t)), key=lambda i: abs(t[i] - time))
    td, lo = touchdowns_and_liftoffs(exe, out)
    pts = json.loads(os.environ['TUNE_PATH']); R = float(os.environ['TUNE_CORNER'])
    print('  leg   td     lo    ts  | velhd  yaw  roll_td roll_lo | footY_td (across vel, + left) | dvel_hd  v    | off path  comz')
    stances = [(0.0, lo[0] if lo else t[-1])] + [(d, next((l for l in lo if l > d), t[-1])) for d in td]
    for k, (d, l) in enumerate(stances):
        leg = 'l' if k % 2 == 0 else 'r'
        i, j = at(d), at(l)
        def att(r):
            w, x, y, z = (r[col['orientation.' + c]] for c in 'wxyz')
            yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
            roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
            return math.degrees(yaw), math.degrees(roll)
        vh = lambda r: math.degrees(math.atan2(r[col['com_velocity.y']], r[col['com_velocity.x']]))
        r = data[i]; h = math.atan2(r[col['com_velocity.y']], r[col['com_velocity.x']])
        fx = r[col['actors/man/bodies/foot_%s/position.x' % leg]] - r[col['com.x']]
        fy = r[col['actors/man/bodies/foot_%s/position.y' % leg]] - r[col['com.y']]
        across = -math.sin(h) * fx + math.cos(h) * fy
        v = math.hypot(r[col['com_velocity.x']], r[col['com_velocity.y']])
        print(f'  {leg}  {d:5.2f}  {l:5.2f} {l-d:5.3f} | {vh(r):5.1f} {att(r)[0]:5.1f} {att(r)[1]:6.1f} {att(data[j])[1]:6.1f} | {across:6.3f}'
              f'                        | {vh(data[j]) - vh(r):6.1f} {v:5.2f} | {tune.path_distance(pts, R, r[col["com.x"]], r[col["com.y"]]):6.2f}  {r[col["com.z"]]:5.3f}')
