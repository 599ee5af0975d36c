"""Touchdown and liftoff times of a run cache, from `athletics inspect --events`."""
import subprocess


def touchdowns_and_liftoffs(exe, cache):
    """(touchdowns, liftoffs) in seconds: flight -> loading and unloading -> flight."""
    lines = subprocess.run([exe, 'inspect', cache, '--events'], capture_output=True, text=True).stdout.split('\n')
    td, lo = [], []
    for line in lines:
        p = line.split()
        if len(p) >= 5 and p[2] == 'flight' and p[4] == 'loading': td.append(float(p[0]))
        if len(p) >= 5 and p[2] == 'unloading' and p[4] == 'flight': lo.append(float(p[0]))
    return td, lo
