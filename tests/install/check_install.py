#!/usr/bin/env python3
"""`cmake --install` and LAMMPS's loading of plugins at start-up from LAMMPS_PLUGIN_PATH.

  check_install.py CMAKE BUILD_DIR DECK

Installs BUILD_DIR into a fresh prefix, checks the layout (plugin, manual page, modulefile),
takes the plugin folder from the installed modulefile, and runs DECK with its `plugin load`
line removed under LAMMPS_PLUGIN_PATH=<that folder>, serially and on 2 ranks, with the
LAMMPS executable itself ($GRANCOH_LMP, not tools/lmp: nothing puts the build folder on a
search path).  Its thermo output must equal that of DECK run as it is through tools/lmp
(the plugin of the build folder), and without LAMMPS_PLUGIN_PATH the stripped deck must fail
for want of the pair style.
"""
import os
import re
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from grancohesive import lammps_run  # noqa: E402
from grancohesive.lammps_run import compare, scratch, thermo_rows  # noqa: E402
from run_deck import finish, run  # noqa: E402

PLUGIN = "grancohesiveplugin.so"
LAYOUT = ("lib/lammps/plugins/" + PLUGIN, "share/doc/grancohesive/pair_gran_hooke_cohesive.rst",
          "share/doc/grancohesive/fix_wall_gran_cohesive.rst", "share/doc/grancohesive/README.md", "share/doc/grancohesive/examples/shearcell/in.shearcell",
          "share/doc/grancohesive/tools/stickslip.py", "share/doc/grancohesive/python/grancohesive/stickslip.py")


def lammps(deck, np, env, workdir):
    """The LAMMPS executable on DECK, with the environment env."""
    cmd = lammps_run.command(deck, (), np, echo="screen", lmp=os.environ["GRANCOH_LMP"])
    return lammps_run.run(cmd, workdir, timeout=600, env=env)


def install(cmake, build, prefix, failures):
    """cmake --install BUILD_DIR into prefix; False (the failure in failures) if it failed"""
    proc = subprocess.run([cmake, "--install", build, "--prefix", prefix],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(proc.stdout)
    if proc.returncode != 0:
        failures.append(f"cmake --install failed (exit {proc.returncode})")
        return False
    return True


def check_layout(prefix, failures):
    """every file of LAYOUT installed under prefix"""
    for path in LAYOUT:
        if not os.path.isfile(os.path.join(prefix, path)):
            failures.append(f"not installed: <prefix>/{path}")


def check_installed_tool(prefix, work, failures):
    """the installed tools/stickslip.py runs with the installed package, from no PYTHONPATH"""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    tool = os.path.join(prefix, "share", "doc", "grancohesive", "tools", "stickslip.py")
    proc = subprocess.run([sys.executable, tool, "--help"], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, env=env, cwd=work)
    if proc.returncode != 0 or "usage: stickslip.py" not in proc.stdout:
        failures.append(f"the installed tools/stickslip.py --help failed (exit {proc.returncode}):\n"
                        + proc.stdout[-2000:])


def modulefile_plugin_dir(prefix, failures):
    """the plugin folder the one installed modulefile prepends to LAMMPS_PLUGIN_PATH, which
    must be the installed one; None (the failure in failures) without one"""
    modules = os.path.join(prefix, "share", "modulefiles", "grancohesive")
    found = sorted(os.listdir(modules)) if os.path.isdir(modules) else []
    if len(found) != 1:
        failures.append(f"expected one modulefile in {modules}, found {found}")
        return None
    text = open(os.path.join(modules, found[0])).read()
    print(f"modulefile {found[0]}:\n{text}")
    m = re.search(r'^prepend-path\s+LAMMPS_PLUGIN_PATH\s+"?([^"\n]+)"?\s*$', text, re.M)
    if not m:
        failures.append("the modulefile does not prepend LAMMPS_PLUGIN_PATH")
        return None
    plugin_dir = m.group(1)
    if os.path.realpath(plugin_dir) != os.path.realpath(os.path.join(prefix, "lib/lammps/plugins")):
        failures.append(f"the modulefile's LAMMPS_PLUGIN_PATH {plugin_dir} is not the installed folder")
    return plugin_dir


def strip_plugin_load(deck, work, failures):
    """DECK without its one plugin load line, written to work; None (the failure in
    failures) if it has not exactly one"""
    lines = open(deck).read().splitlines(keepends=True)
    kept = [l for l in lines if not re.match(r"\s*plugin\s+load\b", l)]
    if len(lines) - len(kept) != 1:
        failures.append(f"{deck} has {len(lines) - len(kept)} plugin load lines, not one")
        return None
    stripped = os.path.join(work, "no_plugin_load.in")
    open(stripped, "w").write("".join(kept))
    return stripped


def check_fails_without_path(stripped, env, failures):
    """without LAMMPS_PLUGIN_PATH the stripped deck fails for want of the pair style"""
    with scratch() as run_dir:
        rc, out = lammps(stripped, 1, env, run_dir)
    print("--- without LAMMPS_PLUGIN_PATH:\n" + out[-1500:])
    if rc == 0 or "Unrecognized pair style 'gran/hooke/cohesive'" not in out:
        failures.append("without LAMMPS_PLUGIN_PATH the deck did not fail for want of the pair style")


def check_installed_runs(deck, stripped, env, plugin_dir, failures):
    """the stripped deck under LAMMPS_PLUGIN_PATH=plugin_dir, serially and on 2 ranks: it
    loads the plugin, and its thermo equals DECK's through tools/lmp; False (the failure in
    failures) if that reference run failed"""
    with scratch() as run_dir:
        rc, out = run(deck, 1, [], run_dir)
    reference = thermo_rows(out)
    if rc != 0 or not reference:
        failures.append(f"{deck} through tools/lmp failed (exit {rc}):\n{out[-2000:]}")
        return False
    env["LAMMPS_PLUGIN_PATH"] = plugin_dir
    for np in (1, 2):
        with scratch() as run_dir:
            rc, out = lammps(stripped, np, env, run_dir)
        print(f"--- LAMMPS_PLUGIN_PATH={plugin_dir}, {np} rank(s):\n" + out[-1500:])
        if rc != 0 or "Total wall time" not in out:
            failures.append(f"on {np} rank(s) under LAMMPS_PLUGIN_PATH the deck failed (exit {rc})")
            continue
        if f"Loaded 1 plugins from {plugin_dir}" not in out:
            failures.append(f"on {np} rank(s) LAMMPS did not report loading 1 plugin from {plugin_dir}")
        # serially the same binary code on the same input: bit for bit
        failures += compare(thermo_rows(out), reference, 0.0 if np == 1 else 1e-10, 0.0,
                            f"installed plugin on {np} rank(s) against the build's, serial")[0]
    return True


def main():
    cmake, build, deck = sys.argv[1:4]
    failures = []
    with scratch() as work:
        prefix = os.path.join(work, "prefix")
        if not install(cmake, build, prefix, failures):
            return finish(failures)
        check_layout(prefix, failures)
        check_installed_tool(prefix, work, failures)
        plugin_dir = modulefile_plugin_dir(prefix, failures)
        if plugin_dir is None:
            return finish(failures)
        stripped = strip_plugin_load(deck, work, failures)
        if stripped is None:
            return finish(failures)
        # no search path leads to the build folder
        env = {k: v for k, v in os.environ.items() if k not in ("LAMMPS_PLUGIN_PATH", "LD_LIBRARY_PATH")}
        check_fails_without_path(stripped, env, failures)
        if not check_installed_runs(deck, stripped, env, plugin_dir, failures):
            return finish(failures)
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
