#!/usr/bin/python3
"""tools/stickslip.py: stick-slip analysis of the shear cell's wall stress (examples/shearcell/in.shearcell).

The code is python/grancohesive/stickslip.py; this runs it as
`python3 -m grancohesive.stickslip` with every argument and python/ of this checkout on PYTHONPATH (`tools/stickslip.py --help`)."""
import os
import sys

top = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
path = [os.path.join(top, "python")] + [p for p in [os.environ.get("PYTHONPATH")] if p]
os.execve(sys.executable, [sys.executable, "-m", "grancohesive.stickslip"] + sys.argv[1:],
          dict(os.environ, PYTHONPATH=os.pathsep.join(path)))
