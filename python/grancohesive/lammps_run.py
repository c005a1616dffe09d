"""One way to run LAMMPS for the tools (sweep, accuracy, bench) and the tests, and one way to
read and compare the thermo tables it prints.

    from grancohesive import lammps_run      (python/ of the checkout on PYTHONPATH)

Running (tools/lmp: the host LAMMPS with this project's plugin, tools/setup built it):
  command(deck, variables, np=1, log=, echo=, screen=, args=, lmp=)  the command line:
                  [mpirun --oversubscribe -np N] tools/lmp -in DECK -log LOG [-echo E]
                  [-screen none] [-var NAME VALUE]... [ARGS]...
  mpirun(np)      the mpirun prefix alone ([] for one rank), for another program under mpirun
  environment(**extra)  os.environ with Open MPI's permission to run as root when root
  run(cmd, cwd, timeout=, env=, capture=)  run to the end: (exit code, stdout + stderr)
  start(cmd, cwd, env=, **popen)  start in the background: a subprocess.Popen
  host_lammps(**extra)  the LAMMPS executable itself and the environment tools/lmp gives it,
                  for a wrapper that must see lmp itself (valgrind)
  scratch()       a fresh working folder, removed afterwards (under $GRANCOH_TMP when set)

Restart files:
  restart_step(path)  the timestep of a complete LAMMPS binary restart file, None when the
                  file is missing, cut short (a kill while writing) or not one
  newest_restart(paths)  (path, step) of the complete one with the highest step, or None

Thermo output (LAMMPS's screen output or log file):
  thermo_rows(text)  every thermo row of every run as (header, values)
  thermo(text)       the values alone
  by_step(rows)      {step: {column: value}}, the first row of each step
  compare(a, b, rtol, atol, what, ignore=(), match="row")  two tables of thermo_rows():
                  (failures, largest relative difference)
"""
import glob
import os
import re
import struct
import subprocess
import tempfile

# the checkout: python/grancohesive/ of it holds this file
TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LMP = os.path.join(TOP, "tools", "lmp")
DEFAULT_LAMMPS = "20250204"    # the version tools/lmp and tools/setup default to


# ---- running --------------------------------------------------------------------------------
def mpirun(np):
    """The prefix that runs a program on np ranks (more ranks than cores allowed)."""
    return ["mpirun", "--oversubscribe", "-np", str(np)] if np > 1 else []


def command(deck, variables=(), np=1, log="log.lammps", echo=None, screen=True, args=(), lmp=LMP):
    """The command line of LAMMPS (tools/lmp unless lmp is given) on deck.

    variables: (name, value) pairs or a dict, each passed as -var NAME VALUE; log: the log
    file (-log, "none" for none, None to leave LAMMPS's default); echo: -echo screen|log|both;
    screen=False: -screen none (as on a cluster: rank 0 writes the log only); args: more
    LAMMPS arguments; np > 1: under mpirun."""
    cmd = [lmp, "-in", os.path.abspath(deck)]
    if log is not None:
        cmd += ["-log", log]
    if echo:
        cmd += ["-echo", echo]
    if not screen:
        cmd += ["-screen", "none"]
    pairs = variables.items() if isinstance(variables, dict) else variables
    for name, value in pairs:
        cmd += ["-var", str(name), str(value)]
    return mpirun(np) + cmd + list(args)


def environment(**extra):
    """os.environ plus extra; as root, with Open MPI's permission to run as root."""
    env = dict(os.environ)
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    env.update(extra)
    return env


def run(cmd, cwd, timeout=None, env=None, capture=True):
    """Run cmd in the folder cwd to its end (env: environment() unless given).  Returns the
    exit code and what it printed (stdout and stderr together; "" with capture=False, when
    the output goes where the caller's goes)."""
    proc = subprocess.run(cmd, cwd=cwd, env=environment() if env is None else env, text=True,
                          stdout=subprocess.PIPE if capture else None,
                          stderr=subprocess.STDOUT if capture else None, timeout=timeout)
    return proc.returncode, proc.stdout if capture else ""


def start(cmd, cwd, env=None, **popen):
    """Start cmd in the folder cwd and return the subprocess.Popen (env: environment())."""
    return subprocess.Popen(cmd, cwd=cwd, env=environment() if env is None else env, **popen)


def host_lammps(**extra):
    """The LAMMPS executable tools/lmp runs and the environment it gives it (the plugin's
    folder and LAMMPS's on LD_LIBRARY_PATH), plus extra: for a wrapper such as valgrind that
    must see lmp itself.  The same defaults as tools/lmp: GRANCOH_LMP, GRANCOH_CACHE,
    GRANCOH_BUILD."""
    cache = os.environ.get("GRANCOH_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "grancohesive")
    lmp = os.environ.get("GRANCOH_LMP") or os.path.join(cache, f"lammps-{DEFAULT_LAMMPS}", "build", "lmp")
    plugin = os.environ.get("GRANCOH_BUILD") or os.path.join(TOP, "build")
    ld = ":".join(p for p in [plugin, os.path.dirname(lmp), os.environ.get("LD_LIBRARY_PATH", "")] if p)
    return lmp, environment(LD_LIBRARY_PATH=ld, **extra)


def lammps_info(lmp, env=None):
    """(version string, set of installed packages) of the LAMMPS executable lmp, from its `-h`."""
    proc = subprocess.run([lmp, "-h"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, env=env, timeout=120)
    if proc.returncode != 0:
        raise RuntimeError(f"`{lmp} -h` failed (exit {proc.returncode}):\n{proc.stdout[-2000:]}")
    version = re.search(r"Simulator - (.+)", proc.stdout)
    block = re.search(r"Installed packages:\s*\n\s*\n(.*?)\n\s*\n", proc.stdout, re.S)
    if not block:
        raise RuntimeError(f"`{lmp} -h` lists no installed packages")
    return (version.group(1).strip() if version else "of unknown version"), set(block.group(1).split())


def installed_packages():
    """The optional packages of the LAMMPS tools/lmp runs."""
    lmp, env = host_lammps()
    return lammps_info(lmp, env)[1]


def processes_in(folder):
    """pids of the processes whose working folder is under folder (a killed run that goes on)."""
    pids = []
    for d in glob.glob("/proc/[0-9]*"):
        try:
            if os.path.realpath(os.readlink(os.path.join(d, "cwd"))).startswith(os.path.realpath(folder)):
                pids.append(int(os.path.basename(d)))
        except OSError:
            pass
    return pids


def scratch(prefix="grancoh-"):
    """A fresh working folder for one run, removed afterwards: under $GRANCOH_TMP when set
    (CTest sets it to tests/tmp of the build folder, so that two suites never share a path),
    else in the system's temporary folder.  Use as `with scratch() as folder:`."""
    root = os.environ.get("GRANCOH_TMP") or None
    if root:
        os.makedirs(root, exist_ok=True)
    return tempfile.TemporaryDirectory(prefix=prefix, dir=root)


# ---- restart files --------------------------------------------------------------------------
# The binary format of write_restart (LAMMPS's lmprestart.h and write_restart.cpp, format
# revision 3 in 4 Feb 2025 and 4 Jul 2026): the magic string with its NUL, an endian int and the
# revision, then (flag, value) records, the first VERSION (string), SMALLINT, IMAGEINT, TAGINT,
# BIGINT (the sizes, ints), UNITS (string), NTIMESTEP (a bigint); the file ends with the magic
# string once more, written after the last atom: a file cut short lacks it.
RESTART_MAGIC = b"LammpS RestartT\0"
_STRING_FLAGS = (0, 4)           # VERSION, UNITS
_NTIMESTEP = 5


def restart_step(path):
    """The timestep of a complete restart file (single file, written by write_restart), or
    None when it is missing, incomplete or not a restart file of this format."""
    try:
        with open(path, "rb") as f:
            head = f.read(4096)
            f.seek(0, 2)
            size = f.tell()
            if size < 2 * len(RESTART_MAGIC):
                return None
            f.seek(size - len(RESTART_MAGIC))
            tail = f.read()
    except OSError:
        return None
    if not head.startswith(RESTART_MAGIC) or tail != RESTART_MAGIC:
        return None
    pos = len(RESTART_MAGIC)
    try:
        endian, revision = struct.unpack_from("<ii", head, pos)
        if endian != 1 or revision != 3:
            return None
        pos += 8
        bigint = 8
        for _ in range(12):
            (flag,) = struct.unpack_from("<i", head, pos)
            pos += 4
            if flag in _STRING_FLAGS:
                (n,) = struct.unpack_from("<i", head, pos)
                pos += 4 + n
            elif flag == _NTIMESTEP:
                return struct.unpack_from("<q" if bigint == 8 else "<i", head, pos)[0]
            else:
                (value,) = struct.unpack_from("<i", head, pos)
                pos += 4
                if flag == 3:      # BIGINT: its size
                    bigint = value
    except struct.error:
        return None
    return None


def newest_restart(paths):
    """(path, step) of the complete restart file with the highest timestep among paths, or None."""
    found = [(s, p) for p in paths for s in [restart_step(p)] if s is not None]
    if not found:
        return None
    step, path = max(found)
    return path, step


# ---- thermo output --------------------------------------------------------------------------
def thermo_rows(text):
    """Every thermo row of every run, as (header, values): the lines of numbers after a
    `Step ...` header, as many as its columns, up to the run's `Loop time` line."""
    rows, header = [], None
    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            header = words
            continue
        if header and line.startswith("Loop time"):
            header = None
            continue
        if header and len(words) == len(header):
            try:
                rows.append((header, [float(w) for w in words]))
            except ValueError:
                pass
    return rows


def chunk_blocks(path):
    """A fix ave/chunk file: (steps, blocks), one block per output step, each the list of its
    chunks' rows split into words (the chunk's index first)."""
    steps, blocks = [], []
    with open(path) as f:
        for line in f:
            words = line.split()
            if line.startswith("#") or not words:
                continue
            if len(words) == 3 and not line.startswith(" "):    # "step nchunks total"
                steps.append(int(words[0]))
                blocks.append([])
            elif blocks:
                blocks[-1].append(words)
    return steps, blocks


def thermo(text):
    """All thermo rows of all runs, as lists of floats."""
    return [values for _, values in thermo_rows(text)]


def by_step(rows):
    """{step: {column: value}} of thermo_rows(): the first row of each step (a run that
    starts where the last one ended repeats its last step)."""
    out = {}
    for header, values in rows:
        step = int(values[header.index("Step")])
        out.setdefault(step, dict(zip(header, values)))
    return out


def _pairs(a, b, match):
    """The rows of two tables to compare, as (label, row of a, row of b), or a reason why
    they do not pair up."""
    if match == "step":
        sa, sb = by_step(a), by_step(b)
        if sorted(sa) != sorted(sb):
            return (f"steps {sorted(sa)[:5]}... against {sorted(sb)[:5]}... "
                    f"({len(sa)} and {len(sb)} rows)")
        return [(f"step {s}", sa[s], sb[s]) for s in sorted(sa)]
    if match != "row":
        raise ValueError(f"compare: match is 'row' or 'step', not {match!r}")
    if len(a) != len(b):
        return f"{len(a)} thermo rows against {len(b)}"
    pairs = []
    for k, ((ha, va), (hb, vb)) in enumerate(zip(a, b)):
        ra, rb = dict(zip(ha, va)), dict(zip(hb, vb))
        label = f"row {k}" + (f" (step {ra['Step']:.0f})" if "Step" in ra else "")
        if ra.get("Step") != rb.get("Step"):
            return f"{label}: step {ra.get('Step')} against {rb.get('Step')}"
        pairs.append((label, ra, rb))
    return pairs


def compare(a, b, rtol, atol, what, ignore=(), match="row"):
    """Compare two thermo tables (thermo_rows() of two runs) column by column.

    Rows pair up by position (match="row": the same number of rows at the same steps) or by
    step (match="step": the same steps, the first row of each).  Every column of a but Step
    and those in ignore must agree in every pair of rows: |x - y| <= atol + rtol max(|x|, |y|);
    paired rows must hold the same columns.  Prints the largest relative difference of each
    column and of all; returns (failures, that largest difference): failures is a list of
    messages, empty when the tables agree."""
    pairs = _pairs(a, b, match)
    if isinstance(pairs, str) or not pairs:
        return [f"{what}: " + (pairs or "no thermo rows")], float("inf")
    columns = list(dict.fromkeys(c for _, ra, _ in pairs for c in ra if c != "Step" and c not in ignore))
    failures, worst_all = [], 0.0
    for label, ra, rb in pairs:
        if sorted(ra) != sorted(rb):
            failures.append(f"{what}: {label} has columns {sorted(ra)} against {sorted(rb)}")
            break
    for col in columns:
        worst, where, beyond, first = 0.0, None, 0, None
        for label, ra, rb in pairs:
            if col not in ra or col not in rb:
                continue
            x, y = ra[col], rb[col]
            diff = abs(x - y)
            scale = max(abs(x), abs(y), 1e-300)
            if diff / scale > worst:
                worst, where = diff / scale, (label, x, y)
            if x != y and not diff <= atol + rtol * scale:
                beyond += 1
                first = first or (label, x, y)
        worst_all = max(worst_all, worst)
        at = f" ({where[0]}: {where[1]!r} against {where[2]!r})" if where else ""
        print(f"  {col:>12}: largest relative difference {worst:.3e}{at}")
        if beyond:
            failures.append(f"{what}: {col} beyond the tolerance in {beyond} of {len(pairs)} rows, "
                            f"first at {first[0]}: {first[1]!r} against {first[2]!r} "
                            f"(largest relative difference {worst:.3e})")
    print(f"{what}: {len(pairs)} rows, largest relative difference {worst_all:.3e} "
          f"(tolerance rtol {rtol:g}, atol {atol:g})")
    return failures[:5], worst_all
