#!/usr/bin/env python3
"""Per stance of a run cache: touchdown/liftoff time, stance leg, ankle x minus COM x at
touchdown and liftoff, COM height and velocity, pelvis pitch, whole-body angular momentum
about y (forward pitch > 0), and the stance hip pitch torque (peak, and the fraction of the
stance spent at the 250 N m limit).
usage: steps.py CACHE.h5 [ATHLETICS_BIN]"""
import csv, io, math, subprocess, sys
import os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cache_events import touchdowns_and_liftoffs

cache = sys.argv[1]
exe = sys.argv[2] if len(sys.argv) > 2 else 'build-run/bin/athletics'
chan = ['actors/man/com', 'actors/man/com_velocity', 'actors/man/angular_momentum', 'actors/man/state',
        'actors/man/bodies/pelvis/orientation', 'actors/man/bodies/foot_l/position', 'actors/man/bodies/foot_r/position',
        'actors/man/joints/hip_l/torque', 'actors/man/joints/hip_r/torque', 'actors/man/joints/knee_l/angle',
        'actors/man/joints/knee_r/angle', 'actors/man/contact_force']
out = subprocess.run([exe, 'inspect', cache, '--csv'] + chan, capture_output=True, text=True, check=True).stdout
rows = list(csv.reader(io.StringIO(out)))
head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
col = {h: i for i, h in enumerate(head)}
def g(r, name): return r[col['actors/man/' + name]] if name != 'time' else r[col['time']]
def pitch(r):
    w, x, y, z = (g(r, 'bodies/pelvis/orientation.' + k) for k in 'wxyz')
    return math.degrees(math.asin(max(-1, min(1, 2 * (w * y - z * x)))))
t = [g(r, 'time') for r in data]
def at(time):
    return min(range(len(t)), key=lambda i: abs(t[i] - time))
td, lo = touchdowns_and_liftoffs(exe, cache)
# The start is in mid-stance on the left leg.
stances = []
for d in [0.0] + td:
    after = [l for l in lo if l > d]
    stances.append((d, after[0] if after else t[-1]))
print(" leg   td     lo    ts   | dx_td  dx_lo  (ankle-COM, m) | z_td  vx_td vz_td vz_lo | pitch_td pitch_lo  Ly_td  Ly_lo | hipTq max  %sat  knee_td")
for k, (d, l) in enumerate(stances):
    leg = 'l' if k % 2 == 0 else 'r'
    i, j = at(d), at(l)
    rng = [r for r in data if d <= g(r, 'time') <= l]
    key = 'hip_%s_pitch' % leg
    tq = [g(r, 'joints/hip_%s/torque.%s' % (leg, key)) for r in rng]
    sat = sum(1 for x in tq if abs(x) > 249) / max(1, len(tq))
    mx = max(tq, key=abs) if tq else 0
    dx = lambda r: g(r, 'bodies/foot_%s/position.x' % leg) - g(r, 'com.x')
    print(f"  {leg}  {d:5.3f}  {l:5.3f} {l-d:5.3f} | {dx(data[i]):6.3f} {dx(data[j]):6.3f}              | {g(data[i],'com.z'):5.3f} {g(data[i],'com_velocity.x'):5.2f} {g(data[i],'com_velocity.z'):5.2f} {g(data[j],'com_velocity.z'):5.2f} |"
          f" {pitch(data[i]):7.1f} {pitch(data[j]):7.1f} {g(data[i],'angular_momentum.y'):6.1f} {g(data[j],'angular_momentum.y'):6.1f} | {mx:7.0f} {100*sat:5.0f}  {math.degrees(g(data[i],'joints/knee_%s/angle.knee_%s_pitch'%(leg,leg))):5.1f}")
