#!/usr/bin/env python3
"""examples/shearcell/slurm.sh under a real Slurm: a chain of jobs outlives the time limit.

A private one-node Slurm (local_slurm.py) runs slurm.sh on the 2D shear cell with a time limit
of one minute, shorter than the run; the jobs it chains must finish the run, and the outputs
(wall.dat, layers.dat, the snapshots) must be byte for byte those of slurm.sh run once to the
end outside Slurm with the same settings, which runs at the same time on the other core.
Checked as well: every job but the last ended at its time limit, the last completed, each
started from a later step than the one before, and no job is left.  Exit 77 (a CTest skip)
with the reason where Slurm cannot be started.

  check_slurm_chain.py [--steps N | --seconds S] [--restartevery N] [--keep]

The run must outlast a job: by default its length is chosen from a timed calibration run of
the same cell, for about --seconds (180) of one core, so that a quiet machine (9000 steps a
second here) and a loaded one (2500) both need 2 to 4 jobs.
"""
import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
from grancohesive import lammps_run
from local_slurm import LocalSlurm, unavailable

SCRIPT = os.path.join(TOP, "examples", "shearcell", "slurm.sh")


def cell(args, run_dir):
    """the environment slurm.sh reads: the 2D cell of 2209 discs, outputs often enough to compare"""
    return lammps_run.environment(
        DIM="2", NT="47", STEPS=str(args.steps), RESTARTEVERY=str(args.restartevery),
        OUTEVERY="1000", LAYEREVERY="10000", SNAPEVERY=str(args.steps // 3), THERMO="20000",
        RUN_DIR=run_dir, NP="1")


def outside_slurm(env):
    env = dict(env, SLURM_SUBMIT_DIR=TOP)
    for k in [k for k in env if k.startswith("SLURM_") and k != "SLURM_SUBMIT_DIR"]:
        del env[k]
    return env


def calibrate(args, work):
    """steps for about args.seconds of one core, from a timed run of the same cell (whole
    chunks, at least 5 of them)"""
    probe = argparse.Namespace(steps=40000, restartevery=args.restartevery)
    t0 = time.time()
    subprocess.run(["bash", SCRIPT], cwd=TOP, env=outside_slurm(cell(probe, os.path.join(work, "calibrate"))),
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, check=True, timeout=1800)
    rate = probe.steps / (time.time() - t0)
    chunks = max(5, round(rate * args.seconds / args.restartevery))
    print(f"calibration: {rate:.0f} steps per second: {chunks} chunks of {args.restartevery}", flush=True)
    return chunks * args.restartevery


def chain_log(run_dir):
    with open(os.path.join(run_dir, "chain.txt")) as f:
        return [line.split() for line in f if line.strip()]


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, help="run length (default: from --seconds)")
    ap.add_argument("--seconds", type=float, default=180.0, help="run length in seconds of one core")
    ap.add_argument("--restartevery", type=int, default=20000)
    ap.add_argument("--keep", action="store_true", help="keep the folder of the run")
    return ap.parse_args()


def start_reference(args, work, ref_dir):
    """the reference: slurm.sh outside Slurm, one process from step 0 to the end (started,
    not waited for); the process and its output file"""
    env = outside_slurm(cell(args, ref_dir))
    ref_out = open(os.path.join(work, "reference.out"), "w")
    ref = subprocess.Popen(["bash", SCRIPT], cwd=TOP, env=env, stdout=ref_out, stderr=subprocess.STDOUT)
    return ref, ref_out


def start_slurm(work, ref):
    """the private Slurm started; None (the reference killed, the daemons' logs printed) where
    it cannot be"""
    slurm = LocalSlurm(os.path.join(work, "slurm"))
    try:
        slurm.start()
    except RuntimeError as e:    # a machine where the daemons cannot run (no root, no network)
        slurm.stop()
        ref.kill()
        print(f"SKIP: Slurm could not be started here: {e}")
        for log in ("munged.out", "slurmctld.out", "slurmd.out", "slurmctld.log", "slurmd.log"):
            path = os.path.join(work, "slurm", log)
            if os.path.exists(path):
                print(f"--- {log}:\n" + open(path).read()[-1500:])
        return None
    return slurm


def run_chain(slurm, args, chain_dir):
    """slurm.sh submitted with a time limit of one minute, and Slurm waited for until idle:
    the jobs it ran (by id)"""
    with slurm:
        first = slurm.sbatch(["--time=1", "--nodes=1", "--ntasks=1", "--ntasks-per-node=1",
                              "--output=" + os.path.join(chain_dir, "slurm-%j.out"), SCRIPT],
                             env=cell(args, chain_dir), cwd=TOP)
        print(f"submitted job {first}: {args.steps} steps, a restart file every {args.restartevery}, "
              "time limit 1 min", flush=True)
        return slurm.wait_idle(timeout=3600, poll=5)


def check_jobs(jobs):
    """every job that ran but the last ended at its time limit, the last completed, and at
    most the last one's follow-up was cancelled: the failures, and the jobs that ran"""
    failures = []
    order = sorted(jobs, key=int)
    for j in order:
        print(f"  job {j}: {jobs[j].get('JobState')} ({jobs[j].get('Reason')}), "
              f"exit {jobs[j].get('ExitCode')}, ran {jobs[j].get('RunTime')}")
    ran = [j for j in order if jobs[j].get("JobState") != "CANCELLED"]
    states = [jobs[j].get("JobState") for j in ran]
    if len(ran) < 2:
        failures.append(f"only one job ran ({states}); if it completed, the run was too short to test "
                        "the chain (make --seconds larger)")
    if states[-1:] != ["COMPLETED"] or any(s != "TIMEOUT" for s in states[:-1]):
        failures.append(f"expected jobs ending at the time limit, then one completed: {states}")
    dropped = [j for j in order if jobs[j].get("JobState") == "CANCELLED"]
    if len(dropped) > 1 or (dropped and int(dropped[0]) < int(ran[-1])):
        failures.append(f"only the follow-up of the last job may be dropped: cancelled {dropped}")
    return failures, ran


def check_chain_logs(chain_dir, ran, ref, ref_dir, work):
    """the chain's chain.txt: a link per job, each from a later step, then done; the
    reference's: exit 0 and done"""
    failures = []
    links = chain_log(chain_dir)
    starts = [int(w[6]) for w in links if w[0] == "link"]
    print("  chain.txt: " + "; ".join(" ".join(w) for w in links))
    if links[-1][0] != "done" or len(starts) != len(ran) or starts[0] != 0 or \
            any(b <= a for a, b in zip(starts, starts[1:])):
        failures.append(f"chain.txt: expected a link per job from ever later steps, then done: {links}")
    if ref.returncode != 0 or chain_log(ref_dir)[-1][0] != "done":
        failures.append(f"the reference run failed (exit {ref.returncode}): see {work}/reference.out")
    return failures


def check_outputs(ref_dir, chain_dir):
    """the reference's outputs (both .dat files, at least 3 snapshots) byte for byte in the
    chain's folder, and no others there"""
    failures = []
    outputs = sorted(n for n in os.listdir(ref_dir) if n.endswith((".dat", ".png")))
    if len([n for n in outputs if n.endswith(".png")]) < 3 or \
            {"shearcell.wall.dat", "shearcell.layers.dat"} - set(outputs):
        failures.append(f"the reference lacks outputs: {outputs}")
    for name in outputs:
        other = os.path.join(chain_dir, name)
        if not os.path.exists(other):
            failures.append(f"{name}: missing in the chain's folder")
        elif not filecmp.cmp(os.path.join(ref_dir, name), other, shallow=False):
            failures.append(f"{name}: differs from the uninterrupted run's")
    extra = sorted(n for n in os.listdir(chain_dir) if n.endswith((".dat", ".png")) and n not in outputs)
    if extra:
        failures.append(f"files the uninterrupted run does not write: {extra}")
    print(f"  compared {len(outputs)} output files byte for byte")
    return failures


def report(failures, ran, args, work):
    """the verdict printed (the run's folder removed if it passed, unless --keep); the exit code"""
    for f in failures:
        print("FAIL: " + f)
    if not failures:
        print(f"ok: {len(ran)} jobs finished the run; outputs identical to one uninterrupted run")
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


def main():
    args = parse_args()
    why = unavailable()
    if why:
        print("SKIP: " + why)
        return 77
    work = os.path.abspath("slurm_chain")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    ref_dir, chain_dir = os.path.join(work, "reference"), os.path.join(work, "chain")
    os.makedirs(chain_dir)
    if not args.steps:
        args.steps = calibrate(args, work)

    ref, ref_out = start_reference(args, work, ref_dir)
    t0 = time.time()
    slurm = start_slurm(work, ref)
    if slurm is None:
        return 77
    jobs = run_chain(slurm, args, chain_dir)
    print(f"the chain took {time.time() - t0:.0f} s", flush=True)
    ref.wait(timeout=3600)
    ref_out.close()

    failures, ran = check_jobs(jobs)
    failures += check_chain_logs(chain_dir, ran, ref, ref_dir, work)
    failures += check_outputs(ref_dir, chain_dir)
    return report(failures, ran, args, work)


if __name__ == "__main__":
    sys.exit(main())
