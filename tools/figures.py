#!/usr/bin/python3
"""tools/figures.py: figures that stand beside Matthey and Hansen (1998), figures 2 to 6 (PNG, matplotlib Agg).

The code is python/grancohesive/figures.py; this runs it as
`python3 -m grancohesive.figures` with every argument and python/ of this checkout on PYTHONPATH (`tools/figures.py --help`)."""
import os
import sys

top = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
path = [os.path.join(top, "python")] + [p for p in [os.environ.get("PYTHONPATH")] if p]
os.execve(sys.executable, [sys.executable, "-m", "grancohesive.figures"] + sys.argv[1:],
          dict(os.environ, PYTHONPATH=os.pathsep.join(path)))
