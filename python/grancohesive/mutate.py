"""Mutation testing of the plugin: plant one small plausible bug at a time in src/ of a scratch
copy of the tree, rebuild the plugin there, run the tests, and record which tests caught it.

  tools/mutate OUT [--ops FILE] [--rev REV | --src DIR] [--label REGEX] [--exclude-label REGEX]
               [--quick N] [--only ID,...] [--redo ID,...|survived] [--all-tests] [--detach]
  tools/mutate OUT --status
  tools/mutate --list [--ops FILE]

The operators are records of tools/mutations.txt (file, exact snippet, replacement, intent,
area; `equivalent` gives the reason a mutant cannot change any output).  OUT/tree is a copy of
the checkout at REV (git archive, default HEAD) or of DIR, made once: a second call with the
same OUT resumes on the same tree and skips the operators that have a result in
OUT/results.json (a changed operator record runs again).  OUT/build is its build folder
(the host LAMMPS of tools/setup, never rebuilt).  First the unmutated tree must pass the chosen
tests (those that fail there are left out and listed); then for each operator: the snippet
replaced, the plugin rebuilt, `ctest -L REGEX --stop-on-failure` (--all-tests: every test, to
list every test that catches the mutant), the file restored.  format_src, a check of the
source's layout, is never run: a replacement need not be formatted.

Verdicts: killed (by the tests named), survived, equivalent (survived, and the operator says
why no output can change), stillborn (does not compile), stale (snippet not found: the source
changed under the operator), ambiguous (snippet found more than once, no `occurrence`).
Score: killed / (killed + survived).  OUT/results.md is the table, rewritten after each mutant.
--detach runs in the background (OUT/mutate.log) and returns; --status prints the table.
"""
import argparse
import configparser
import hashlib
import json
import os
import random
import re
import shutil
import subprocess
import sys
import time

from grancohesive.lammps_run import TOP
DEFAULT_OPS = os.path.join(TOP, "tools", "mutations.txt")
CACHE = os.environ.get("GRANCOH_CACHE", os.path.expanduser("~/.cache/grancohesive"))
LAMMPS = os.environ.get("GRANCOH_LAMMPS", "20250204").split()[0]


def log(msg):
    print(f"[mutate {time.strftime('%H:%M:%S')}] {msg}", flush=True)


def load_ops(path):
    """The operator records, in file order: [id] sections with file, find, replace, intent,
    area and optionally occurrence (1-based) and equivalent."""
    cp = configparser.ConfigParser(interpolation=None, strict=True, delimiters=("=",))
    cp.optionxform = str
    with open(path) as f:
        cp.read_file(f)
    ops = []
    for name in cp.sections():
        s = cp[name]
        missing = [k for k in ("file", "find", "replace", "intent", "area") if k not in s]
        if missing:
            sys.exit(f"tools/mutate: operator {name} in {path} lacks {', '.join(missing)}")
        op = {"id": name, "file": s["file"], "find": s["find"], "replace": s["replace"],
              "intent": " ".join(s["intent"].split()), "area": s["area"].strip(),
              "occurrence": int(s.get("occurrence", "0")),
              "equivalent": " ".join(s.get("equivalent", "").split())}
        if op["find"] == op["replace"]:
            sys.exit(f"tools/mutate: operator {name} replaces its snippet by itself")
        key = json.dumps([op[k] for k in ("file", "find", "replace", "occurrence")])
        op["hash"] = hashlib.sha1(key.encode()).hexdigest()[:12]
        ops.append(op)
    return ops


def locate(text, op):
    """Offset of the operator's snippet in text, or a verdict (stale, ambiguous)."""
    hits = [m.start() for m in re.finditer(re.escape(op["find"]), text)]
    if not hits:
        return None, "stale"
    if op["occurrence"]:
        if op["occurrence"] > len(hits):
            return None, "stale"
        return hits[op["occurrence"] - 1], None
    if len(hits) > 1:
        return None, "ambiguous"
    return hits[0], None


def source_text(args, path):
    """The text of a tree file for --list ("" if there is none)."""
    if args.out or args.src:
        full = os.path.join(os.path.join(args.out, "tree") if args.out else args.src, path)
        return open(full).read() if os.path.exists(full) else ""
    p = subprocess.run(["git", "-C", TOP, "show", f"{args.rev}:{path}"], stdout=subprocess.PIPE,
                       stderr=subprocess.DEVNULL, text=True)
    return p.stdout if p.returncode == 0 else ""


def quick_sample(ops, n, seed=1):
    """n operators spread over the areas: round robin over the areas, random within each."""
    rng = random.Random(seed)
    by_area = {}
    for op in ops:
        by_area.setdefault(op["area"], []).append(op)
    for group in by_area.values():
        rng.shuffle(group)
    picked = []
    while len(picked) < n and any(by_area.values()):
        for area in sorted(by_area):
            if by_area[area] and len(picked) < n:
                picked.append(by_area[area].pop())
    ids = {op["id"] for op in picked}
    return [op for op in ops if op["id"] in ids]


class Results:
    def __init__(self, out):
        self.path = os.path.join(out, "results.json")
        self.data = {"source": None, "excluded": [], "mutants": {}}
        if os.path.exists(self.path):
            with open(self.path) as f:
                self.data = json.load(f)

    def save(self):
        tmp = self.path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(self.data, f, indent=1, sort_keys=True)
        os.replace(tmp, self.path)

    def done(self, op):
        r = self.data["mutants"].get(op["id"])
        return r is not None and r.get("hash") == op["hash"]

    def put(self, op, verdict, tests=(), seconds=0.0):
        self.data["mutants"][op["id"]] = {"hash": op["hash"], "verdict": verdict,
                                          "tests": list(tests), "seconds": round(seconds, 1)}
        self.save()


def run(cmd, cwd=None, timeout=None, logf=None):
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=timeout)
    if logf:
        logf.write(f"$ {' '.join(cmd)}\n{p.stdout}\n")
        logf.flush()
    return p


def prepare_tree(args, res):
    tree = os.path.join(args.out, "tree")
    if os.path.isdir(tree) and res.data.get("source"):
        return tree
    if os.path.isdir(tree):
        shutil.rmtree(tree)
    os.makedirs(tree)
    if args.src:
        src = os.path.abspath(args.src)
        os.rmdir(tree)
        shutil.copytree(src, tree, symlinks=True,
                        ignore=lambda d, names: [n for n in names if n == ".git" or
                                                 (n.startswith("build") and os.path.isdir(os.path.join(d, n)))])
        source = {"src": src}
    else:
        commit = subprocess.run(["git", "-C", TOP, "rev-parse", args.rev], check=True,
                                stdout=subprocess.PIPE, text=True).stdout.strip()
        archive = subprocess.Popen(["git", "-C", TOP, "archive", commit], stdout=subprocess.PIPE)
        subprocess.run(["tar", "-x", "-C", tree], stdin=archive.stdout, check=True)
        if archive.wait() != 0:
            sys.exit(f"tools/mutate: git archive {commit} failed")
        source = {"commit": commit}
    res.data["source"] = source
    res.data["mutants"] = {}
    res.data["excluded"] = []
    res.save()
    return tree


# tests of the source text, not of what the plugin does: a replacement need not be laid out as
# tools/format says, and format_src (label unit) would otherwise "kill" such a mutant for that
TEXT_TESTS = ("format_src",)


def ctest_cmd(args, exclude):
    cmd = ["ctest", "-j", str(args.jobs), "-L", args.label, "--timeout", str(args.timeout)]
    if args.exclude_label:
        cmd += ["-LE", args.exclude_label]
    exclude = list(exclude) + [t for t in TEXT_TESTS if t not in exclude]
    cmd += ["-E", "^(" + "|".join(re.escape(t) for t in exclude) + ")$"]
    return cmd


def failed_tests(build):
    path = os.path.join(build, "Testing", "Temporary", "LastTestsFailed.log")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [line.strip().split(":", 1)[1] for line in f if ":" in line]


def clear_failed(build):
    path = os.path.join(build, "Testing", "Temporary", "LastTestsFailed.log")
    if os.path.exists(path):
        os.remove(path)


def build_plugin(build, jobs, logf):
    p = run(["cmake", "--build", build, "--target", "grancohesiveplugin", "-j", str(jobs)], logf=logf)
    return p.returncode == 0


def table(ops, res, tree=None):
    """The results as a markdown table; operators without a result are `not run`, or stale or
    ambiguous where their snippet does not apply to OUT/tree (those are left out of the rows)."""
    rows = ["| id | area | verdict | caught by / reason | intent |", "|---|---|---|---|---|"]
    counts = {}
    for op in ops:
        r = res.data["mutants"].get(op["id"])
        if not r or r.get("hash") != op["hash"]:
            path = os.path.join(tree, op["file"]) if tree else None
            if path and os.path.isdir(tree):
                _, bad = locate(open(path).read() if os.path.exists(path) else "", op)
                if bad:
                    counts[bad] = counts.get(bad, 0) + 1
                    continue
            verdict, why = "not run", ""
        else:
            verdict = r["verdict"]
            if verdict == "survived" and op["equivalent"]:    # annotated after the run
                verdict = "equivalent"
            why = ", ".join(r["tests"][:3]) + (" ..." if len(r["tests"]) > 3 else "")
            if verdict == "equivalent":
                why = op["equivalent"]
        counts[verdict] = counts.get(verdict, 0) + 1
        rows.append(f"| {op['id']} | {op['area']} | {verdict} | {why} | {op['intent']} |")
    killed, survived = counts.get("killed", 0), counts.get("survived", 0)
    score = f"{100.0 * killed / (killed + survived):.0f} %" if killed + survived else "n/a"
    src = res.data.get("source") or {}
    head = [f"Source: {src.get('commit') or src.get('src') or 'not prepared'}",
            "Verdicts: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())),
            f"Score: killed / (killed + survived) = {killed} / {killed + survived} = {score}"]
    if res.data.get("excluded"):
        head.append("Left out (fail on the unmutated tree): " + ", ".join(res.data["excluded"]))
    return "\n".join(head) + "\n\n" + "\n".join(rows) + "\n"


def write_table(args, ops, res):
    with open(os.path.join(args.out, "results.md"), "w") as f:
        f.write(table(ops, res, os.path.join(args.out, "tree")))


def parser():
    ap = argparse.ArgumentParser(prog="mutate", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", nargs="?", help="folder for the tree, its build and the results")
    ap.add_argument("--ops", default=DEFAULT_OPS)
    ap.add_argument("--rev", default="HEAD", help="commit to copy (git archive)")
    ap.add_argument("--src", help="copy this tree instead of a commit")
    ap.add_argument("--label", default="^(unit|deck)$", help="ctest -L regex")
    ap.add_argument("--exclude-label", default="^(peer|scene|bench)$", help="ctest -LE regex")
    ap.add_argument("--quick", type=int, metavar="N", help="N operators, spread over the areas")
    ap.add_argument("--only", help="comma-separated operator ids")
    ap.add_argument("--redo", help="comma-separated operator ids to run again (after a test was added "
                    "to OUT/tree/tests: the tree is rebuilt first); `survived` for every survivor")
    ap.add_argument("--all-tests", action="store_true", help="no --stop-on-failure")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=int, default=300, help="per test, seconds")
    ap.add_argument("--nice", type=int, default=19)
    ap.add_argument("--detach", action="store_true")
    ap.add_argument("--status", action="store_true")
    ap.add_argument("--list", action="store_true", help="print the operators and whether they apply")
    return ap


def list_ops(args, ops):
    """--list: each operator and whether it applies, against OUT's tree, --src, or the
    committed file at --rev."""
    for op in ops:
        _, bad = locate(source_text(args, op["file"]), op)
        print(f"{op['id']:28s} {op['area']:12s} {bad or 'applies'}")
    return 0


def detach(args):
    """--detach: the same command again in the background, its output in OUT/mutate.log."""
    argv = [a for a in sys.argv[1:] if a != "--detach"]
    logpath = os.path.join(args.out, "mutate.log")
    with open(logpath, "a") as logf:
        p = subprocess.Popen([sys.executable, "-m", "grancohesive.mutate"] + argv, stdout=logf,
                             stderr=subprocess.STDOUT, start_new_session=True)
    print(f"tools/mutate: running in the background (pid {p.pid}), log {logpath}")
    return 0


def chosen_ops(args, ops, res):
    """The operators to run (--only, --quick, else all); --redo forgets their results first."""
    if args.only:
        wanted = set(args.only.split(","))
        ops_run = [op for op in ops if op["id"] in wanted]
    elif args.quick:
        ops_run = quick_sample(ops, args.quick)
    else:
        ops_run = ops
    if args.redo:
        redo = set(args.redo.split(","))
        for op in ops:
            r = res.data["mutants"].get(op["id"])
            if r and (op["id"] in redo or ("survived" in redo and r["verdict"] in ("survived", "equivalent"))):
                del res.data["mutants"][op["id"]]
        res.save()
    return ops_run


def configure_and_build(args, tree, build, logf):
    """Configure OUT/build against the host LAMMPS of tools/setup (once) and build the tree."""
    lmp_build = os.path.join(CACHE, f"lammps-{LAMMPS}", "build")
    if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
        srcs = [d for d in os.listdir(os.path.join(CACHE, f"lammps-{LAMMPS}", "source"))
                if d.startswith("lammps-")] if os.path.isdir(os.path.join(CACHE, f"lammps-{LAMMPS}", "source")) else []
        cmake = ["cmake", "-S", tree, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                 f"-DLAMMPS_BINARY_DIR={lmp_build}"]
        if srcs:
            cmake.append(f"-DLAMMPS_SOURCE_DIR={os.path.join(CACHE, f'lammps-{LAMMPS}', 'source', srcs[0], 'src')}")
        if run(cmake, logf=logf).returncode != 0:
            sys.exit(f"tools/mutate: configuring {build} failed (see {logf.name})")
    log(f"building {build}")
    if run(["cmake", "--build", build, "-j", str(args.jobs)], logf=logf).returncode != 0:
        sys.exit(f"tools/mutate: the unmutated tree does not build (see {logf.name})")


def baseline(args, res, build, logf):
    """The tests that fail on the unmutated tree (run once, then kept in OUT/results.json)."""
    if "baseline" not in res.data:
        log("running the tests on the unmutated tree")
        clear_failed(build)
        t0 = time.time()
        run(ctest_cmd(args, []), cwd=build, logf=logf)
        res.data["excluded"] = failed_tests(build)
        res.data["baseline"] = {"seconds": round(time.time() - t0, 1)}
        res.save()
        if res.data["excluded"]:
            log("fail unmutated, left out: " + ", ".join(res.data["excluded"]))
    return res.data["excluded"]


def verdict_of(args, op, build, exclude, logf):
    """Build the mutated plugin and run the tests: (verdict, the tests that caught it)."""
    if not build_plugin(build, args.jobs, logf):
        return "stillborn", []
    clear_failed(build)
    cmd = ctest_cmd(args, exclude) + ([] if args.all_tests else ["--stop-on-failure"])
    p = run(cmd, cwd=build, logf=logf)
    tests = failed_tests(build)
    if p.returncode != 0 and not tests:
        tests = ["ctest exit " + str(p.returncode)]
    return ("killed" if tests else ("equivalent" if op["equivalent"] else "survived")), tests


def mutant(args, op, tree, build, exclude, logf):
    """Plant op in the tree, judge it, restore the file: (verdict, tests, seconds), or
    (reason, [], None) when the snippet is stale or ambiguous."""
    path = os.path.join(tree, op["file"])
    original = open(path).read() if os.path.exists(path) else ""
    at, bad = locate(original, op)
    if bad:
        return bad, [], None
    mutated = original[:at] + op["replace"] + original[at + len(op["find"]):]
    t0 = time.time()
    try:
        with open(path, "w") as f:
            f.write(mutated)
        verdict, tests = verdict_of(args, op, build, exclude, logf)
    finally:
        with open(path, "w") as f:
            f.write(original)
    return verdict, tests, time.time() - t0


def main():
    ap = parser()
    args = ap.parse_args()
    ops = load_ops(args.ops)
    if args.list:
        return list_ops(args, ops)
    if not args.out:
        ap.error("OUT is required")
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    res = Results(args.out)
    if args.status:
        print(table(ops, res, os.path.join(args.out, "tree")), end="")
        return 0
    if args.detach:
        return detach(args)
    if args.nice:
        os.nice(args.nice)

    ops_run = chosen_ops(args, ops, res)
    tree = prepare_tree(args, res)
    build = os.path.join(args.out, "build")
    logf = open(os.path.join(args.out, "build.log"), "a")
    configure_and_build(args, tree, build, logf)
    exclude = baseline(args, res, build, logf)
    for op in ops_run:
        if res.done(op):
            continue
        verdict, tests, seconds = mutant(args, op, tree, build, exclude, logf)
        if seconds is None:
            log(f"{op['id']}: {verdict}")
            res.put(op, verdict)
        else:
            res.put(op, verdict, tests, seconds)
            log(f"{op['id']}: {verdict} {' '.join(tests)} ({seconds:.0f} s)")
        write_table(args, ops, res)
    build_plugin(build, args.jobs, logf)    # the tree as it was
    write_table(args, ops, res)
    log("done: " + table(ops, res, tree).splitlines()[2])
    return 0

if __name__ == "__main__":
    sys.exit(main())
