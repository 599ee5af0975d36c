#!/usr/bin/env python3
"""What the feet do, sample by sample, in a run cache: for reading a stop's landing and the stand
that takes it over (docs/running.md, round 12).

Per printed sample: the COM (x y z, m) and its horizontal velocity (m/s), each ankle's place
(x y, m: the foot segment's origin), each foot's vertical ground force split into the foot's
four spheres (heel and ball) and the toe tip (N), each heel's height (m: the medial heel
sphere's recorded position, -0.01 to -0.02 while the heel carries load, so read it against that)
and the controller state (its index: `athletics inspect --events` names them).

The toe tips count: round 11 read only the foot spheres, and missed that the first foot down
stood on its toe tip, heel 8 cm up.

usage: landing.py CACHE.h5 FROM TO [EVERY] [--actor NAME] [--exe ATHLETICS]
  FROM TO  seconds; EVERY: print every EVERYth sample (default 6, 25 ms at 240 Hz)
"""
import argparse, csv, io, os, subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
SPHERES = ('heel_medial', 'heel_lateral', 'ball_medial', 'ball_lateral')


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('cache')
    ap.add_argument('start', type=float)
    ap.add_argument('end', type=float)
    ap.add_argument('every', type=int, nargs='?', default=6)
    ap.add_argument('--actor', default='man')
    ap.add_argument('--exe', default=os.path.join(HERE, '..', '..', 'build-run', 'bin', 'athletics'))
    args = ap.parse_args()
    a = 'actors/%s/' % args.actor
    channels = [a + 'com', a + 'com_velocity', a + 'bodies/foot_l/position', a + 'bodies/foot_r/position']
    for side in 'lr':
        channels += [a + 'contacts/foot_%s_%s/force' % (side, s) for s in SPHERES]
    channels += [a + 'contacts/toes_l_toe_tip/force', a + 'contacts/toes_r_toe_tip/force',
                 a + 'contacts/foot_l_heel_medial/position', a + 'contacts/foot_r_heel_medial/position', a + 'state']
    out = subprocess.run([args.exe, 'inspect', args.cache, '--csv'] + channels + ['--from', str(args.start), '--to', str(args.end)],
                         capture_output=True, text=True, check=True).stdout
    rows = list(csv.reader(io.StringIO(out)))
    column = {name: i for i, name in enumerate(rows[0])}

    def value(row, channel, component):
        return float(row[column[a + channel + '.' + component]])

    def foot_load(row, side):
        return sum(value(row, 'contacts/foot_%s_%s/force' % (side, s), 'z') for s in SPHERES)

    print('    time | COM x      y      z     | vx    vy    | left ankle x  y | right ankle x y | '
          'foot N  L    R | toe N  L    R | heel z L  R    | state')
    state = column[a + 'state']  # (a one-column channel: no component)
    for row in rows[1::args.every]:
        print('%8.4f | %7.3f %6.3f %5.3f | %+5.2f %+5.2f | %7.3f %+6.3f | %7.3f %+6.3f | %6.0f %4.0f | %5.0f %4.0f | %6.3f %6.3f | %d' % (
            float(row[0]), value(row, 'com', 'x'), value(row, 'com', 'y'), value(row, 'com', 'z'),
            value(row, 'com_velocity', 'x'), value(row, 'com_velocity', 'y'),
            value(row, 'bodies/foot_l/position', 'x'), value(row, 'bodies/foot_l/position', 'y'),
            value(row, 'bodies/foot_r/position', 'x'), value(row, 'bodies/foot_r/position', 'y'),
            foot_load(row, 'l'), foot_load(row, 'r'),
            value(row, 'contacts/toes_l_toe_tip/force', 'z'), value(row, 'contacts/toes_r_toe_tip/force', 'z'),
            value(row, 'contacts/foot_l_heel_medial/position', 'z'), value(row, 'contacts/foot_r_heel_medial/position', 'z'),
            int(float(row[state]))))


if __name__ == '__main__':
    main()
