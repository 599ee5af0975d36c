#!/usr/bin/env python3
"""Coordinate-descent tuner for the runner's constants (assets/behaviours/run.yaml).

Each trial writes a candidate run.yaml into a private project root (the other assets are
symlinked), simulates a straight run of SECONDS at each SPEED with `athletics sim` (under
nice -n 19, allow_fall: false so a fall stops the trial) and scores it:
    score = sum over speeds of  time_without_fall - 0.5 * |mean vx over [1 s, end] - v_d| / v_d * time
(higher is better). Coordinate descent: for each constant in turn try value * (1 ± step) (or
± step for angles/offsets); keep an improvement; halve the step of a constant that improved
nothing. Every trial is appended to LOG (JSON lines) and the best constants are written to
BEST (a complete run.yaml).
usage: tune.py --speeds 4 --seconds 3 --sweeps 3 --log tools/tune_run/results/log.jsonl
               --best tools/tune_run/results/best_run.yaml [--exe build-run/bin/athletics]
               [--params a,b,c]
A constant of a by_speed entry is named vSPEED:KEY (v1.5:idle_knee_deg: the entry at 1.5 m/s),
one of that entry's tight_curve map vSPEED.tight:KEY (v4.0.tight:roll_gain).
The trial (shared with cmaes.py and try.py) is shaped by the environment:
  TUNE_NICE (19)             nice level of the simulations
  TUNE_SPEED_WEIGHT (0.5)    weight of the relative speed error in the score
  TUNE_MEAN_FROM (1.0)       s: the mean speed is taken from this time on
  TUNE_STANDING              start from a stand (start.speed 0) instead of already running
  TUNE_PATH                  run along a path, its points as JSON/YAML, e.g. "[[0, 0], [20, 0], [20, 30]]"
  TUNE_CORNER (6)            its corner radius, m (the lateral measure below is the distance off it; `athletics
                             check`, which `sim` runs, rejects corners beyond 0.5 m/s^2: R >= v^2/0.5,
                             and paths above 4.5 m/s; TUNE_BEYOND_LIMITS loads them anyway)
  TUNE_LATERAL_WEIGHT (0)    score -= this x mean |vy| (with TUNE_PATH: mean distance off it) x time
  TUNE_PATH_BOUND (0)        with TUNE_PATH: the trial's time ends where the COM is first further than this (m) off
                             the path (after 1 s), and its speed is the horizontal speed, not vx (round 27, the turn)
  TUNE_ARC_SPEED             with TUNE_PATH_BOUND, "s0,s1": the speed is the mean over the samples whose path arc length
                             is within [s0, s1] m (the turn's arc: 14,23.42)
  TUNE_KEYS                  more speed keys after the first, JSON [[time, speed, ramp], ...] (a speed change;
                             its trial has no speed error term)
  TUNE_KEYS_SPEED            only the trial at this speed gets TUNE_KEYS (the others run straight)
  TUNE_STOP_AT_END           with TUNE_PATH: stop at the path's end (scored as TUNE_STOP)
  TUNE_RAMP                  the first speed key ramps over this many seconds (0)
  TUNE_STOP                  a stop key at this time; the score is then time without a fall
                             - w x mean |vx| over the last 2 s + w if the run ends in 'stand'
  TUNE_STOP_WEIGHT (2)       that w
  TUNE_GROUND_STIFFNESS, TUNE_GROUND_DISSIPATION  the ground (1e6 Pa, 1 s/m)
  TUNE_NEWTON                the shot's sim.newton_convergence (the shot's default 0.01 if unset)
  TUNE_SUITE                 instead of all that: score these scenarios of suite.py (names, comma-separated), each
                             its time run / its length, + 1 if it holds (cmaes.py's --speeds/--seconds unused)
  TUNE_NUDGES (0)            with TUNE_SUITE: each scenario at its speed + each of these (suite.py --nudges), summed"""
import argparse, csv, io, json, math, os, re, shutil, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# name: (kind, initial step)   kind 'mul': multiplicative step, 'add': additive step
SPACE = {
    'speed_gain': ('add', 0.03), 'leg_length_touchdown': ('add', 0.02), 'toe_contact_fraction': ('add', 0.08),
    'ankle_thrust_deg': ('add', 6), 'ankle_thrust_kp': ('mul', 0.3), 'hip_stance_kp': ('mul', 0.3),
    'hip_stance_kd': ('mul', 0.3), 'body_pitch_deg': ('add', 3), 'swing_hip_kp': ('mul', 0.3),
    'swing_hip_kd': ('mul', 0.3), 'swing_knee_hip_coupling': ('add', 0.5), 'knee_stance_kp': ('mul', 0.3),
    'ground_speed_match': ('add', 0.04), 'stance_duration_initial': ('add', 0.03), 'knee_thrust_deg': ('add', 5),
    'knee_start_compression_deg': ('add', 5), 'foot_pitch_touchdown_deg': ('add', 4), 'idle_knee_deg': ('add', 15),
    'swing_knee_kp': ('mul', 0.3), 'waist_pitch_deg': ('add', 3), 'pitch_placement_gain': ('add', 0.2),
    # round 3: push-off regulation, swing unfolding, start pose
    'liftoff_vz': ('add', 0.1), 'thrust_vz_gain_deg': ('add', 8), 'thrust_adapt_gain': ('add', 0.25),
    'swing_unfold_time': ('add', 0.04), 'start_foot_ahead_deg': ('add', 4), 'start_compliance_time': ('add', 0.02), 'start_thrust_scale': ('add', 0.2), 'thrust_energy_gain_deg': ('add', 5),
    'touchdown_behind_max': ('add', 0.04), 'swing_knee_kd': ('mul', 0.3),
    # session 2: whole-body momentum damping and swing-torque compensation at the stance hip
    'stance_momentum_gain': ('add', 0.2), 'swing_torque_compensation': ('add', 0.25),
    'placement_actual_attitude': ('add', 0.25), 'touchdown_pitch_gain': ('add', 0.1), 'thrust_com_ahead': ('add', 0.05),
    'knee_thrust_weight': ('add', 0.25), 'speed_integral_gain': ('add', 0.1), 'speed_integral_limit': ('add', 0.04),
    # session 3: path following, the standing start
    'path_lookahead': ('add', 1.0), 'heading_bandwidth': ('mul', 0.3), 'roll_gain': ('add', 0.3),
    'start_lean_time': ('add', 0.15), 'start_com_shift': ('add', 0.03), 'start_com_lateral': ('add', 0.02), 'step_lateral_capture': ('add', 0.3), 'start_step_com_ahead': ('add', 0.03),
    'start_thrust_deg': ('add', 5), 'start_push_com_ahead': ('add', 0.05), 'step_leg_length': ('add', 0.02),
    'start_knee_kp': ('mul', 0.3), 'stop_knee_kp': ('mul', 0.3), 'stop_capture_gain': ('add', 0.15), 'start_acceleration': ('add', 0.3), 'stop_max_reach': ('add', 0.05), 'stop_reach_com_behind': ('add', 0.04),
    'jump_stop_speed': ('add', 0.1), 'jump_stop_capture': ('add', 0.1), 'jump_stop_half_width': ('add', 0.03), 'jump_stop_arm_speed': ('add', 0.1),
    'jump_stop_stance_pitch_deg': ('add', 5), 'jump_stop_landing_time': ('add', 0.1), 'jump_stop_trailing_reach': ('add', 0.05), 'jump_stop_actual_pitch': ('add', 0.2),
    'jump_stop_leg_length': ('add', 0.03),
    # round 27: the turn
    'curve_placement_gain': ('mul', 0.3), 'curve_smoothing': ('add', 1.5), 'curve_actual_roll': ('add', 0.25), 'curve_actual_yaw': ('add', 0.25),
    'curve_yaw_gain_scale': ('mul', 0.4), 'curve_integral_limit': ('mul', 0.3), 'path_steer_gain': ('add', 0.05),
    # round 28: the virtual pivot
    'curve_vpp_weight': ('add', 0.2), 'vpp_height': ('add', 0.1), 'curve_knee_scale': ('mul', 0.2), 'curve_liftoff_vz_scale': ('add', 0.1),
    # round 29: the curvature read ahead
    'curve_preview': ('add', 0.5), 'yaw_rate_feedforward': ('add', 0.3), 'curve_heading_smoothing': ('add', 0.3), 'curve_offset_max': ('add', 0.05), 'lateral_speed_gain': ('add', 0.03), 'vpp_lean_gain': ('add', 0.5), 'curve_lean_preview': ('add', 0.5), 'curve_integral_recovery': ('add', 0.05),
    # round 30: the inner heel's landing in a curve
    'curve_offset_min_gain': ('add', 0.02),
    'stop_final_speed': ('add', 0.3), 'stop_deceleration': ('add', 0.3), 'stop_speed_gain': ('add', 0.03), 'stop_handover_speed': ('add', 0.2), 'stop_knee_kd': ('mul', 0.3), 'stop_body_pitch_deg': ('add', 4), 'stop_hip_kp': ('mul', 0.3), 'stop_hip_kd': ('mul', 0.3), 'stop_handover_time': ('add', 0.2), 'stop_rise_time': ('add', 0.3), 'stop_swing_compensation': ('add', 0.3), 'stop_waist_pitch_deg': ('add', 5), 'stop_swing_gain_scale': ('mul', 0.3),
}

def read_yaml(path):
    return open(path).read()

def tight_block(text, a, b):
    """The span of the `tight_curve:` map inside text[a:b] (a by_speed entry), or None: the
    line `tight_curve:` and every following line indented deeper than it (comment lines, however
    indented, do not end it)."""
    m = re.search(r'^([ \t]*)tight_curve:[^\n]*\n', text[a:b], flags=re.M)
    if not m: return None
    indent = len(m.group(1))
    pos = a + m.end()
    while pos < b:
        eol = text.find('\n', pos, b)
        line = text[pos:(eol if eol >= 0 else b)]
        if line.strip() and not line.lstrip().startswith('#') and len(line) - len(line.lstrip()) <= indent: break
        pos = (eol + 1) if eol >= 0 else b
    return a + m.start(), pos

def sections(text, key):
    """A key 'KEY' is the base set's (the `run:` map); 'v1.5:KEY' the `by_speed` entry's at
    1.5 m/s, outside its `tight_curve` map; 'v1.5.tight:KEY' that entry's `tight_curve` map's.
    Returns ([(start, end), ...] spans of the text holding it, bare key)."""
    if ':' not in key:
        start = text.index('\nrun:')
        end = text.find('\nby_speed:')
        return [(start, end if end >= 0 else len(text))], key
    speed, bare = key.split(':', 1)
    tight = speed.endswith('.tight')
    if tight: speed = speed[:-len('.tight')]
    m = re.search(r'^\s*- speed:\s*%s\b' % re.escape(speed[1:]), text, flags=re.M)
    if not m: raise KeyError(key)
    nxt = re.search(r'^\s*- speed:', text[m.end():], flags=re.M)
    a, b = m.start(), (m.end() + nxt.start() if nxt else len(text))
    block = tight_block(text, a, b)
    if tight:
        if block is None: raise KeyError(key)
        return [block], bare
    return ([(a, b)] if block is None else [(a, block[0]), (block[1], b)]), bare

def value_pattern(bare):
    return r'^(\s*%s:\s*)([-+0-9.eE]+)' % re.escape(bare)

def set_value(text, key, value):
    spans, bare = sections(text, key)
    found = 0
    for a, b in reversed(spans):
        new, n = re.subn(value_pattern(bare), lambda m: m.group(1) + ('%.6g' % value), text[a:b], flags=re.M)
        found += n
        text = text[:a] + new + text[b:]
    if found != 1: raise KeyError(key)
    return text

def get_value(text, key):
    spans, bare = sections(text, key)
    values = [float(m.group(2)) for a, b in spans for m in re.finditer(value_pattern(bare), text[a:b], flags=re.M)]
    if len(values) != 1: raise KeyError(key)
    return values[0]

def space(key):
    """The search kind and step of a key (a by_speed key 'v1.5:KEY' has KEY's)."""
    return SPACE[key.split(':', 1)[-1]]

def set_stand_value(text, key, value):
    """stand.yaml's KEY (unique in that file) set to value."""
    new, n = re.subn(r'^(\s*%s:\s*)([-+0-9.eE]+)' % re.escape(key), lambda m: m.group(1) + ('%.6g' % value), text, flags=re.M)
    if n != 1: raise KeyError('stand.' + key)
    return new

def apply_overrides(text, pairs):
    """run.yaml's text with KEY=VALUE pairs set (vSPEED:KEY for a by_speed entry's), and
    stand.yaml's text with the stand.KEY=VALUE pairs set (None if there are none)."""
    stand_text = None
    for kv in pairs:
        key, value = kv.split('=')
        if key.startswith('stand.'):
            if stand_text is None: stand_text = read_yaml(os.path.join(ROOT, 'assets/behaviours/stand.yaml'))
            stand_text = set_stand_value(stand_text, key[len('stand.'):], float(value))
        else:
            text = set_value(text, key, float(value))
    return text, stand_text

def make_root(tmp, text, stand_text=None):
    """A project root for one trial: run.yaml is `text`, stand.yaml `stand_text` if given; every
    other asset is a link to the source tree's."""
    root = os.path.join(tmp, 'root')
    own = {'run.yaml'} | ({'stand.yaml'} if stand_text is not None else set())
    if not os.path.exists(root):
        os.makedirs(os.path.join(root, 'assets', 'behaviours'))
        for entry in os.listdir(os.path.join(ROOT, 'assets')):
            if entry != 'behaviours': os.symlink(os.path.join(ROOT, 'assets', entry), os.path.join(root, 'assets', entry))
        for entry in os.listdir(os.path.join(ROOT, 'assets', 'behaviours')):
            if entry not in own: os.symlink(os.path.join(ROOT, 'assets', 'behaviours', entry), os.path.join(root, 'assets', 'behaviours', entry))
    open(os.path.join(root, 'assets', 'behaviours', 'run.yaml'), 'w').write(text)
    if stand_text is not None: open(os.path.join(root, 'assets', 'behaviours', 'stand.yaml'), 'w').write(stand_text)
    return root

SHOT = """shot: tune
frames: [1, {frames}]
fps: 24
environment:
  ground: {{stiffness: GROUND_STIFFNESS, dissipation: GROUND_DISSIPATION}}
actors:
  - name: man
    model: man
    behaviour: run
    start: {{position: [0, 0], heading: 0, speed: {speed}}}
    allow_fall: false
    choreography:
      - {{time: 0, speed: {speed}, heading: 0, ramp: 0}}
sim:
  sample_rate: 240
  accuracy: 1.0e-3
"""

last_sideways = 0.0

def path_distance(points, radius, x, y):
    """Distance (m) from (x, y) to a path of straight legs joined by arcs of `radius` at the
    corners (as the shot's path with corner_radius; 0: a polyline)."""
    def segment(a, b):
        dx, dy = b[0] - a[0], b[1] - a[1]
        t = max(0.0, min(1.0, ((x - a[0]) * dx + (y - a[1]) * dy) / max(1e-12, dx * dx + dy * dy)))
        return math.hypot(x - a[0] - t * dx, y - a[1] - t * dy)
    ends, best = [points[0]], float('inf')
    for i in range(1, len(points) - 1):
        p0, p1, p2 = points[i - 1], points[i], points[i + 1]
        d1 = [(p1[k] - p0[k]) / math.dist(p0, p1) for k in (0, 1)]
        d2 = [(p2[k] - p1[k]) / math.dist(p1, p2) for k in (0, 1)]
        turn = math.atan2(d1[0] * d2[1] - d1[1] * d2[0], d1[0] * d2[0] + d1[1] * d2[1])
        tangent = radius * math.tan(abs(turn) / 2)
        t1 = [p1[k] - d1[k] * tangent for k in (0, 1)]
        t2 = [p1[k] + d2[k] * tangent for k in (0, 1)]
        best = min(best, segment(ends[-1], t1))
        if radius > 0:
            side = 1 if turn > 0 else -1
            centre = [t1[0] - side * d1[1] * radius, t1[1] + side * d1[0] * radius]
            a1 = math.atan2(t1[1] - centre[1], t1[0] - centre[0])
            a = math.atan2(y - centre[1], x - centre[0])
            within = (math.remainder(a - a1, 2 * math.pi) * side) % (2 * math.pi) <= abs(turn)
            if within: best = min(best, abs(math.hypot(x - centre[0], y - centre[1]) - radius))
        ends.append(t2)
    return min(best, segment(ends[-1], points[-1]))

def keyed_trial(speed):
    """Whether the trial at this speed gets TUNE_KEYS (all of them, or only TUNE_KEYS_SPEED's)."""
    only = os.environ.get('TUNE_KEYS_SPEED')
    return bool(os.environ.get('TUNE_KEYS')) and (not only or abs(float(only) - speed) < 1e-9)

def stop_trial():
    """Whether the trial ends in a stop (a cue, or the path's end): it is then scored as a stop."""
    return bool(os.environ.get('TUNE_STOP') or os.environ.get('TUNE_STOP_AT_END'))

def shot_text(speed, seconds):
    """The trial's shot: SHOT at this speed and length, with the TUNE_* settings above."""
    text_shot = SHOT.format(frames=int(seconds * 24 + 0.5), speed=speed)
    if os.environ.get('TUNE_NEWTON'):  # the integrator's Newton convergence coefficient (sim.newton_convergence)
        text_shot = text_shot.replace('  accuracy: 1.0e-3\n', '  accuracy: 1.0e-3\n  newton_convergence: %s\n' % os.environ['TUNE_NEWTON'])
    if os.environ.get('TUNE_STOP'):  # a stop cue at TUNE_STOP seconds
        text_shot = text_shot.replace('heading: 0, ramp: 0}', 'heading: 0, ramp: 0}\n      - {time: %s, stop: true}' % os.environ['TUNE_STOP'])
    if keyed_trial(speed):  # more speed keys, JSON [[time, speed, ramp], ...]
        heading = '' if os.environ.get('TUNE_PATH') else ' heading: 0,'  # on a path the path sets the heading
        extra = ''.join('\n      - {time: %s, speed: %s,' % tuple(k[:2]) + heading + ' ramp: %s}' % k[2] for k in json.loads(os.environ['TUNE_KEYS']))
        text_shot = text_shot.replace('heading: 0, ramp: 0}', 'heading: 0, ramp: 0}' + extra, 1)
    if os.environ.get('TUNE_PATH'):  # a path (its points, JSON) instead of a fixed heading
        text_shot = text_shot.replace(', heading: 0, ramp: 0}', ', ramp: 0}').replace(
            '    choreography:', '    path: {points: %s, corner_radius: %s, stop_at_end: %s}\n    choreography:'
            % (os.environ['TUNE_PATH'], os.environ.get('TUNE_CORNER', '6'), 'true' if os.environ.get('TUNE_STOP_AT_END') else 'false'))
    if os.environ.get('TUNE_RAMP'):  # the first speed key ramps over this many seconds (the standing start's acceleration)
        text_shot = text_shot.replace('ramp: 0}', 'ramp: %s}' % os.environ['TUNE_RAMP'], 1)
    if os.environ.get('TUNE_STANDING'):  # the standing start: at rest, the desired speed ramps up from the first step
        text_shot = text_shot.replace('start: {position: [0, 0], heading: 0, speed: %s}' % speed, 'start: {position: [0, 0], heading: 0, speed: 0}')
    if os.environ.get('TUNE_BEYOND_LIMITS'):  # beyond_limits: true, corners and changes check would reject (shots/README.md)
        assert '    allow_fall: false\n' in text_shot, 'SHOT lost the actor line beyond_limits goes after'
        text_shot = text_shot.replace('    allow_fall: false\n', '    allow_fall: false\n    beyond_limits: true\n', 1)
    text_shot = text_shot.replace('GROUND_STIFFNESS', os.environ.get('TUNE_GROUND_STIFFNESS', '1.0e6'))
    return text_shot.replace('GROUND_DISSIPATION', os.environ.get('TUNE_GROUND_DISSIPATION', '1.0'))

def simulate(exe, tmp, root, shot):
    """`athletics sim` of the shot file into tmp: the finished process and the cache it wrote,
    c.h5, or f.h5 for a run that stopped (a fall); None if neither (the shot was rejected)."""
    cache, failed = os.path.join(tmp, 'c.h5'), os.path.join(tmp, 'f.h5')
    sim = subprocess.run([exe, 'sim', shot, '-o', cache, '--force', '--quiet', '--root', root, '--failed', failed],
                         capture_output=True, text=True)
    return sim, cache if os.path.exists(cache) else failed if os.path.exists(failed) else None

def stand_time(exe, cache):
    """When the stand behaviour took over in a run cache (s; the stop's hand-over), or None."""
    events = subprocess.run([exe, 'inspect', cache, '--events'], capture_output=True, text=True).stdout.split('\n')
    times = [float(l.split()[0]) for l in events if '→ stand' in l]
    return times[0] if times else None

def trial(exe, tmp, text, speed, seconds, stand_text=None):
    root = make_root(tmp, text, stand_text)
    shot = os.path.join(tmp, 'shot.yaml')
    open(shot, 'w').write(shot_text(speed, seconds))
    cache, failed = os.path.join(tmp, 'c.h5'), os.path.join(tmp, 'f.h5')
    for f in (cache, failed):
        if os.path.exists(f): os.remove(f)
    subprocess.run(['nice', '-n', os.environ.get('TUNE_NICE', '19'), exe, 'sim', shot, '-o', cache, '--force', '--quiet', '--root', root, '--failed', failed],
                   capture_output=True, text=True)
    out = cache if os.path.exists(cache) else failed
    if not os.path.exists(out): return 0.0, 0.0
    csvtext = subprocess.run([exe, 'inspect', out, '--csv', 'actors/man/com_velocity', 'actors/man/state'], capture_output=True, text=True).stdout
    rows = list(csv.reader(io.StringIO(csvtext)))[1:]
    t = [float(r[0]) for r in rows]; vx = [float(r[1]) for r in rows]
    arc_speeds = None
    sideways = [abs(float(r[2])) for r in rows if float(r[0]) >= 1.0]
    if os.environ.get('TUNE_PATH'):  # along a path: sideways is the distance off it
        arc_channel = ['actors/man/controller/path_arc_length'] if os.environ.get('TUNE_ARC_SPEED') else []  # column 4
        position = list(csv.reader(io.StringIO(subprocess.run([exe, 'inspect', out, '--csv', 'actors/man/com'] + arc_channel, capture_output=True, text=True).stdout)))[1:]
        points = json.loads(os.environ['TUNE_PATH'])
        radius = float(os.environ.get('TUNE_CORNER', '0'))
        sideways = [path_distance(points, radius, float(r[1]), float(r[2])) for r in position if float(r[0]) >= 1.0]
        bound = float(os.environ.get('TUNE_PATH_BOUND', '0'))
        if bound > 0:  # the trial ends where the runner is first further than the bound off the path (after 1 s)
            off = [float(r[0]) for r in position if float(r[0]) >= 1.0 and path_distance(points, radius, float(r[1]), float(r[2])) > bound]
            if off:
                keep = [i for i, tt in enumerate(t) if tt <= off[0]]
                rows = [rows[i] for i in keep]; t = [t[i] for i in keep]
            # and the speed measured is the horizontal speed, not vx (the path turns)
            vx = [math.hypot(float(r[1]), float(r[2])) for r in rows]
            if os.environ.get('TUNE_ARC_SPEED'):  # "s0,s1": the speed only where the path's arc length is within [s0, s1]
                s0, s1 = (float(v) for v in os.environ['TUNE_ARC_SPEED'].split(','))
                within = [s0 <= float(r[4]) <= s1 for r in position[:len(vx)]]
                arc_speeds = [v for v, w in zip(vx, within) if w]
    global last_sideways, last_sideways_max  # mean |vy| after 1 s (with TUNE_PATH: mean distance off the path, m), for TUNE_LATERAL_WEIGHT; and the worst
    last_sideways = sum(sideways) / len(sideways) if sideways else 0.0
    last_sideways_max = max(sideways) if sideways else 0.0
    T = t[-1] if t else 0.0
    if stop_trial():  # the stop: how still, and whether the stand behaviour has it, over the last 2 s
        late = [abs(v) for tt, v in zip(t, vx) if tt >= T - 2.0]
        standing = 1.0 if rows and int(float(rows[-1][-1])) == 6 else 0.0
        return T, (sum(late) / len(late) if late else 0.0), standing
    late = [v for tt, v in zip(t, vx) if tt >= float(os.environ.get('TUNE_MEAN_FROM', '1.0'))]
    if arc_speeds is not None: late = arc_speeds  # TUNE_ARC_SPEED (0 if it never reached the arc)
    mean = sum(late) / len(late) if late else 0.0
    return T, mean

def score(exe, tmp, text, speeds, seconds):
    if os.environ.get('TUNE_SUITE'):  # scenarios of suite.py: each scores its share of the time run, + 1 if it holds
        import suite
        total, detail = 0.0, []
        nudges = [float(d) for d in os.environ.get('TUNE_NUDGES', '0').split(',')]
        chosen = [s for s in suite.SCENARIOS if s[0] in os.environ['TUNE_SUITE'].split(',')]
        for scenario in [suite.nudge(s, d) for s in chosen for d in nudges]:
            name, time, end, holds, measure = suite.run_one(exe, text, scenario)
            total += time / end + (1.0 if holds else 0.0)
            detail.append({'scenario': name, 'time': round(time, 3), 'holds': bool(holds)})
        return total, detail
    total, detail = 0.0, []
    for v in speeds:
        if stop_trial():  # time without a fall, stillness at the end, ending in 'stand' (weight TUNE_STOP_WEIGHT)
            T, still, standing = trial(exe, tmp, text, v, seconds)
            w = float(os.environ.get('TUNE_STOP_WEIGHT', '2'))
            total += T - w * still + w * standing
            detail.append({'speed': v, 'time': round(T, 3), 'late_speed': round(still, 3), 'stand': standing})
            continue
        T, mean = trial(exe, tmp, text, v, seconds)
        err = abs(mean - v) / v if T > float(os.environ.get('TUNE_MEAN_FROM', '1.0')) else 1.0
        if keyed_trial(v): err = 0.0  # a speed change: no one speed to hold
        total += T - float(os.environ.get('TUNE_SPEED_WEIGHT', '0.5')) * err * T
        total -= float(os.environ.get('TUNE_LATERAL_WEIGHT', '0')) * last_sideways * T  # m/s sideways: drift
        detail.append({'speed': v, 'time': round(T, 3), 'mean_vx': round(mean, 3), 'mean_abs_vy': round(last_sideways, 3)})
    return total, detail

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--speeds', default='4'); ap.add_argument('--seconds', type=float, default=3)
    ap.add_argument('--sweeps', type=int, default=3); ap.add_argument('--exe', default=os.path.join(ROOT, 'build-run/bin/athletics'))
    ap.add_argument('--start', default=os.path.join(ROOT, 'assets/behaviours/run.yaml'))
    ap.add_argument('--log', required=True); ap.add_argument('--best', required=True)
    ap.add_argument('--params', default='')
    a = ap.parse_args()
    speeds = [float(s) for s in a.speeds.split(',')]
    text = read_yaml(a.start)
    params = [p for p in (a.params.split(',') if a.params else SPACE) if p in SPACE]
    params = [p for p in params if re.search(r'^\s*%s:' % p, text, flags=re.M)]
    steps = {p: SPACE[p][1] for p in params}
    tmp = tempfile.mkdtemp(prefix='tune_run_')
    log = open(a.log, 'a')
    best, detail = score(a.exe, tmp, text, speeds, a.seconds)
    log.write(json.dumps({'trial': 'start', 'score': best, 'detail': detail, 'time': time.time()}) + '\n'); log.flush()
    print('start', best, detail, flush=True)
    for sweep in range(a.sweeps):
        for p in params:
            kind, step = SPACE[p][0], steps[p]
            base = get_value(text, p)
            improved = False
            for sign in (+1, -1):
                value = base * (1 + sign * step) if kind == 'mul' else base + sign * step
                cand = set_value(text, p, value)
                s, d = score(a.exe, tmp, cand, speeds, a.seconds)
                log.write(json.dumps({'sweep': sweep, 'param': p, 'value': value, 'score': s, 'detail': d}) + '\n'); log.flush()
                print(f'sweep {sweep} {p}={value:.4g}: {s:.3f} {d}', flush=True)
                if s > best + 1e-3:
                    best, text, improved = s, cand, True
                    open(a.best, 'w').write(text)
                    break
            if not improved: steps[p] = step / 2
    open(a.best, 'w').write(text)
    print('best', best, flush=True)
    shutil.rmtree(tmp, ignore_errors=True)

if __name__ == '__main__':
    main()
