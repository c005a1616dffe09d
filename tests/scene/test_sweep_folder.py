#!/usr/bin/env python3
"""tools/sweep keeps one sweep per folder and a run's settings with its folder.

- A second sweep into a folder that a running sweep holds stops at once (exit 2), naming the
  folder and the pid of the sweep holding it, and touches nothing; with --wait it waits until
  that sweep has ended, then goes on.  (Before the lock both ran into the same run folder, and
  run.wall.dat held one run followed by rows of the other: 111 % progress.)
- A sweep whose settings differ from those a run of the folder was made with stops before it
  starts anything (exit 2), naming the run, the setting and both values; a finished run was
  silently counted as done before.
"""
import glob
import json
import os
import signal
import subprocess
import sys
import time
import unittest

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(TOP, "tools", "sweep")
DECK = os.path.join(TOP, "examples", "shearcell", "in.shearcell")
from grancohesive import lammps_run

# long enough to be still running whatever the load (the test kills it): 30 discs
LONG = ["--var", "NT", "5", "--set", "steps", "100000000", "--set", "thermo", "100000"]
LIMIT = 600        # seconds to wait for a sweep to get somewhere: for a hang only


def command(folder, *args):
    return [sys.executable, SWEEP, DECK, folder] + list(args)


def sweep(folder, *args):
    out = subprocess.run(command(folder, *args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, timeout=1200, env=lammps_run.environment())
    print(out.stdout + out.stderr)
    return out


def read(path):
    with open(path) as f:
        return f.read()


def wait_for(what, test):
    t0 = time.time()
    while time.time() - t0 < LIMIT:
        if test():
            return True
        time.sleep(0.1)
    raise AssertionError(f"waited {LIMIT} s for {what}")


class Background:
    """A sweep in the background, in a process group of its own (killed with its runs at the
    end), its output in a file."""

    def __init__(self, folder, *args):
        self.log = folder + f".{len(glob.glob(folder + '.*.txt'))}.txt"
        with open(self.log, "w") as out:
            self.proc = subprocess.Popen(command(folder, *args), stdout=out, stderr=subprocess.STDOUT,
                                         start_new_session=True, env=lammps_run.environment())

    def output(self):
        return read(self.log)

    def kill(self):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
        self.proc.wait()


class SweepFolder(unittest.TestCase):
    def test_second_sweep_refused_while_one_runs(self):
        with lammps_run.scratch("sweepfolder-") as top:
            folder = os.path.join(top, "sweep")
            first = Background(folder, *LONG)
            second = None
            try:
                lock = os.path.join(folder, "sweep.lock")
                wait_for("the first sweep to start its run",
                         lambda: os.path.exists(os.path.join(folder, "NT5", "run.wall.dat")))
                # it took the lock before it started anything
                self.assertTrue(os.path.exists(lock), "no DIR/sweep.lock")
                self.assertEqual(read(lock).split("\n")[0], str(first.proc.pid))
                params = read(os.path.join(folder, "NT5", "params.json"))
                # the same folder, another number of steps: refused at once
                other = sweep(folder, "--var", "NT", "5", "--set", "steps", "300")
                self.assertEqual(other.returncode, 2)
                self.assertIn(f"sweep: {folder} is in use by another sweep (pid {first.proc.pid}",
                              other.stderr)
                self.assertIn("--wait", other.stderr)
                self.assertNotIn("runs,", other.stdout, "the second sweep must not start")
                self.assertEqual(read(os.path.join(folder, "NT5", "params.json")), params)
                self.assertIsNone(first.proc.poll(), "the first sweep goes on")
                # --status names the sweep that holds the folder
                status = subprocess.run([sys.executable, SWEEP, "--status", folder], text=True,
                                        stdout=subprocess.PIPE, timeout=60).stdout
                print(status)
                self.assertIn(f"a sweep is running here (pid {first.proc.pid}", status)
                # --wait: waits for the first to end, then takes over its unfinished run
                second = Background(folder, *LONG, "--wait")
                wait_for("the second sweep to wait", lambda: "waiting for it to end" in second.output())
                self.assertIn(f"is in use by another sweep (pid {first.proc.pid}", second.output())
                self.assertNotIn("runs,", second.output())
                first.kill()
                wait_for("the second sweep to start", lambda: "1 runs, 0 already done, 1 to run"
                         in second.output())
                self.assertIn(f"sweep: {folder} is free, starting", second.output())
                wait_for("the second sweep to hold the lock", lambda:
                         read(lock).split("\n")[0] == str(second.proc.pid))
            finally:
                first.kill()
                if second:
                    second.kill()
                    print(second.output())
                print(first.output())
                wait_for("the killed sweeps' runs to end", lambda: not lammps_run.processes_in(top))

    def test_other_settings_refused(self):
        with lammps_run.scratch("sweepfolder-") as top:
            folder = os.path.join(top, "sweep")
            base = ["--var", "NT", "5,6", "--set", "steps", "300", "--set", "thermo", "100"]
            first = sweep(folder, *base)
            self.assertEqual(first.returncode, 0)
            wall = os.path.join(folder, "NT6", "run.wall.dat")
            kept = (os.path.getmtime(wall), read(wall))
            # another number of steps for runs that exist: refused, each setting named
            again = sweep(folder, "--var", "NT", "5,6", "--set", "steps", "600", "--set", "thermo", "100")
            self.assertEqual(again.returncode, 2)
            self.assertIn(f"{os.path.join(folder, 'NT5')}: steps = 300 there, 600 here", again.stderr)
            self.assertIn(f"{os.path.join(folder, 'NT6')}: steps = 300 there, 600 here", again.stderr)
            self.assertNotIn("already done", again.stdout)
            # a variable set only now, one left out now, another deck
            vnoise = sweep(folder, "--var", "NT", "6", "--set", "steps", "300", "--set", "vnoise", "0.01")
            self.assertEqual(vnoise.returncode, 2)
            self.assertIn("thermo = 100 there, not set here", vnoise.stderr)
            self.assertIn("vnoise = not set there, 0.01 here", vnoise.stderr)
            deck3 = os.path.join(TOP, "examples", "shearcell", "in.shearcell3d")
            out = subprocess.run([sys.executable, SWEEP, deck3, folder] + base, text=True,
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=1200)
            self.assertEqual(out.returncode, 2)
            self.assertIn(f"deck {os.path.realpath(DECK)} there, {os.path.realpath(deck3)} here", out.stderr)
            self.assertEqual((os.path.getmtime(wall), read(wall)), kept)
            # an unfinished run too: it would be continued, or started again, with other steps
            os.remove(os.path.join(folder, "NT6", "done"))
            unfinished = sweep(folder, "--var", "NT", "6", "--set", "steps", "600", "--set", "thermo", "100")
            self.assertEqual(unfinished.returncode, 2)
            self.assertIn("steps = 300 there, 600 here", unfinished.stderr)
            self.assertEqual(json.loads(read(os.path.join(folder, "NT6", "params.json")))["steps"], "300")
            # the same settings: the sweep goes on, and a new run beside the old ones is fine
            same = sweep(folder, "--var", "NT", "5,6,7", "--set", "steps", "300", "--set", "thermo", "100")
            self.assertEqual(same.returncode, 0)
            self.assertIn("3 runs, 1 already done, 2 to run", same.stdout)


if __name__ == "__main__":
    unittest.main()
