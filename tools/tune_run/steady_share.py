#!/usr/bin/env python3
"""Measure run.yaml's `steady_share`: the speed integral's share of the foot placement (m) that
steady running holds at each speed, and the push-off's thrust scale it holds (the by_speed sets'
`thrust_scale_steady`). Per speed, a running start of SECONDS (tune.py's straight-run
trial, `start.speed` = the speed) with ATHLETICS_RUN_TRACE set, which makes the run controller
print the share and the thrust scale at every liftoff; each is the mean over the liftoffs from FROM
s on.
Prints one row per speed and then the table as run.yaml writes it (a run that falls before
SECONDS is reported and left out of the table).

usage: steady_share.py SPEED... [key=value ...]   (run.yaml constants, as in tune.py)
env: RUNYAML (assets/behaviours/run.yaml), EXE (build-run/bin/athletics), SECONDS (20), FROM (10), JOBS (2)
"""
import os, re, sys, tempfile
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import tune

LIFTOFF = re.compile(r'^run-trace liftoff t (\S+) forward (\S+) desired (\S+) share (\S+) thrust (\S+)$')


def measure(exe, text, speed, seconds, start):
    """(speed, seconds run, liftoffs counted, mean forward speed, mean share, mean thrust scale) of one trial."""
    tmp = tempfile.mkdtemp(prefix='steady_share_')
    root = tune.make_root(tmp, text)
    shot = os.path.join(tmp, 'shot.yaml')
    open(shot, 'w').write(tune.shot_text(speed, seconds))
    sim, _ = tune.simulate(exe, tmp, root, shot)  # with ATHLETICS_RUN_TRACE set (main())
    rows = [tuple(float(x) for x in m.groups()) for m in map(LIFTOFF.match, sim.stderr.splitlines()) if m]
    ran = rows[-1][0] if rows else 0.0
    if sim.returncode == 0: ran = seconds
    late = [r for r in rows if r[0] >= start]
    if not late: return speed, ran, 0, 0.0, 0.0, 0.0
    mean = lambda k: sum(r[k] for r in late) / len(late)
    return speed, ran, len(late), mean(1), mean(3), mean(4)


def main():
    args = [a for a in sys.argv[1:] if '=' not in a]
    if not args: sys.exit(__doc__)
    speeds = [float(a) for a in args]
    text, _ = tune.apply_overrides(tune.read_yaml(os.environ.get('RUNYAML', os.path.join(tune.ROOT, 'assets/behaviours/run.yaml'))),
                                   [a for a in sys.argv[1:] if '=' in a])
    exe = os.environ.get('EXE', os.path.join(tune.ROOT, 'build-run/bin/athletics'))
    seconds, start = float(os.environ.get('SECONDS', '20')), float(os.environ.get('FROM', '10'))
    os.environ['ATHLETICS_RUN_TRACE'] = '1'  # the simulations inherit it
    with ThreadPoolExecutor(int(os.environ.get('JOBS', '2'))) as pool:
        results = list(pool.map(lambda v: measure(exe, text, v, seconds, start), speeds))
    table = []
    for speed, ran, n, forward, share, thrust in results:
        held = ran >= seconds - 1e-6
        print(f'{speed:g} m/s: ran {ran:.2f} s{"" if held else " (fell)"}, {n} liftoffs from {start:g} s, '
              f'forward {forward:.3f} m/s, share {share:+.4f} m, thrust scale {thrust:.3f}', flush=True)
        if held and n: table.append(f'[{speed:g}, {share:.3f}]')
    print('steady_share: [' + ', '.join(table) + ']')


if __name__ == '__main__':
    main()
