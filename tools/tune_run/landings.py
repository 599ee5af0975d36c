#!/usr/bin/env python3
"""The jump stop's landings in run caches: how docs/running.md (round 20) counted them.

For each cache with a stand take-over (the `stand` state: the jump stop's landing), one line:
when the stand took over, when the trial ended, the COM's horizontal speed (forward, sideways
in the frame of the pelvis's heading) just before the take-over and 0.1 / 0.3 s after it, each
ankle's place ahead of and to the side of the COM at the take-over, and the pelvis pitch then
and its largest in the next second (deg; > 0: forward). Caches without a take-over are counted
apart. With --by-speed: the landings binned by their speed, with how many lasted to the trial's
end (a cache from `athletics sim --failed` ended in a fall; a complete cache did not).

usage: landings.py CACHE.h5... [--by-speed] [--exe ATHLETICS] [--actor man]
"""
import argparse, collections, csv, io, math, os, subprocess, sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import tune


def pitch_yaw(w, x, y, z):
    return math.degrees(math.asin(max(-1, min(1, 2 * (w * y - z * x))))), math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def landing(exe, cache, actor):
    t0 = tune.stand_time(exe, cache)
    if t0 is None: return None
    channels = ['com', 'com_velocity', 'bodies/foot_l/position', 'bodies/foot_r/position', 'bodies/pelvis/orientation']
    out = subprocess.run([exe, 'inspect', cache, '--csv'] + ['actors/%s/%s' % (actor, c) for c in channels] +
                         ['--from', str(t0 - 0.3), '--to', str(t0 + 1.5)], capture_output=True, text=True, check=True).stdout
    rows = [[float(x) for x in r] for r in list(csv.reader(io.StringIO(out)))[1:]]
    summary = subprocess.run([exe, 'inspect', cache], capture_output=True, text=True).stdout
    end = float([l for l in summary.split('\n') if l.startswith('duration')][0].split()[1])
    at = lambda t: min(rows, key=lambda r: abs(r[0] - t))
    before = at(t0 - 0.01)
    pitch0, yaw = pitch_yaw(*before[13:17])
    c, s = math.cos(yaw), math.sin(yaw)
    heading = lambda dx, dy: (c * dx + s * dy, -s * dx + c * dy)
    v0, v1, v3 = (heading(r[4], r[5]) for r in (before, at(t0 + 0.1), at(t0 + 0.3)))
    left = heading(before[7] - before[1], before[8] - before[2])
    right = heading(before[10] - before[1], before[11] - before[2])
    pitch_max = max(pitch_yaw(*r[13:17])[0] for r in rows if t0 <= r[0] <= t0 + 1.0)
    return dict(stand=t0, end=end, fell=os.path.basename(cache).startswith('f'), speed=math.hypot(*v0), v0=v0, v1=v1, v3=v3,
                left=left, right=right, pitch0=pitch0, pitch_max=pitch_max)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('caches', nargs='+')
    ap.add_argument('--by-speed', action='store_true')
    ap.add_argument('--exe', default=os.path.join(HERE, '..', '..', 'build-run', 'bin', 'athletics'))
    ap.add_argument('--actor', default='man')
    a = ap.parse_args()
    bins, without = collections.defaultdict(lambda: [0, 0]), 0
    for cache in a.caches:
        l = landing(a.exe, cache, a.actor)
        if l is None:
            without += 1
            continue
        print('%s: stand %.2f, end %.2f (%s) | v %.2f %+.2f, +0.1 s %.2f %+.2f, +0.3 s %.2f %+.2f m/s | ankles ahead L %+.2f R %+.2f, '
              'side L %+.2f R %+.2f m | pelvis pitch %.0f, max %.0f deg' % (
                  cache, l['stand'], l['end'], 'fell' if l['fell'] else 'lasted', *l['v0'], *l['v1'], *l['v3'],
                  l['left'][0], l['right'][0], l['left'][1], l['right'][1], l['pitch0'], l['pitch_max']))
        b = bins[math.floor(l['speed'] * 20) / 20]
        b[0] += 1
        b[1] += not l['fell']
    print('%d caches without a stand take-over' % without)
    if a.by_speed:
        for lo in sorted(bins):
            print('landing at %.2f-%.2f m/s: %d, %d lasted to the end' % (lo, lo + 0.05, *bins[lo]))


if __name__ == '__main__':
    main()
