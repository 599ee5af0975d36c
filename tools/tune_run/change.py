#!/usr/bin/env python3
"""The acceptance test's change of speed (RunAcceptance.SpeedChangeFromThreeToFourAndBack), at
nudged speeds, with run.yaml constants overridden: how docs/running.md measures 3 -> 4 -> 3
(round 15). A running start at 3 + d m/s, a 2 s ramp to TOP + d at 4 s and one back to 3 + d at
10 s (the whole scenario nudged by d, so no nudge crosses `athletics check`'s 1 m/s per key),
each through tune.py's trial (its shot, ground and private project root). CHANGE_FROM starts
from another speed (and comes back to it), CHANGE_BACK=none leaves out the key back: round 22's
5 -> 3 m/s is CHANGE_FROM=5 CHANGE_BACK=none change.py 3 (its "fastest" and "reach" then say
nothing; the last 3 s do).

Per nudge it prints how long the run went without a fall, the fastest 1 s mean forward speed
between 4 and 10 s and the mean over the last 3 s (the test's two measures); then how many ran
to the end and how many reached 97 % of TOP + d (the test asks for both, and for the last 3 s
within 3 % of 3 m/s).

usage: change.py TOP NUDGES [key=value ...]
  TOP     m/s, the speed of the middle key (4 for the test)
  NUDGES  comma-separated d, m/s, e.g. -0.02,-0.01,0,0.01
  key=value  run.yaml constants (vSPEED:KEY for a by_speed entry's, as in tune.py), or stand.yaml's as stand.KEY
env: RUNYAML (assets/behaviours/run.yaml), EXE (build-run/bin/athletics), CHANGE_SECONDS (22), JOBS (2),
     CHANGE_FROM (3, m/s), CHANGE_BACK (the key at 10 s: CHANGE_FROM; none: no such key)
"""
import csv, io, json, os, subprocess, sys, tempfile
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import tune


def one(exe, text, stand_text, top, seconds, d, start=3.0, back='3'):
    """One trial at nudge d: (d, seconds without a fall, fastest 1 s mean in 4-10 s, last 3 s mean)."""
    code = ('import json, sys, tempfile; sys.path.insert(0, %r); import tune\n'
            'run_text, stand_text = json.load(sys.stdin)\n'
            'tmp = tempfile.mkdtemp(prefix="change_"); r = tune.trial(%r, tmp, run_text, %r, %r, stand_text)\n'
            'print(tmp, *r)') % (HERE, exe, start + d, seconds)
    keys = '[4, %g, 2]' % (top + d) + ('' if back == 'none' else ', [10, %g, 2]' % (float(back) + d))
    env = dict(os.environ, TUNE_KEYS='[' + keys + ']', TUNE_NICE='0')
    out = subprocess.run([sys.executable, '-c', code], input=json.dumps([text, stand_text]), capture_output=True, text=True,
                         env=env).stdout.split()
    tmp, ran = out[0], float(out[1])
    cache = os.path.join(tmp, 'c.h5') if os.path.exists(os.path.join(tmp, 'c.h5')) else os.path.join(tmp, 'f.h5')
    if not os.path.exists(cache): return d, 0.0, 0.0, 0.0
    csv_text = subprocess.run([exe, 'inspect', cache, '--csv', 'actors/man/com_velocity'], capture_output=True, text=True, check=True).stdout
    rows = [(float(r[0]), float(r[1])) for r in list(csv.reader(io.StringIO(csv_text)))[1:]]
    # The fastest mean over a 1 s window starting in 4-9 s (a running sum over the samples).
    fastest, end, total = 0.0, 0, 0.0
    for start, (t0, _) in enumerate(rows):
        while end < len(rows) and rows[end][0] < t0 + 1: total += rows[end][1]; end += 1
        if 4 <= t0 and t0 + 1 <= 10: fastest = max(fastest, total / (end - start))
        total -= rows[start][1]
    last = [vx for t, vx in rows if t >= rows[-1][0] - 3]
    return d, ran, fastest, sum(last) / len(last)


def main():
    if len(sys.argv) < 3: sys.exit(__doc__)
    top, nudges = float(sys.argv[1]), [float(x) for x in sys.argv[2].split(',')]
    text, stand_text = tune.apply_overrides(tune.read_yaml(os.environ.get('RUNYAML', os.path.join(tune.ROOT, 'assets/behaviours/run.yaml'))),
                                            sys.argv[3:])
    exe = os.environ.get('EXE', os.path.join(tune.ROOT, 'build-run/bin/athletics'))
    seconds = float(os.environ.get('CHANGE_SECONDS', '22'))
    start = float(os.environ.get('CHANGE_FROM', '3'))
    back = os.environ.get('CHANGE_BACK', str(start))
    with ThreadPoolExecutor(int(os.environ.get('JOBS', '2'))) as pool:
        results = list(pool.map(lambda d: one(exe, text, stand_text, top, seconds, d, start, back), nudges))
    held = sum(1 for r in results if r[1] >= seconds - 0.05)
    reached = sum(1 for d, _, fastest, _ in results if fastest >= 0.97 * (top + d))
    print(' '.join(sys.argv[3:]) or 'run.yaml', '| holds %d/%d, reach %d/%d |' % (held, len(results), reached, len(results)),
          '  '.join('%+g: %.2f s, fastest %.2f, last 3 s %.2f m/s' % r for r in results), flush=True)


if __name__ == '__main__':
    main()
