#!/usr/bin/env python3
"""How often a scenario holds when its start is nudged: one trial says little about this runner,
whose gait is chaotic (a rounding-level change can flip a 20 s run between holding and falling).
Runs tune.py's trial at start speeds BASE + d for d in DELTAS (the speed keys of TUNE_KEYS are
not moved) and prints how many ran to the end, each run's time and its mean forward speed from
TUNE_MEAN_FROM (tune.py's measure; 0 for a run that fell before it).

usage: ensemble.py KEYS_JSON SECONDS [key=value ...]
  KEYS_JSON  TUNE_KEYS, more speed keys [[time, speed, ramp], ...] ('[]' for a steady run)
  key=value  run.yaml constants changed (vSPEED:KEY for a by_speed entry's, as in tune.py;
             stand.KEY for stand.yaml's)
env: BASE (3) m/s, DELTAS (-0.02,-0.01,0,0.01,0.02), RUNYAML (assets/behaviours/run.yaml),
     EXE (build-run/bin/athletics), and tune.py's TUNE_* settings.
example (docs/running.md, round 7): BASE=4 ensemble.py '[[4, 3, 2]]' 14 speed_trail_max=0.1
At the ends of the run range keep BASE + d within 2.5-5 m/s (DELTAS=0,0.01,... at 2.5): `athletics
check` rejects a shot beyond it, and such a run shows as 0.00 s.
"""
import os, sys, tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tune

keys, seconds = sys.argv[1], float(sys.argv[2])
os.environ['TUNE_KEYS'] = keys
text = tune.read_yaml(os.environ.get('RUNYAML', os.path.join(tune.ROOT, 'assets/behaviours/run.yaml')))
text, stand_text = tune.apply_overrides(text, sys.argv[3:])  # KEY=VALUE, vSPEED:KEY=VALUE, stand.KEY=VALUE
deltas = [float(x) for x in os.environ.get('DELTAS', '-0.02,-0.01,0,0.01,0.02').split(',')]
base = float(os.environ.get('BASE', '3'))
exe = os.environ.get('EXE', os.path.join(tune.ROOT, 'build-run/bin/athletics'))
times, means = [], []
for d in deltas:
    result = tune.trial(exe, tempfile.mkdtemp(prefix='ensemble_'), text, base + d, seconds, stand_text)
    times.append(result[0])
    means.append(result[1])
end = int(seconds * 24 + 0.5) / 24  # the shot's last frame
held = sum(t >= end - 0.01 for t in times)
print('%s: holds %d/%d, times %s, mean %.2f s; mean vx from TUNE_MEAN_FROM %s' % (
    ' '.join(sys.argv[3:]) or 'run.yaml', held, len(times), ' '.join('%.2f' % t for t in times),
    sum(times) / len(times), ' '.join('%.2f' % m for m in means)), flush=True)
