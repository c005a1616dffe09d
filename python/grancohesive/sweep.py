"""Run a LAMMPS deck over the product of parameter lists, resumably.

  tools/sweep DECK DIR --var NT 27,47 --var p 1e3,1e4 [--set steps 400000] [--np 2]
              [--jobs 1] [--detach] [--wait] [--longer]
  tools/sweep --status DIR

Each run gets its own folder DIR/<name>/ (name built from the swept values, e.g. NT27_p1e4),
where the deck runs with `-var out run` plus the swept and fixed variables (a fixed value's
{X} is the run's value of the swept X: --set fromcell ../../cells/seed{seed}/run.settled.restart
--var seed 1,2 shears each seed's saved cell; paths are seen from the run's folder); params.json
records them, sweep.json the deck, the ranks and a checksum of each restart file.  A run that
finishes writes DIR/<name>/done: a second call skips it, so an interrupted sweep resumes where
it stopped.  An unfinished run continues from its newest good restart file run.restart.1 or
run.restart.2 (the shear-cell decks write them with --set restartevery N; the deck is given
-var resume FILE and continues its outputs, which end as those of an uninterrupted run).
A sweep killed at any moment (SIGKILL included: the runs it started die with it) and started
again with the same command loses at most the steps since each run's last restart file.

One sweep at a time per folder: a sweep locks DIR (DIR/sweep.lock, flock); a second sweep into
DIR stops at once with a message naming the folder and the pid of the sweep holding it, or,
with --wait, waits until that sweep has ended.  A folder's runs keep their settings: a sweep
that would give an existing run other variables (--var, --set), another deck, or (for a run
to be continued) another --np stops before it starts anything, naming the run, the setting
and both values; use another DIR, or remove the run's folder to run it again.  The one
exception is --longer: a run made with fewer steps, and otherwise the same settings, is
continued to this sweep's steps from its newest good restart file (finished or not), so that it
ends as the longer run would have, its pour and settle not repeated; a run with no restart file
to continue from (made without restartevery) is refused.

Restart files: while a run goes on, the sweep takes the SHA-256 of each restart file once it
is complete (LAMMPS's closing marker written, the file no longer changing) into sweep.json.
A resume checks the file against it: a file that differs (damaged after it was written) is
not used and the older one is taken; a file the sweep never saw complete (it was killed
first) is used unverified.  A resume that fails before the run writes its next restart file
(LAMMPS cannot read the file) is tried again from the older file, once per file; with no good
file left a run starts again from step 0 (none was usable) or is reported FAILED (every
resume failed).  --detach starts the sweep in the background (output in DIR/sweep.log) and
returns; --status shows what is done, how far the running ones are, their last restart file
and whether it matches its checksum, and the sweep that holds the folder.
"""
import argparse
import ctypes
import errno
import fcntl
import glob
import hashlib
import itertools
import json
import os
import re
import subprocess
import sys
import time

from grancohesive import lammps_run

LOCK = "sweep.lock"        # in DIR: flock'ed by the sweep that runs there; its pid inside
RECORD = "sweep.json"      # in each run folder: deck, ranks, restart files' checksums
SETTINGS = ".settings"     # the decks' settings record of a restart file FILE: FILE.settings
LOCK_FD_ENV = "GRANCOH_SWEEP_LOCK_FD"    # --detach hands its lock to the background sweep


def run_name(values):
    return "_".join(f"{k}{v}" for k, v in values) or "run"


FIELD = re.compile(r"\{(\w+)\}")


def unknown_fields(swept, fixed):
    """the {name} fields of fixed values that name no swept variable: [(variable, name)]"""
    names = {n for n, _ in swept}
    return [(n, f) for n, v in fixed for f in FIELD.findall(v) if f not in names]


def plan(swept, fixed):
    """(name, params) of every run; a fixed value's {name} fields take that run's swept values
    (--set fromcell cells/seed{seed}/run.settled.restart --var seed 1,2)"""
    names = [n for n, _ in swept]
    for combo in itertools.product(*[vals for _, vals in swept]):
        values = list(zip(names, combo))
        own = dict(values)
        filled = [(n, FIELD.sub(lambda m: own[m.group(1)], v)) for n, v in fixed]
        yield run_name(values), dict(values + filled)


def last_step(path):
    """First number of the last data row of a file (a fix ave/time or log row), or None."""
    try:
        with open(path, "rb") as f:
            f.seek(0, 2)
            f.seek(max(0, f.tell() - 4000))
            lines = f.read().decode(errors="replace").splitlines()
    except OSError:
        return None
    for line in reversed(lines):
        words = line.split()
        if len(words) >= 4 and words[0].isdigit():
            try:
                [float(w) for w in words]
                return int(words[0])
            except ValueError:
                continue
    return None


def progress(folder):
    """(step reached, steps asked, log step) of a run, or None.  The step comes from its output
    files (fix ave/time files are flushed at every row); while they have no row yet (a shear
    cell pours and settles first, with steps of their own) it is None and the log's last step
    (the log is buffered) says how far the run is."""
    try:
        with open(os.path.join(folder, "params.json")) as f:
            total = int(float(json.load(f).get("steps", 0)))
    except (OSError, ValueError):
        return None
    files = [os.path.join(folder, n) for n in os.listdir(folder) if n.endswith(".dat")]
    steps = [s for s in map(last_step, files) if s is not None]
    if steps:
        return max(steps), total, None
    return None, total, last_step(os.path.join(folder, "log.lammps")) or 0


def describe(p):
    """A run's progress (progress()) in words."""
    if p[0] is None:
        return f"no output rows yet (log at step {p[2]})"
    return f"step {p[0]}/{p[1]}" + (f" ({100 * p[0] / p[1]:.0f}%)" if p[1] else "")


# ---- the folder lock ------------------------------------------------------------------------
def lock_holder(folder):
    """What the lock file says about the sweep that holds it: 'pid N, started T: COMMAND'."""
    try:
        with open(os.path.join(folder, LOCK)) as f:
            lines = f.read().splitlines()
    except OSError:
        lines = []
    if not lines or not lines[0].strip().isdigit():
        return "pid unknown"
    more = ", ".join(lines[1:3])
    return f"pid {lines[0].strip()}" + (f", {more}" if more else "")


def lock_folder(folder, wait):
    """Lock DIR for this sweep: an exclusive flock on DIR/sweep.lock, held while the sweep
    lives (the kernel drops it when the process ends, SIGKILL included), with this process's
    pid written into the file.  Busy: a message and None, or with wait, wait for it."""
    inherited = os.environ.pop(LOCK_FD_ENV, None)
    if inherited:                     # --detach took the lock and handed it over
        fd = int(inherited)
    else:
        fd = os.open(os.path.join(folder, LOCK), os.O_RDWR | os.O_CREAT, 0o644)
        t0, said = time.time(), False
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except OSError as e:
                if e.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                    raise
            # --status holds a shared lock for an instant: not a sweep
            if time.time() - t0 < 1.0:
                time.sleep(0.05)
                continue
            holder = lock_holder(folder)
            if not wait:
                print(f"sweep: {folder} is in use by another sweep ({holder}); one sweep at a "
                      f"time per folder: let it finish (--wait waits for it), stop it, or use "
                      f"another folder", file=sys.stderr, flush=True)
                os.close(fd)
                return None
            if not said:
                print(f"sweep: {folder} is in use by another sweep ({holder}): waiting for it "
                      f"to end", flush=True)
                said = True
            fcntl.flock(fd, fcntl.LOCK_EX)
            print(f"sweep: {folder} is free, starting", flush=True)
            break
    os.ftruncate(fd, 0)
    os.pwrite(fd, (f"{os.getpid()}\nstarted {time.strftime('%Y-%m-%d %H:%M:%S')}\n"
                   f"{' '.join(sys.argv)}\n").encode(), 0)
    return fd


def folder_busy(folder):
    """The lock holder's description if a sweep holds DIR, else None (a shared lock taken
    and dropped at once)."""
    try:
        fd = os.open(os.path.join(folder, LOCK), os.O_RDONLY)
    except OSError:
        return None
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
        fcntl.flock(fd, fcntl.LOCK_UN)
        return None
    except OSError:
        return lock_holder(folder)
    finally:
        os.close(fd)


# ---- a run's records: params.json, sweep.json -----------------------------------------------
def load_json(path, default=None):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return default


def save_json(path, data):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


def shown(value):
    return "not set" if value is None else str(value)


def longer(old, params):
    """Whether params asks a run of settings old for more steps and nothing else."""
    try:
        more = float(params.get("steps")) > float(old.get("steps"))
    except (TypeError, ValueError):
        return False
    return more and dict(old, steps=None) == dict(params, steps=None)


def differences(folder, params, deck, np, extend=False):
    """What differs between a run folder's recorded settings and this sweep's, one
    'setting: X there, Y here' each; [] for a folder never started or of the same settings.
    extend (--longer): more steps than the run was made with is no difference where the run
    has a restart file to continue from."""
    old = load_json(os.path.join(folder, "params.json"))
    if not isinstance(old, dict):
        return []
    extending = extend and longer(old, params)
    if extending:
        if checkpoint(folder):
            old = dict(old, steps=params["steps"])
        else:
            return [f"steps = {old['steps']} there, {params['steps']} here: --longer continues a run "
                    f"from its restart files, and this run has none (made without restartevery)"]
    diffs = [f"{k} = {shown(old.get(k))} there, {shown(params.get(k))} here"
             for k in list(old) + [k for k in params if k not in old] if old.get(k) != params.get(k)]
    rec = load_json(os.path.join(folder, RECORD), {})
    if rec.get("deck") and rec["deck"] != deck:
        diffs.append(f"deck {rec['deck']} there, {deck} here")
    unfinished = extending or not os.path.exists(os.path.join(folder, "done"))
    if unfinished and rec.get("np") not in (None, np) and restart_files(folder):
        diffs.append(f"--np {rec['np']} there, {np} here (a run continues on the ranks it started "
                     f"on: its outputs are those of an uninterrupted run only then)")
    return diffs


# ---- restart files and their checksums ------------------------------------------------------
def restart_files(folder):
    return sorted(p for p in glob.glob(os.path.join(folder, "run.restart.[0-9]*"))
                  if re.fullmatch(r"run\.restart\.[0-9]+", os.path.basename(p)))


def file_state(path):
    try:
        st = os.stat(path)
    except OSError:
        return None
    return [st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns]


def sha256(path):
    """(SHA-256, bytes read) of a file, or None."""
    h, size = hashlib.sha256(), 0
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
                size += len(block)
    except OSError:
        return None
    return h.hexdigest(), size


def fingerprint(path):
    """{step, size, sha256} of a complete restart file, read while it did not change, and the
    SHA-256 of its settings record FILE.settings where the deck writes one (before the restart
    file: complete when it is); None when the file is incomplete (no closing marker: being
    written or cut short) or changed meanwhile."""
    before = file_state(path)
    step = lammps_run.restart_step(path)
    if before is None or step is None:
        return None
    settings = path + SETTINGS
    record_before = file_state(settings)
    whole = sha256(path)
    record = sha256(settings) if record_before else None
    if not whole or file_state(path) != before or whole[1] != before[1] \
            or file_state(settings) != record_before:
        return None
    out = {"step": step, "size": whole[1], "sha256": whole[0]}
    if record:
        out["settings_sha256"] = record[0]
    return out


def candidates(folder):
    """The complete restart files of a run, newest first, as (name, step, verdict): 'ok' (it
    matches the checksum taken when it was complete), 'unverified' (no checksum of this step:
    the sweep did not see it complete) or 'damaged' (it differs from its checksum)."""
    sums = load_json(os.path.join(folder, RECORD), {}).get("restarts", {})
    found = []
    for path in restart_files(folder):
        name = os.path.basename(path)
        step = lammps_run.restart_step(path)
        if step is None:
            continue
        rec = sums.get(name)
        if rec and rec.get("step") == step:
            now = fingerprint(path)
            good = now and all(now.get(k) == rec.get(k) for k in ("size", "sha256", "settings_sha256"))
            verdict = "ok" if good else "damaged"
        else:
            verdict = "unverified"
        found.append((name, step, verdict))
    return sorted(found, key=lambda c: -c[1])


def checkpoint(folder):
    """(file name, step, verdict) of the restart file a resume would take, or None."""
    good = [c for c in candidates(folder) if c[2] != "damaged"]
    return good[0] if good else None


class Watch:
    """Takes the checksums of a run's restart files as its LAMMPS writes them: a file whose
    state (inode, size, times) differs from the one it had when the run started was written
    by this run; once complete and still, its checksum goes into sweep.json."""

    def __init__(self, folder):
        self.folder = folder
        self.start = {os.path.basename(p): file_state(p) for p in restart_files(folder)}
        self.seen = dict(self.start)

    def wrote(self):
        """Whether this run has written (or begun to write) a restart file."""
        return any(file_state(p) != self.start.get(os.path.basename(p))
                   for p in restart_files(self.folder))

    def poll(self):
        changed = {}
        for path in restart_files(self.folder):
            name = os.path.basename(path)
            state = file_state(path)
            if state == self.seen.get(name):
                continue
            fp = fingerprint(path)
            if fp is not None:
                changed[name] = fp
                self.seen[name] = state
        if changed:
            pfile = os.path.join(self.folder, RECORD)
            rec = load_json(pfile, {})
            rec.setdefault("restarts", {}).update(changed)
            save_json(pfile, rec)


# ---- running --------------------------------------------------------------------------------
def die_with_parent():
    """In the child before exec: SIGKILL when the sweep dies (Linux), so that a killed sweep
    leaves no run writing into a folder that the next sweep continues.  MPI ranks are children
    of mpirun, each in a process group of its own, and outlive a killed mpirun: tools/lmp gives
    them the same signal when GRANCOH_DIE_WITH_PARENT is set (see start)."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, 9)     # PR_SET_PDEATHSIG, SIGKILL
    except (OSError, AttributeError):
        pass


def start(deck, folder, params, np, name="", tried=()):
    """Start one run in its folder: from its newest good restart file (not among tried: those
    this sweep failed to resume from), else from step 0 (old restart files removed).  Returns
    (Popen, the restart file it resumes from or None, its Watch), or None when restart files
    are left but every one was tried."""
    os.makedirs(folder, exist_ok=True)
    pfile, rfile = os.path.join(folder, "params.json"), os.path.join(folder, RECORD)
    total = params.get("steps", "?")
    found = candidates(folder) if load_json(pfile) == params else []
    for cname, cstep, verdict in found:
        if verdict == "damaged" and not tried:
            print(f"  {name}: {cname} (step {cstep}) is damaged: it differs from the checksum "
                  f"taken when it was written; not used", flush=True)
    usable = [c for c in found if c[2] != "damaged" and c[0] not in tried]
    if tried and not usable:
        return None
    resume = usable[0] if usable else None
    extra = []
    if resume:
        note = {"ok": "its checksum matches",
                "unverified": "no checksum: the sweep stopped before it saw the file complete"}
        print(f"  {name}: resuming from {resume[0]} (step {resume[1]} of {total}; "
              f"{note[resume[2]]})", flush=True)
        extra = [("resume", resume[0])]
        # keep the log of each earlier attempt: log.lammps.1, .2, ...
        if os.path.exists(os.path.join(folder, "log.lammps")):
            n = 1 + len(glob.glob(os.path.join(folder, "log.lammps.[0-9]*")))
            os.replace(os.path.join(folder, "log.lammps"), os.path.join(folder, f"log.lammps.{n}"))
        rec = load_json(rfile, {})
        rec.update(deck=os.path.realpath(deck), np=np)
        save_json(rfile, rec)
    else:
        if found:
            print(f"  {name}: no usable restart file, starting again from step 0", flush=True)
        for old in restart_files(folder):
            os.remove(old)
            if os.path.exists(old + SETTINGS):
                os.remove(old + SETTINGS)
        save_json(pfile, params)
        save_json(rfile, {"deck": os.path.realpath(deck), "np": np, "restarts": {}})
    watch = Watch(folder)
    cmd = lammps_run.command(deck, [("out", "run")] + list(params.items()) + extra, np, screen=False)
    err = open(os.path.join(folder, "stderr.txt"), "a" if resume else "w")
    proc = lammps_run.start(cmd, folder, stdout=subprocess.DEVNULL, stderr=err,
                            env=dict(lammps_run.environment(), GRANCOH_DIE_WITH_PARENT="1"),
                            preexec_fn=die_with_parent)
    err.close()
    return proc, resume[0] if resume else None, watch


def refused(args, runs):
    """Whether a run of the plan exists in DIR with other settings (said on stderr)."""
    deck = os.path.realpath(args.deck)
    clashes = [(n, d) for n, p in runs
               for d in [differences(os.path.join(args.dir, n), p, deck, args.np, args.longer)] if d]
    if not clashes:
        return False
    print(f"sweep: {args.dir} holds runs made with other settings; nothing started:", file=sys.stderr)
    for n, d in clashes[:10]:
        print(f"  {os.path.join(args.dir, n)}: " + "; ".join(d), file=sys.stderr)
    if len(clashes) > 10:
        print(f"  ... and {len(clashes) - 10} more runs", file=sys.stderr)
    print("sweep: a run folder keeps the settings it was made with: give the same settings, "
          "use another folder, or remove a run's folder to run it again", file=sys.stderr, flush=True)
    return True


def lengthen(folder, params, name):
    """--longer: a run made with fewer steps becomes an unfinished run of params (refused()
    has checked that it has a restart file to continue from)."""
    old = load_json(os.path.join(folder, "params.json"))
    if not isinstance(old, dict) or not longer(old, params):
        return
    if os.path.exists(os.path.join(folder, "done")):
        os.replace(os.path.join(folder, "done"), os.path.join(folder, f"done.steps{old['steps']}"))
    save_json(os.path.join(folder, "params.json"), params)
    print(f"  {name}: made longer, steps {old['steps']} -> {params['steps']}", flush=True)


def sweep(args, runs):
    if args.longer:
        for n, p in runs:
            lengthen(os.path.join(args.dir, n), p, n)
    todo = [(n, p) for n, p in runs if not os.path.exists(os.path.join(args.dir, n, "done"))]
    print(f"sweep: {len(runs)} runs, {len(runs) - len(todo)} already done, "
          f"{len(todo)} to run, {args.jobs} at a time on {args.np} rank(s) each", flush=True)
    running, failed, finished = {}, [], len(runs) - len(todo)
    last = 0.0
    while todo or running:
        while todo and len(running) < args.jobs:
            name, params = todo.pop(0)
            folder = os.path.join(args.dir, name)
            proc, resumed, watch = start(args.deck, folder, params, args.np, name)
            running[name] = (proc, time.time(), folder, params, resumed, watch, [])
        time.sleep(0.5)
        for name, (proc, t0, folder, params, resumed, watch, tried) in list(running.items()):
            watch.poll()
            if proc.poll() is None:
                continue
            del running[name]
            watch.poll()
            wall = time.time() - t0
            if proc.returncode == 0:
                with open(os.path.join(folder, "done"), "w") as f:
                    f.write(f"{wall:.1f} s wall clock\n")
                finished += 1
                print(f"[{finished}/{len(runs)}] {name} done in {wall:.0f} s", flush=True)
                continue
            if resumed and not watch.wrote():
                # the resume itself failed (LAMMPS could not read the file, or the deck refused
                # it): the older file, if there is one
                tried = tried + [resumed]
                print(f"  {name}: the resume from {resumed} failed (exit {proc.returncode}) before "
                      f"the run wrote a restart file, see {folder}/log.lammps", flush=True)
                again = start(args.deck, folder, params, args.np, name, tried)
                if again:
                    running[name] = (again[0], t0, folder, params, again[1], again[2], tried)
                    continue
                print(f"  {name}: no other restart file to resume from (tried {' '.join(tried)})",
                      flush=True)
            failed.append(name)
            print(f"[{finished}/{len(runs)}] {name} FAILED (exit {proc.returncode}), "
                  f"see {folder}/log.lammps", flush=True)
        if running and time.time() - last > args.every:
            last = time.time()
            for name, (_, t0, folder, *_) in running.items():
                p = progress(folder)
                if p:
                    print(f"  {name}: {describe(p)}, {time.time() - t0:.0f} s", flush=True)
    print(f"sweep: finished, {len(failed)} failed" + (f": {' '.join(failed)}" if failed else ""))
    return 1 if failed else 0


def status(folder):
    busy = folder_busy(folder)
    print(f"{folder}: " + (f"a sweep is running here ({busy})" if busy else "no sweep running"))
    names = sorted(d for d in os.listdir(folder) if os.path.isdir(os.path.join(folder, d)))
    verdicts = {"ok": "checksum ok", "unverified": "no checksum recorded"}
    for n in names:
        sub = os.path.join(folder, n)
        if os.path.exists(os.path.join(sub, "done")):
            print(f"{n}: done ({open(os.path.join(sub, 'done')).read().strip()})")
            continue
        p = progress(sub)
        c = checkpoint(sub)
        damaged = [f"{d[0]} (step {d[1]})" for d in candidates(sub) if d[2] == "damaged"]
        print(f"{n}: " + (describe(p) if p else "not started")
              + (f", last restart file {c[0]} at step {c[1]} ({verdicts[c[2]]})" if c else
                 (", no restart file" if p else ""))
              + (f", damaged: {', '.join(damaged)}" if damaged else ""))
    return 0


def main():
    ap = argparse.ArgumentParser(prog="sweep", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("deck", nargs="?")
    ap.add_argument("dir", nargs="?")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "V1,V2"),
                    help="a swept variable and its comma-separated values")
    ap.add_argument("--set", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                    help="a variable held fixed over the sweep; {X} in VALUE: the run's value of --var X")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--jobs", type=int, default=1, help="runs at the same time")
    ap.add_argument("--every", type=float, default=60.0, help="seconds between progress lines")
    ap.add_argument("--detach", action="store_true", help="run in the background, log to DIR/sweep.log")
    ap.add_argument("--wait", action="store_true",
                    help="if another sweep holds DIR, wait for it to end (default: stop at once)")
    ap.add_argument("--status", metavar="DIR", help="show the state of a sweep folder")
    ap.add_argument("--longer", action="store_true",
                    help="continue runs of DIR made with fewer steps to these steps, from their restart files")
    args = ap.parse_args()
    if args.status:
        return status(args.status)
    if not args.deck or not args.dir:
        ap.error("DECK and DIR are required")
    swept = [(n, v.split(",")) for n, v in args.var]
    fixed = [(n, v) for n, v in args.set]
    for name, field in unknown_fields(swept, fixed):
        ap.error(f"--set {name}: {{{field}}} names no --var (the fields of a fixed value are swept variables)")
    os.makedirs(args.dir, exist_ok=True)
    lock = lock_folder(args.dir, args.wait)
    if lock is None:
        return 2
    runs = list(plan(swept, fixed))
    if refused(args, runs):
        return 2
    if args.detach:
        argv = [a for a in sys.argv[1:] if a not in ("--detach", "--wait")]
        log = open(os.path.join(args.dir, "sweep.log"), "a")
        proc = subprocess.Popen([sys.executable, "-m", "grancohesive.sweep"] + argv, stdout=log,
                                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                start_new_session=True, pass_fds=(lock,),
                                env=dict(os.environ, **{LOCK_FD_ENV: str(lock)}))
        print(f"sweep: running in the background (pid {proc.pid}), log {args.dir}/sweep.log; "
              f"check with tools/sweep --status {args.dir}")
        return 0
    return sweep(args, runs)


if __name__ == "__main__":
    sys.exit(main())
