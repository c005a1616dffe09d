#!/usr/bin/env python3
"""tools/sweep killed with SIGKILL in the middle of a run, then started again with the same
command: the run continues from its newest complete restart file, and every output file and
restart file of the sweep ends byte for byte as in a sweep that was never interrupted.

  test_sweep_kill.py [--np N] [--group]
--group kills the sweep's whole process group (as a lost node would); by default only the
sweep process itself, whose runs must then die with it (they would go on writing otherwise).
"""
import argparse
import filecmp
import glob
import os
import signal
import subprocess
import sys
import time

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run  # noqa: E402

SWEEP = os.path.join(TOP, "tools", "sweep")
DECK = os.path.join(TOP, "examples", "shearcell", "in.shearcell")
from test_checkpoint import check, report  # noqa: E402


# the kill must land in the middle of NT9: it comes as soon as the first restart file (step 1000)
# is complete, and 60 chunks leave a loaded machine time to deliver it.  A run that ends at step
# STEPS after its sweep was killed is a rank that outlived mpirun (as Open MPI's ranks did before
# tools/lmp gave them a parent-death signal)
STEPS = 60000
# the outputs and restart files (and whatever goes with them, such as the decks' settings records
# run.restart.N.settings: compared too)
OUTPUTS = ("run.wall.dat", "run.layers.dat", "run.restart.1", "run.restart.2")


def command(folder, np):
    return [sys.executable, SWEEP, DECK, folder, "--var", "NT", "9,10", "--set", "steps", str(STEPS),
            "--set", "restartevery", "1000", "--set", "layerevery", "1000", "--set", "thermo", "5000",
            "--np", str(np), "--every", "5"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--group", action="store_true")
    args = ap.parse_args()
    with lammps_run.scratch("sweepkill-") as top:
        ref, killed = os.path.join(top, "ref"), os.path.join(top, "killed")
        out = subprocess.run(command(ref, args.np), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, timeout=1800, env=lammps_run.environment())
        print(out.stdout)
        check(out.returncode == 0 and "finished, 0 failed" in out.stdout, "the uninterrupted sweep")

        log = open(os.path.join(top, "killed.txt"), "w")
        proc = subprocess.Popen(command(killed, args.np), stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True, env=lammps_run.environment())
        run = os.path.join(killed, "NT9")
        t0 = time.time()
        while time.time() - t0 < 1200:
            if any(lammps_run.restart_step(p) for p in glob.glob(os.path.join(run, "run.restart.*"))):
                break
            if proc.poll() is not None:
                break
            time.sleep(0.02)
        if args.group:
            os.killpg(proc.pid, signal.SIGKILL)
        else:
            os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
        log.close()
        t0 = time.time()
        while lammps_run.processes_in(killed) and time.time() - t0 < 60:
            time.sleep(0.2)
        check(not lammps_run.processes_in(killed), "no run of the killed sweep goes on")
        step = max([lammps_run.restart_step(p) or 0 for p in glob.glob(os.path.join(run, "run.restart.*"))] + [0])
        check(0 < step < STEPS and not os.path.exists(os.path.join(run, "done")),
              f"killed in the middle of NT9 (its newest restart file: step {step} of {STEPS})")

        status = subprocess.run([sys.executable, SWEEP, "--status", killed], stdout=subprocess.PIPE,
                                text=True, timeout=60).stdout
        print(status)
        check("NT9: step" in status and "last restart file run.restart." in status,
              "--status shows NT9's last restart file")

        again = subprocess.run(command(killed, args.np), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, timeout=1800, env=lammps_run.environment())
        print(again.stdout)
        check(again.returncode == 0 and "finished, 0 failed" in again.stdout, "the sweep started again")
        check("NT9: resuming from run.restart." in again.stdout, "NT9 continues from a restart file")
        log9 = open(os.path.join(killed, "NT9", "log.lammps")).read()
        check("resuming from run.restart." in log9 and f"at step {step} of {STEPS}" in log9,
              f"... from the newest one: its deck says 'at step {step} of {STEPS}'")
        check(os.path.exists(os.path.join(killed, "NT9", "log.lammps.1")),
              "... and the log of the killed attempt is kept as log.lammps.1")
        for name in ("NT9", "NT10"):
            files = sorted(os.path.basename(p) for p in glob.glob(os.path.join(ref, name, "run.*")))
            check(files == sorted(os.path.basename(p) for p in glob.glob(os.path.join(killed, name, "run.*")))
                  and set(OUTPUTS) <= set(files), f"{name}: the same files ({' '.join(files)})")
            differ = [f for f in files if not filecmp.cmp(os.path.join(ref, name, f),
                                                           os.path.join(killed, name, f), shallow=False)]
            check(not differ, f"{name}: byte for byte as in the uninterrupted sweep"
                  + (f" (differ: {' '.join(differ)})" if differ else ""))
    return report()


if __name__ == "__main__":
    sys.exit(main())
