#!/usr/bin/env python3
"""tools/tune_run/tune.py's key names: KEY (the base set), vSPEED:KEY (a by_speed entry outside
its tight_curve map) and vSPEED.tight:KEY (inside it) each find and set the one constant meant."""
import os, sys, unittest
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'tools', 'tune_run'))
import tune

RUN_YAML = """# run.yaml for the test
run:
  roll_gain: 1.0
  heading_bandwidth: 2.0
by_speed:
  - speed: 4.0
    roll_gain: 0.6
    heading_bandwidth: 4.0
    tight_curve:
      heading_bandwidth: 5.5
  # a comment at the entry's indentation does not end the map
      vpp_lean_gain: 1.5
    lateral_speed_gain: 0.1
  - speed: 5.0
    heading_bandwidth: 3.0
"""

class TuneKeys(unittest.TestCase):
    def test_each_name_reads_its_own_constant(self):
        self.assertEqual(tune.get_value(RUN_YAML, 'heading_bandwidth'), 2.0)
        self.assertEqual(tune.get_value(RUN_YAML, 'v4.0:heading_bandwidth'), 4.0)
        self.assertEqual(tune.get_value(RUN_YAML, 'v4.0.tight:heading_bandwidth'), 5.5)
        self.assertEqual(tune.get_value(RUN_YAML, 'v4.0:lateral_speed_gain'), 0.1)  # after the tight map
        self.assertEqual(tune.get_value(RUN_YAML, 'v5.0:heading_bandwidth'), 3.0)

    def test_setting_one_leaves_the_others(self):
        text = tune.set_value(RUN_YAML, 'v4.0.tight:heading_bandwidth', 7.25)
        text = tune.set_value(text, 'v4.0:lateral_speed_gain', 0.2)
        self.assertEqual(tune.get_value(text, 'v4.0.tight:heading_bandwidth'), 7.25)
        self.assertEqual(tune.get_value(text, 'v4.0:heading_bandwidth'), 4.0)
        self.assertEqual(tune.get_value(text, 'v4.0:lateral_speed_gain'), 0.2)
        self.assertEqual(tune.get_value(text, 'v5.0:heading_bandwidth'), 3.0)
        self.assertEqual(text.count('\n'), RUN_YAML.count('\n'))

    def test_a_key_only_in_the_tight_map_is_not_the_entrys(self):
        self.assertEqual(tune.get_value(RUN_YAML, 'v4.0.tight:vpp_lean_gain'), 1.5)
        with self.assertRaises(KeyError): tune.get_value(RUN_YAML, 'v4.0:vpp_lean_gain')
        with self.assertRaises(KeyError): tune.set_value(RUN_YAML, 'v4.0:vpp_lean_gain', 2.0)
        with self.assertRaises(KeyError): tune.get_value(RUN_YAML, 'v5.0.tight:heading_bandwidth')  # no tight map

if __name__ == '__main__':
    unittest.main()
