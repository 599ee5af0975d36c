#!/usr/bin/env python3
"""Run a candidate run.yaml through a suite of scenarios and print a pass/fail table.

One trial says little about this runner: its gait is chaotic, and a constant that helps one
scenario often breaks another (docs/running.md, round 6: five path settings against five path
scenarios, none holding everywhere). This evaluates a set of constants over the scenarios the
acceptance tests and the shots use, each through tune.py's trial (so the same shot, ground and
private project root), and prints for each: how long it ran, its measure, and whether it holds.

usage: suite.py [--yaml run.yaml] [--set KEY=VALUE ...] [--only NAME,NAME] [--jobs 2]
                [--exe build-run/bin/athletics] [--nudges -0.01,0,0.01,0.02] [--corner-acceleration 0.5] [--corner-speeds 4,3,4.5]
KEY may name a by_speed entry's constant as vSPEED:KEY (tune.py), or stand.yaml's as stand.KEY
(try.py). Exit code 0 whatever holds.

Scenarios (speed m/s, seconds; "holds" = no fall to the end and the criterion):
  speed_2.5 … speed_5.0   running start, straight, 20 s: mean vx over the last 10 s within 3 %
  stand_path_3, _4        from a stand onto a straight path, 20 s: within 3 % over the last 10 s
  run_path_4              running start onto a straight path, 20 s: no fall
  stand_ramp_3            from a stand, 3 m/s over a 1 s ramp, no path, 20 s: no fall
  corner_4_r32, corner_3_r18, corner_4.5_r40.5   90° corners at check's limit (0.5 m/s², kRunMaxLateralAcceleration;
                          before round 19 1 m/s² and corner_4_r16, corner_3_r9, corner_5_r25), running start, to 3 s
                          past the corner (--corner-acceleration A: radius v²/A instead, named by it, e.g.
                          corner_4_r21.3; --corner-speeds: other speeds)
  change_3_4_3            3 -> 4 -> 3 m/s, 2 s ramps at 4 s and 10 s, 22 s: no fall (3 -> 5 is beyond what
                          `athletics check` allows since round 7: kRunMaxChangingSpeed)
  stop_3                  3 m/s, a stop key at 2 s, 11 s: ends in the stand behaviour, under 0.1 m/s over the last 2 s
  stop_path_3             the acceptance stop: from a stand, 3 m/s (1 s ramp), stop at the end of a 30 m path, 20 s
--nudges D,D,...: each scenario at speed + D for each D (the start and the speed asked for, as
ensemble.py), and a count of how many hold per scenario: the measure of robustness (round 10).
A nudge that would leave 2.5-5 m/s is turned back; a trial that then repeats another runs once.
"""
import argparse, json, math, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import tune


def corner(speed, radius, leg):
    env = dict(TUNE_PATH='[[0, 0], [%g, 0], [%g, %g]]' % (leg, leg, 2 * leg), TUNE_CORNER=str(radius))
    return speed, (leg - radius + math.pi * radius / 2) / speed + 3, env


SCENARIOS = []
for v in (2.5, 3.0, 4.0, 5.0):
    SCENARIOS.append(('speed_%g' % v, v, 20, dict(TUNE_MEAN_FROM='10'), 'speed'))
for v in (3.0, 4.0):
    SCENARIOS.append(('stand_path_%g' % v, v, 20, dict(TUNE_MEAN_FROM='10', TUNE_STANDING='1', TUNE_PATH='[[0, 0], [300, 0]]'), 'speed'))
SCENARIOS.append(('run_path_4', 4.0, 20, dict(TUNE_PATH='[[0, 0], [300, 0]]'), 'time'))
# From a stand, 3 m/s reached over a 1 s ramp, heading 0, no path: the acceptance stop's running part.
SCENARIOS.append(('stand_ramp_3', 3.0, 20, dict(TUNE_STANDING='1', TUNE_RAMP='1'), 'time'))


DEFAULT_CORNERS = (0.5, (4.0, 3.0, 4.5))  # check's kRunMaxLateralAcceleration; kRunMaxPathSpeed


def corner_scenarios(acceleration, speeds=DEFAULT_CORNERS[1]):
    """The corners at these speeds, each of radius v^2 / acceleration (0.5 m/s^2 and 4, 3, 4.5 m/s:
    check's limit, the default scenarios corner_4_r32, corner_3_r18, corner_4.5_r40.5), its legs
    20 m (40 m at 5 m/s), at least 4 m longer than the radius."""
    out = []
    for v in speeds:
        leg = 40 if v >= 5 else 20
        radius = v * v / acceleration
        out.append(('corner_%g_r%g' % (v, round(radius, 1)), *corner(v, radius, max(leg, math.ceil(radius) + 4)), 'time'))
    return out


SCENARIOS += corner_scenarios(*DEFAULT_CORNERS)
SCENARIOS.append(('change_3_4_3', 3.0, 22, dict(TUNE_KEYS='[[4, 4.0, 2], [10, 3.0, 2]]'), 'time'))
SCENARIOS.append(('stop_3', 3.0, 11, dict(TUNE_STOP='2'), 'stop'))
# The acceptance test's stop (RunAcceptance.StartFromStandingRunThirtyMetresStopAndStand): from a
# stand, 3 m/s ramped over 1 s, stop at the end of a 30 m path, 20 s; judged as stop_3 (last 2 s).
SCENARIOS.append(('stop_path_3', 3.0, 20, dict(TUNE_STANDING='1', TUNE_RAMP='1', TUNE_PATH='[[0, 0], [30, 0]]', TUNE_STOP_AT_END='1'), 'stop'))


def nudge(scenario, d):
    """The scenario at its speed + d (the start and the speed asked for), named NAME+d. A nudge
    that leaves the run range (2.5-5 m/s, which `athletics check` enforces) is taken the other
    way. (A corner's nudge upwards can pass check's 0.5 m/s² limit: check rejects it, and it counts
    as a fall at 0 s, the same in every configuration.)"""
    name, speed, seconds, env, kind = scenario
    if not 2.5 <= speed + d <= 5.0: d = -d
    return name + '%+g' % d, speed + d, seconds, env, kind


def run_one(exe, text, scenario, stand_text=None):
    """One scenario in a child process (tune.trial reads its settings from the environment);
    stand_text: stand.yaml's text, if not the tree's."""
    name, speed, seconds, env, kind = scenario
    code = ('import json, os, sys, tempfile; sys.path.insert(0, %r); import tune\n'
            'run_text, stand_text = json.load(sys.stdin)\n'
            'r = tune.trial(%r, tempfile.mkdtemp(prefix="suite_"), run_text, %r, %r, stand_text)\n'
            'print(*r, getattr(tune, "last_sideways_max", 0.0))') % (HERE, exe, speed, float(seconds))
    child_env = dict(os.environ, TUNE_NICE=os.environ.get('TUNE_NICE', '0'), **env)
    out = subprocess.run([sys.executable, '-c', code], input=json.dumps([text, stand_text]), capture_output=True, text=True,
                         env=child_env).stdout.split()
    values = [float(x) for x in out] if out else [0.0, 0.0, 0.0]
    end = int(seconds * 24 + 0.5) / 24  # the shot's last frame
    ran = values[0] >= end - 0.01
    if kind == 'stop':
        still, standing = values[1], values[2]
        holds = ran and standing > 0 and still < 0.1
        measure = 'last 2 s %.2f m/s, %s' % (still, 'stand' if standing > 0 else 'running')
    elif kind == 'speed':
        holds = ran and abs(values[1] - speed) <= 0.03 * speed
        measure = 'mean %.3f m/s' % values[1]
    else:
        holds = ran
        measure = 'worst %.2f m off the path' % values[2] if 'TUNE_PATH' in env else ''
    return name, values[0], end, holds, measure


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--yaml', default=os.path.join(tune.ROOT, 'assets/behaviours/run.yaml'))
    ap.add_argument('--set', nargs='*', default=[])
    ap.add_argument('--only', default='')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--exe', default=os.path.join(tune.ROOT, 'build-run/bin/athletics'))
    ap.add_argument('--nudges', default='', help='comma-separated speed nudges, m/s: an ensemble per scenario')
    ap.add_argument('--corner-acceleration', type=float, default=DEFAULT_CORNERS[0],
                    help='m/s^2: the corners\' v^2/r (0.5: check\'s limit; their names give the radius)')
    ap.add_argument('--corner-speeds', default=','.join('%g' % v for v in DEFAULT_CORNERS[1]), help='m/s: the corners\' speeds')
    a = ap.parse_args()
    corners = (a.corner_acceleration, tuple(float(v) for v in a.corner_speeds.split(',')))
    if corners != DEFAULT_CORNERS:
        SCENARIOS[:] = [s for s in SCENARIOS if not s[0].startswith('corner_')] + corner_scenarios(*corners)
    text, stand_text = tune.apply_overrides(tune.read_yaml(a.yaml), a.set)
    chosen = [s for s in SCENARIOS if not a.only or s[0] in a.only.split(',')]
    if a.nudges:
        nudged = [(scenario[0], nudge(scenario, d)) for scenario in chosen for d in (float(x) for x in a.nudges.split(','))]
        # A nudge turned back at the range's end (nudge()) can repeat another: the same trial, the
        # same result, counted twice (speed_5 with the nudges -0.04 ... +0.03: three of its eight).
        distinct = list({(name, round(s[1], 9)): (name, s) for name, s in nudged}.values())
        if len(distinct) < len(nudged):
            print('(%d nudged trials repeat another after nudge() turned them back; run once each)' % (len(nudged) - len(distinct)), flush=True)
        nudged = distinct
        by_scenario = {name: [] for name, *_ in chosen}
        with ThreadPoolExecutor(a.jobs) as pool:
            results = pool.map(lambda s: run_one(a.exe, text, s[1], stand_text), nudged)
            for (name, _), (label, time, end, holds, measure) in zip(nudged, results):
                by_scenario[name].append((holds, time))
                print('%-18s %6.2f of %5.2f s  %-6s %s' % (label, time, end, 'holds' if holds else 'FALLS' if time < end - 0.01 else 'misses', measure), flush=True)
        for name, results in by_scenario.items():
            print('%-14s holds %d/%d, mean time %.2f s' % (name, sum(h for h, _ in results), len(results), sum(t for _, t in results) / len(results)))
        print('%d of %d trials hold' % (sum(h for r in by_scenario.values() for h, _ in r), len(nudged)))
        return
    held = 0
    with ThreadPoolExecutor(a.jobs) as pool:
        for name, time, end, holds, measure in pool.map(lambda s: run_one(a.exe, text, s, stand_text), chosen):
            held += holds
            print('%-14s %6.2f of %5.2f s  %-6s %s' % (name, time, end, 'holds' if holds else 'FALLS' if time < end - 0.01 else 'misses', measure), flush=True)
    print('%d of %d hold' % (held, len(chosen)))


if __name__ == '__main__':
    main()
