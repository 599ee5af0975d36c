#!/usr/bin/env python3
"""Trials of the default shot `track_run` (shots/track_run.yaml) with run.yaml constants
overridden, at nudged speeds, optionally ending in a stop: how docs/running.md measures the
track (rounds 13-20). Each trial is the shot itself, with three changes: no props (the track
mesh is only rendered, and loading it costs time), the speed asked for, and what the options
below change. Without --stop-at the trial does not stop: its path runs on to x 0, as rounds
13-19 measured the run. It runs in a private project root (tune.make_root) and leaves its
files in the printed directory.

Per trial it prints how long it ran without a fall, where the centre of mass ended, the worst
distance from the lane line after 3 s (the acceptance test's measure,
RunAcceptance.DefaultShotTrackRunRunsTheCurveAndStops) and that distance's worst per 5 s; with --stop-at,
also when the stand behaviour took over and the fastest COM speed over the last 3 s.

usage: track.py [--speeds 3.96,3.98,4.00,4.02,4.04] [--jobs 2] [--seconds 50]
                [--stop-at X] [--slow SPEED@TIME] [key=value ...]
  --stop-at X     the path ends at x = X m on the back straight (y 73.6) with stop_at_end: true
                  (the shot's own: 25, since round 20)
  --slow V@T      a speed key to V m/s at T s (2 s ramp), e.g. 3@40
  key=value       run.yaml constants (vSPEED:KEY for a by_speed entry's, as in tune.py), or
                  stand.yaml's as stand.KEY
env: RUNYAML (assets/behaviours/run.yaml), EXE (build-run/bin/athletics)
"""
import argparse, csv, io, math, os, re, subprocess, sys, tempfile
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import tune

# shots/track_run.yaml's path (lane 1) and its corner radius
LANE = [[62, -0.6], [121.49, -0.6], [121.49, 73.6], [0, 73.6]]
CORNER_RADIUS = 37.1


def shot_text(speed, seconds, stop_at, slow):
    """The shot's YAML for one trial (the source shot with the options' changes)."""
    text = open(os.path.join(tune.ROOT, 'shots', 'track_run.yaml')).read()
    lines = [l for l in text.split('\n') if 'track.obj' not in l and not l.strip().startswith('props:')]
    text = '\n'.join(lines)

    def replace(old, new):
        nonlocal text
        if old not in text: sys.exit('track.py: shots/track_run.yaml no longer has %r' % old)
        text = text.replace(old, new)
    text = re.sub(r'frames: \[1, \d+\]', 'frames: [1, %d]' % round(seconds * 24), text, count=1)
    key = '      - {time: 0.0, speed: %g, ramp: 0}' % speed
    if slow: key += '\n      - {time: %g, speed: %g, ramp: 2}' % (slow[1], slow[0])
    replace('      - {time: 0.0, speed: 4.0, ramp: 0}', key)
    # The shot stops at x 25 (round 20); without --stop-at the trial runs on down the whole back
    # straight without a stop, as rounds 13-19 measured the run.
    replace('[121.49, 73.6], [25, 73.6]]', '[121.49, 73.6], [%g, 73.6]]' % (stop_at if stop_at is not None else 0))
    if stop_at is None: replace('stop_at_end: true', 'stop_at_end: false')
    return text


def trial(exe, run_yaml, stand_yaml, speed, a):
    tmp = tempfile.mkdtemp(prefix='track_')
    root = tune.make_root(tmp, run_yaml, stand_yaml)
    open(os.path.join(tmp, 'shot.yaml'), 'w').write(shot_text(speed, a.seconds, a.stop_at, a.slow))
    sim, cache = tune.simulate(exe, tmp, root, os.path.join(tmp, 'shot.yaml'))
    if cache is None:
        return '%s %.2f m/s: no cache (%s)' % (tmp, speed, sim.stderr.strip().split('\n')[-1])
    out = subprocess.run([exe, 'inspect', cache, '--csv', 'actors/man/com', 'actors/man/com_velocity'], capture_output=True, text=True, check=True).stdout
    rows = [[float(x) for x in r] for r in list(csv.reader(io.StringIO(out)))[1:]]
    worst, per5 = 0.0, {}
    for t, x, y, *_ in rows:
        d = tune.path_distance(LANE, CORNER_RADIUS, x, y)
        per5[int(t // 5)] = max(per5.get(int(t // 5), 0.0), d)
        if t > 3.0: worst = max(worst, d)
    end = rows[-1]
    line = '%s %.2f m/s: %.2f s, end (%.1f, %.1f), worst %.2f m after 3 s' % (tmp, speed, end[0], end[1], end[2], worst)
    if a.stop_at is not None:
        stand = tune.stand_time(exe, cache)
        last3 = max(math.hypot(r[4], r[5]) for r in rows if r[0] >= end[0] - 3)
        line += ', stand from %s s, last 3 s fastest %.2f m/s' % ('%.4f' % stand if stand is not None else '-', last3)
    line += '\n    per 5 s: ' + ' '.join('%d:%.2f' % (5 * b, v) for b, v in sorted(per5.items()))
    if sim.returncode: line += '\n    ' + sim.stderr.strip().split('\n')[-1]
    return line


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--speeds', default='3.96,3.98,4.00,4.02,4.04')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--seconds', type=float, default=50.0)
    ap.add_argument('--stop-at', type=float, default=None)
    ap.add_argument('--slow', default='', help='SPEED@TIME')
    ap.add_argument('overrides', nargs='*')
    a = ap.parse_args()
    a.slow = tuple(float(x) for x in a.slow.split('@')) if a.slow else None
    text, stand_text = tune.apply_overrides(tune.read_yaml(os.environ.get('RUNYAML', os.path.join(tune.ROOT, 'assets/behaviours/run.yaml'))),
                                            a.overrides)
    exe = os.environ.get('EXE', os.path.join(tune.ROOT, 'build-run/bin/athletics'))
    print('track_run%s%s %s' % (' stop at x %g' % a.stop_at if a.stop_at is not None else '',
                                ' slowing to %g m/s at %g s' % a.slow if a.slow else '', ' '.join(a.overrides) or 'run.yaml'), flush=True)
    with ThreadPoolExecutor(a.jobs) as pool:
        for line in pool.map(lambda v: trial(exe, text, stand_text, v, a), [float(v) for v in a.speeds.split(',')]):
            print(line, flush=True)


if __name__ == '__main__':
    main()
