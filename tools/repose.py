#!/usr/bin/python3
"""tools/repose.py: the angle of repose of a pile in a rotating drum (examples/drum), from a LAMMPS dump.

The code is python/grancohesive/repose.py; this runs it as
`python3 -m grancohesive.repose` with every argument and python/ of this checkout on PYTHONPATH (`tools/repose.py --help`)."""
import os
import sys

top = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
path = [os.path.join(top, "python")] + [p for p in [os.environ.get("PYTHONPATH")] if p]
os.execve(sys.executable, [sys.executable, "-m", "grancohesive.repose"] + sys.argv[1:],
          dict(os.environ, PYTHONPATH=os.pathsep.join(path)))
