#!/usr/bin/env python3
"""Summarise a run cache: COM height/speed per 0.25 s, stride figures, final state.
usage: summary.py CACHE.h5 [ATHLETICS_BIN] [--every S]"""
import csv, io, subprocess, sys, math
import os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cache_events import touchdowns_and_liftoffs

cache = sys.argv[1]
exe = sys.argv[2] if len(sys.argv) > 2 and not sys.argv[2].startswith('--') else 'build-run/bin/athletics'
every = 0.25
if '--every' in sys.argv: every = float(sys.argv[sys.argv.index('--every') + 1])
chan = ['actors/man/com', 'actors/man/com_velocity', 'actors/man/bodies/pelvis/position', 'actors/man/state',
        'actors/man/bodies/pelvis/orientation']
out = subprocess.run([exe, 'inspect', cache, '--csv'] + chan, capture_output=True, text=True, check=True).stdout
rows = list(csv.reader(io.StringIO(out)))
head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
col = {h: i for i, h in enumerate(head)}
def c(name): return [r[col[name]] for r in data]
t = c('time'); vx = c('actors/man/com_velocity.x'); vy = c('actors/man/com_velocity.y'); z = c('actors/man/com.z')
px = c('actors/man/bodies/pelvis/position.x'); py = c('actors/man/bodies/pelvis/position.y'); pz = c('actors/man/bodies/pelvis/position.z')
nxt = 0
for i in range(len(t)):
    if t[i] >= nxt - 1e-9:
        print(f"t={t[i]:6.2f} com_z={z[i]:.3f} pelvis=({px[i]:6.2f},{py[i]:5.2f},{pz[i]:.3f}) v=({vx[i]:5.2f},{vy[i]:5.2f})")
        nxt += every
T = t[-1]
def mean(a, b):
    idx = [i for i in range(len(t)) if a <= t[i] <= b]
    return sum(vx[i] for i in idx) / max(1, len(idx))
print(f"duration {T:.2f} s; mean vx over last half {mean(T/2, T):.3f} m/s; over all {mean(0, T):.3f}")
# stride figures from events
td, lo = touchdowns_and_liftoffs(exe, cache)
stance = [l - d for d in td for l in lo if l > d and not any(d < d2 < l for d2 in td)]
flight = [d - l for l in lo for d in td if d > l and not any(l < l2 < d for l2 in lo)]
if td and len(td) > 2:
    steps = [td[i+1] - td[i] for i in range(len(td)-1)]
    print(f"steps {len(td)}; stance mean {sum(stance)/max(1,len(stance)):.3f} s; flight mean {sum(flight)/max(1,len(flight)):.3f} s; step period {sum(steps)/len(steps):.3f} s -> {len(steps)/sum(steps):.2f} steps/s")
