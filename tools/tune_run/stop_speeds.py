#!/usr/bin/env python3
"""Stops from a running start at several speeds: how docs/running.md (round 20) measured the
stop's approach (run.yaml stop_approach_speed). Each trial: a running start at SPEED along a
straight path of --length m with stop_at_end: true, --seconds long (tune.py's trial shot, on
the track's ground as shots/track_run.yaml), in a private project root (tune.make_root) whose
files stay in the printed directory.

Per trial it prints whether the runner stands (the stand behaviour took over and the COM is
slower than 0.1 m/s over the last 3 s), keeps moving, or falls, when, and when the stand took
over ("-": never; a fall without it is a fall while running or braking).

usage: stop_speeds.py SPEED... [--length 100] [--seconds 40] [--jobs 2] [key=value ...]
  key=value  run.yaml constants (vSPEED:KEY for a by_speed entry's), or stand.yaml's as stand.KEY
env: RUNYAML (assets/behaviours/run.yaml), EXE (build-run/bin/athletics)
"""
import argparse, csv, io, math, os, subprocess, sys, tempfile
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import tune

def trial(exe, run_text, stand_text, speed, a):
    tmp = tempfile.mkdtemp(prefix='stop_speeds_')
    root = tune.make_root(tmp, run_text, stand_text)
    shot = os.path.join(tmp, 'shot.yaml')
    open(shot, 'w').write(tune.shot_text(speed, a.seconds))
    sim, cache = tune.simulate(exe, tmp, root, shot)
    if cache is None:
        return '%g m/s: no cache (%s)' % (speed, sim.stderr.strip().split('\n')[-1])
    stand = tune.stand_time(exe, cache)
    out = subprocess.run([exe, 'inspect', cache, '--csv', 'actors/man/com_velocity'], capture_output=True, text=True, check=True).stdout
    rows = [[float(x) for x in r] for r in list(csv.reader(io.StringIO(out)))[1:]]
    end = rows[-1][0]
    fastest = max(math.hypot(r[1], r[2]) for r in rows if r[0] >= end - 3)
    outcome = 'falls' if sim.returncode else 'stands' if stand is not None and fastest < 0.1 else 'moving'
    return '%g m/s: %s at %.2f s, stand from %s s, last 3 s fastest %.2f m/s  %s' % (
        speed, outcome, end, '%.4f' % stand if stand is not None else '-', fastest, tmp)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('speeds', nargs='+', help='SPEED... then key=value overrides')
    ap.add_argument('--length', type=float, default=100.0)
    ap.add_argument('--seconds', type=float, default=40.0)
    ap.add_argument('--jobs', type=int, default=2)
    a = ap.parse_args()
    speeds = [float(s) for s in a.speeds if '=' not in s]
    overrides = [s for s in a.speeds if '=' in s]
    run_text, stand_text = tune.apply_overrides(tune.read_yaml(os.environ.get('RUNYAML', os.path.join(tune.ROOT, 'assets/behaviours/run.yaml'))),
                                                overrides)
    exe = os.environ.get('EXE', os.path.join(tune.ROOT, 'build-run/bin/athletics'))
    os.environ.update(TUNE_PATH='[[0, 0], [%g, 0]]' % a.length, TUNE_STOP_AT_END='1')  # tune.py's shot, on the track's ground
    print('stops at the end of a %g m straight path, %s' % (a.length, ' '.join(overrides) or 'run.yaml'), flush=True)
    with ThreadPoolExecutor(a.jobs) as pool:
        for line in pool.map(lambda v: trial(exe, run_text, stand_text, v, a), speeds):
            print(line, flush=True)


if __name__ == '__main__':
    main()
