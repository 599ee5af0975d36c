#!/usr/bin/env python3
"""Print selected channels of a run cache every S seconds between T0 and T1.
usage: trace.py CACHE.h5 T0 T1 S   (EXE: the athletics binary, default build-run/bin/athletics)"""
import csv, io, os, subprocess, sys, math
cache, t0, t1, every = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
exe = os.environ.get("EXE", "build-run/bin/athletics")
chan = ['actors/man/state', 'actors/man/com_velocity', 'actors/man/com', 'actors/man/contact_force',
        'actors/man/joints/hip_l/angle', 'actors/man/joints/hip_r/angle', 'actors/man/joints/knee_l/angle',
        'actors/man/joints/knee_r/angle', 'actors/man/joints/ankle_l/angle', 'actors/man/joints/ankle_r/angle',
        'actors/man/bodies/pelvis/orientation', 'actors/man/joints/ankle_l/torque', 'actors/man/joints/ankle_r/torque',
        'actors/man/joints/knee_l/torque', 'actors/man/joints/knee_r/torque']
out = subprocess.run([exe, 'inspect', cache, '--csv'] + chan + ['--from', str(t0), '--to', str(t1)], capture_output=True, text=True, check=True).stdout
rows = list(csv.reader(io.StringIO(out)))
head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
col = {h.split('/')[-1]: i for i, h in enumerate(head)}
names = ['flight', 'load', 'heel', 'h+t', 'toe', 'unld', 'stand', 'start']
d = math.degrees
print(" t     st    vx    vz   comz  Fz    hipLp hipRp hipLr kneL kneR ankL ankR  pitch roll  tqAnkL tqAnkR tqKnL tqKnR")
nxt = t0
for r in data:
    g = lambda k: r[col[k]]
    if g('time') + 1e-9 < nxt: continue
    nxt += every
    w, x, y, z = g('orientation.w'), g('orientation.x'), g('orientation.y'), g('orientation.z')
    pitch = math.asin(max(-1, min(1, 2 * (w * y - z * x)))); roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    print(f"{g('time'):5.3f} {names[int(g('state'))]:5s} {g('com_velocity.x'):5.2f} {g('com_velocity.z'):5.2f} {g('com.z'):5.3f} {g('contact_force.z'):5.0f}"
          f" {d(g('angle.hip_l_pitch')):5.0f} {d(g('angle.hip_r_pitch')):5.0f} {d(g('angle.hip_l_roll')):5.0f} {d(g('angle.knee_l_pitch')):4.0f} {d(g('angle.knee_r_pitch')):4.0f}"
          f" {d(g('angle.ankle_l_pitch')):4.0f} {d(g('angle.ankle_r_pitch')):4.0f} {d(pitch):5.1f} {d(roll):5.1f} {g('torque.ankle_l_pitch'):6.0f} {g('torque.ankle_r_pitch'):6.0f} {g('torque.knee_l_pitch'):6.0f} {g('torque.knee_r_pitch'):6.0f}")
