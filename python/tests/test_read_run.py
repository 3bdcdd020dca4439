"""The researchers' package on a real run: tools/helmsman-run runs thesis case
5.1.9 (head-on, rule 14) in lock-step for 30 s with the binaries of
$HELMSMAN_BUILD_DIR, and the tables read from its log are checked against the
run folder's trajectories.csv and events.csv and against what the case must
show (a rule 14 situation, one state per ship per tick). A second, real-time
run checks the commanded columns of trajectories.csv for a manual order."""

import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import unittest

import pandas as pd

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKOUT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(CHECKOUT, "python"))

import helmsman  # noqa: E402
from helmsman import logfile  # noqa: E402

DURATION_S = 30
SCENARIO = os.path.join(CHECKOUT, "scenarios", "evaluation", "case_5_1_09_rule14.yaml")


def build_dir():
    d = os.environ.get("HELMSMAN_BUILD_DIR") or os.path.join(CHECKOUT, "build")
    if not os.path.isfile(os.path.join(d, "bin", "sim_process")):
        raise RuntimeError("%s/bin/sim_process missing: build first or set HELMSMAN_BUILD_DIR" % d)
    return d


def append_event(path, channel, data):
    """Appends one event in the LCM log format (as lcm::LogFile writes it)."""
    ch = channel.encode()
    with open(path, "ab") as f:
        f.write(struct.pack(">IqqII", logfile.MAGIC, 0, 0, len(ch), len(data)) + ch + data)


class RealRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="helmsman_python_")
        out = subprocess.run(
            [os.path.join(CHECKOUT, "tools", "helmsman-run"), SCENARIO, "--build-dir", build_dir(),
             "--runs-dir", cls.tmp, "--duration-s", str(DURATION_S), "--quiet", "--full-debug"],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
        if out.returncode != 0:
            raise RuntimeError("helmsman-run failed (%d):\n%s" % (out.returncode, out.stdout))
        cls.folder = out.stdout.strip().splitlines()[-1]
        cls.rec = helmsman.read_run(cls.folder)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_states_match_trajectories_csv(self):
        csv = pd.read_csv(os.path.join(self.folder, "trajectories.csv"), float_precision="round_trip")
        states = self.rec.states
        self.assertEqual(len(states), len(csv))
        self.assertEqual(set(states["ship"]), {"own", "other"})
        self.assertEqual(states["tick"].nunique(), DURATION_S * 10 + 1)
        # Same rows in the same order; the CSV prints round-trip numbers, so equal to the bit.
        for col in ["t_s", "ship", "x_m", "y_m", "heading_rad", "speed_mps", "length_m", "beam_m", "control_mode",
                    "type"]:
            self.assertEqual(list(states[col]), list(csv[col]), col)
        self.assertEqual(list(states["collided"].astype(int)), list(csv["collided"]))
        # One tick by hand: 20 s in, both ships where the CSV says.
        at = states[states["t_s"] == 20.0].set_index("ship")
        row = csv[csv["t_s"] == 20.0].set_index("ship")
        for ship in ["own", "other"]:
            self.assertEqual(at.loc[ship, "x_m"], row.loc[ship, "x_m"])
            self.assertEqual(at.loc[ship, "y_m"], row.loc[ship, "y_m"])
        # The course keeper went straight at 10 m/s on heading 3.0 from (200, 0).
        self.assertAlmostEqual(at.loc["other", "x_m"], 200 + 10 * 20 * math.cos(3.0), delta=1e-6)
        self.assertAlmostEqual(at.loc["other", "y_m"], 10 * 20 * math.sin(3.0), delta=1e-6)
        self.assertTrue((states[states["ship"] == "other"]["control_mode"] == "course_keeping").all())
        self.assertTrue((states[states["ship"] == "own"]["control_mode"] == "autonomous").all())

    def test_commanded_columns_are_the_autonomy_commands(self):
        csv = pd.read_csv(os.path.join(self.folder, "trajectories.csv"), float_precision="round_trip")
        own = csv[csv["ship"] == "own"].reset_index(drop=True)
        cmds = self.rec.commands
        # One per tick in lock-step; the last state's answer races RUN_END.
        ticks = list(cmds["tick"])
        self.assertIn(ticks, (list(range(DURATION_S * 10)), list(range(DURATION_S * 10 + 1))))
        self.assertEqual(len(own), DURATION_S * 10 + 1)
        # Row k shows the command answering tick k; the last row the one before.
        rows = list(own.itertuples())
        for k, row in enumerate(rows):
            c = next(cmds[cmds["tick"] == min(k, DURATION_S * 10 - 1)].itertuples())
            course = math.remainder(c.psi_target_rad, 2 * math.pi)
            self.assertAlmostEqual(row.commanded_course_rad, course, delta=1e-12)
            self.assertEqual(row.commanded_speed_mps, min(max(c.v_target_mps, -2.0), 10.0))
        other = csv[csv["ship"] == "other"]
        self.assertTrue((other["commanded_course_rad"] == 3.0).all())
        self.assertTrue((other["commanded_speed_mps"] == 10.0).all())

    def test_events_match_events_csv_and_hold_the_situation(self):
        csv = pd.read_csv(os.path.join(self.folder, "events.csv"), keep_default_na=False,
                          float_precision="round_trip")
        ev = self.rec.events
        self.assertEqual(list(ev.columns), list(csv.columns))
        self.assertEqual(ev.to_dict("records"), csv.to_dict("records"))
        sit = ev[(ev["kind"] == "situation_start") & (ev["ship"] == "own")]
        self.assertEqual(list(sit["rule"]), ["rule14"])
        self.assertEqual(list(sit["other"]), ["other"])
        self.assertEqual(list(ev["kind"])[-1], "run_end")
        self.assertEqual(ev["t_s"].iloc[-1], float(DURATION_S))

    def test_situations_debug_and_plans(self):
        run = self.rec
        # --full-debug: one per planned tick, own only (the course keeper does
        # not plan); the last state's cycle races RUN_END.
        self.assertIn(len(run.debug), (DURATION_S * 10, DURATION_S * 10 + 1))
        self.assertEqual(set(run.debug["ship"]), {"own"})
        first = run.situations[run.situations["tick"] == 0]
        self.assertEqual(first[["ship", "rule", "other_ship", "role"]].values.tolist(),
                         [["own", "rule14", "other", "give_way"]])
        self.assertGreater(first["t_cpa_s"].iloc[0], 0)
        # The chosen plan starts where the ship is.
        s0 = run.states[(run.states["tick"] == 100) & (run.states["ship"] == "own")].iloc[0]
        p0 = run.plans[(run.plans["tick"] == 100)].iloc[0]
        self.assertEqual(p0["node_t_s"], 0.0)
        self.assertAlmostEqual(p0["x_m"], s0["x_m"], delta=1e-9)
        self.assertAlmostEqual(p0["y_m"], s0["y_m"], delta=1e-9)
        self.assertEqual(run.num_undecodable, 0)
        self.assertEqual(run.trailing_bytes, 0)
        self.assertEqual(run.scenario.name, "case_5_1_09_rule14")

    def test_undecodable_and_cut_off_events_are_skipped_and_counted(self):
        log = os.path.join(self.tmp, "damaged.lcmlog")
        shutil.copy(os.path.join(self.folder, "run.lcmlog"), log)
        append_event(log, "WORLD_STATE", b"\x01\x02\x03 not a world_state_t")
        append_event(log, "EVENTS", b"")
        append_event(log, "SOMETHING_ELSE", b"ignored")
        with open(log, "ab") as f:
            f.write(struct.pack(">Iqq", logfile.MAGIC, 0, 0) + b"\x00\x00")  # a cut-off event
        run = helmsman.read_run(log, debug=False)
        self.assertEqual(run.num_undecodable, 2)
        self.assertEqual(dict(run.undecodable), {"WORLD_STATE": 1, "EVENTS": 1})
        self.assertEqual(run.trailing_bytes, 4 + 8 + 8 + 2)
        self.assertTrue(run.states.equals(self.rec.states))
        self.assertTrue(run.events.equals(self.rec.events))
        self.assertEqual(len(run.debug), 0)

    def test_lcm_bindings_read_the_same(self):
        if not logfile.lcm_available():
            self.skipTest("LCM's Python bindings are not installed (pip install lcm)")
        run = helmsman.read_run(self.folder, reader="lcm")
        self.assertEqual(run.reader, "lcm")
        self.assertTrue(run.states.equals(self.rec.states))
        self.assertTrue(run.events.equals(self.rec.events))
        self.assertTrue(run.situations.equals(self.rec.situations))


class ManualOrder(unittest.TestCase):
    """A real-time run of a manually steered ship; helmsman_ctl orders course
    090 (east) at 6 m/s while it runs. trajectories.csv must show the order
    from the tick the simulator applies it on, and the ship then turn."""

    def test_commanded_course_follows_the_order(self):
        tmp = tempfile.mkdtemp(prefix="helmsman_python_manual_")
        self.addCleanup(shutil.rmtree, tmp, True)
        bdir = build_dir()
        launcher = subprocess.Popen(
            [os.path.join(CHECKOUT, "tools", "helmsman-run"),
             os.path.join(CHECKOUT, "tests", "integration", "scenarios", "manual.yaml"), "--build-dir", bdir,
             "--runs-dir", tmp, "--realtime", "--speed-factor", "10", "--duration-s", "30", "--quiet"],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.addCleanup(launcher.kill)
        # Wait for the first world states in the growing log, then give the order.
        folder = None
        for _ in range(600):
            runs = [os.path.join(tmp, d) for d in os.listdir(tmp)]
            log = runs and os.path.join(runs[0], "run.lcmlog")
            if log and os.path.isfile(log) and os.path.getsize(log) > 0:
                try:
                    if len(helmsman.read_run(log, debug=False).states) >= 10:
                        folder = runs[0]
                        break
                except (ValueError, helmsman.LogError):
                    pass
            time.sleep(0.05)
        self.assertIsNotNone(folder, "no world states logged")
        ctl = subprocess.run([os.path.join(bdir, "bin", "helmsman_ctl"), "--run", folder, "manual", "trainee", "90",
                              "6"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=30)
        self.assertEqual(ctl.returncode, 0, ctl.stdout)
        out, _ = launcher.communicate(timeout=120)
        self.assertEqual(launcher.returncode, 0, out)

        csv = pd.read_csv(os.path.join(folder, "trajectories.csv"), float_precision="round_trip")
        self.assertTrue((csv["control_mode"] == "manual").all())
        ordered = (csv["commanded_course_rad"] == 0.0) & (csv["commanded_speed_mps"] == 6.0)
        initial = (csv["commanded_course_rad"] == math.pi / 2) & (csv["commanded_speed_mps"] == 3.0)
        self.assertTrue((ordered | initial).all())
        self.assertTrue(initial.iloc[0] and ordered.iloc[-1])
        k = int(ordered.values.argmax())  # first row of the order; all after it too
        self.assertTrue(ordered.iloc[k:].all())
        self.assertTrue(initial.iloc[:k].all())
        # Up to the order's row the ship kept its initial heading; two rows on it turns east.
        self.assertTrue((csv["heading_rad"].iloc[:k + 1] == math.pi / 2).all())
        self.assertLess(csv["heading_rad"].iloc[k + 2], math.pi / 2)
        self.assertAlmostEqual(csv["heading_rad"].iloc[-1], 0.0, delta=1e-9)
        self.assertAlmostEqual(csv["speed_mps"].iloc[-1], 6.0, delta=1e-9)
        events = pd.read_csv(os.path.join(folder, "events.csv"), keep_default_na=False)
        changed = events[events["kind"] == "control_changed"]
        self.assertEqual(list(changed["ship"]), ["trainee"])


class BadInput(unittest.TestCase):
    def test_not_a_log(self):
        with tempfile.NamedTemporaryFile(suffix=".lcmlog") as f:
            f.write(b"name: not a log\n")
            f.flush()
            with self.assertRaisesRegex(helmsman.LogError, "not an LCM log file"):
                helmsman.read_run(f.name)
        with self.assertRaisesRegex(helmsman.LogError, "no such file"):
            helmsman.read_run("/nonexistent/run.lcmlog")

    def test_wrong_types_folder_is_named(self):
        env = dict(os.environ, HELMSMAN_LCMTYPES_PYTHON="/nonexistent/python")
        out = subprocess.run([sys.executable, "-c", "import helmsman; helmsman.types()"], env=env,
                             cwd=os.path.join(CHECKOUT, "python"), stderr=subprocess.PIPE, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("HELMSMAN_LCMTYPES_PYTHON: no helmsman_lcmtypes/helmsman/__init__.py in /nonexistent/python",
                      out.stderr)


if __name__ == "__main__":
    unittest.main()
