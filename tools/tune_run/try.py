#!/usr/bin/env python3
"""One trial of the runner with some constants overridden (the tune.py machinery): prints the
time without a fall and the mean vx after 1 s; --steps also the per-stance table (steps.py).
usage: try.py SPEED SECONDS [key=value ...] [stand.key=value ...] [--steps]
(key: run.yaml's; stand.key: stand.yaml's)
The trial's files (shot, run.yaml, cache c.h5 or the failed run f.h5) stay in the printed directory.
env: RUNYAML (the run.yaml to start from), EXE (the athletics binary), and tune.py's TUNE_* settings."""
import os, subprocess, sys, tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tune

args = [a for a in sys.argv[1:] if not a.startswith('--')]
speed, seconds = float(args[0]), float(args[1])
text, stand_text = tune.apply_overrides(tune.read_yaml(os.environ.get('RUNYAML', os.path.join(tune.ROOT, 'assets/behaviours/run.yaml'))), args[2:])
tmp = tempfile.mkdtemp(prefix='try_run_')
exe = os.environ.get('EXE', os.path.join(tune.ROOT, 'build-run/bin/athletics'))
result = tune.trial(exe, tmp, text, speed, seconds, stand_text)
if len(result) == 3:  # TUNE_STOP: time, mean |vx| over the last 2 s, ended in 'stand'
    print(f'{" ".join(args[2:])}: time {result[0]:.2f} s, mean |vx| over the last 2 s {result[1]:.2f}, stand {result[2]:.0f}', flush=True)
else:
    print(f'{" ".join(args[2:])}: time {result[0]:.2f} s, mean vx after 1 s {result[1]:.2f}', flush=True)
print(f'files: {tmp}', flush=True)
if '--steps' in sys.argv:
    out = os.path.join(tmp, 'c.h5') if os.path.exists(os.path.join(tmp, 'c.h5')) else os.path.join(tmp, 'f.h5')
    subprocess.run([sys.executable, os.path.join(tune.ROOT, 'tools/tune_run/steps.py'), out, exe])
