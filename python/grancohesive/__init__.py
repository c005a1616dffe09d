"""The library code of gran/hooke/cohesive's tools: import it with python/ of the checkout on
PYTHONPATH (tools/python, the tools' entry points and the test environment put it there).

  lammps_run     one way to run LAMMPS (tools/lmp, mpirun), restart files, thermo parsing
  table          CSV tables: reading them with a --where filter
  stickslip      slip detection, critical stress, period, drop, fits   (tools/stickslip.py)
  figures        the paper's figures and ensemble plots                 (tools/figures.py)
  repose         the angle of repose of a drum's pile                   (tools/repose.py)
  sweep          parameter sweeps, resumable from restart files         (tools/sweep)
  bench          the benchmark suite                                    (tools/bench)
  accuracy       the timestep ladder                                    (tools/accuracy)
  scaling        counts of the 3D shear cell for the scaling model      (tools/scaling)
  scaling_model  the scaling model itself                               (tools/scaling model)
  mutate         mutation testing of src/                               (tools/mutate)
  profiles       area fraction, contacts and displacement per height band of a shear cell
                 (tools/python -m grancohesive.profiles)

Each command in tools/ runs `python3 -m grancohesive.<module>` with the same arguments.
"""
