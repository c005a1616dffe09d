#!/bin/bash
# Slurm job for the 3D shear cell (in.shearcell3d) with mpirun.  Submit from a checkout that
# has run tools/setup on the cluster (the plugin and the host LAMMPS must exist on its nodes):
#   sbatch examples/shearcell/slurm.sh                      # defaults below
#   NT=71 NZ=64 STEPS=1000000 sbatch --nodes=2 examples/shearcell/slurm.sh
#
# Sizing (measured: ~1.4e6 atom-steps per second per core in 3D, ~6e6 in 2D):
#   atoms       = (NT + 1) * NT * NZ                  (NT=71, NZ=64: 327 000)
#   one cycle   ~ 0.3 * NT / v_fr time units = 3000 * NT / v_fr steps at dt = 1e-4
#                 (the stick-slip period grows with the height NT; 2D: 8 time units at NT=27)
#   core-hours  ~ atoms * steps / 1.4e6 / 3600         (327 000 atoms x 1e6 steps: ~65)
#   ranks       : keep 2000 atoms per rank or more; beyond that the halo exchange dominates
#                 (the log's "MPI processor grid" line shows how LAMMPS split the box).
#   memory      : well under 1 GB per rank.
#SBATCH --job-name=shearcell3d
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=shearcell3d-%j.out
set -euo pipefail
top=${SLURM_SUBMIT_DIR:-$PWD}
here=$top/examples/shearcell
run=${RUN_DIR:-$top/runs/shearcell3d-${SLURM_JOB_ID:-local}}
mkdir -p "$run" && cd "$run"
# one MPI rank per core; OpenMP off so that ranks do not oversubscribe the cores
export OMP_NUM_THREADS=1
mpirun -np "${SLURM_NTASKS:-32}" "$top/tools/lmp" -in "$here/in.shearcell3d" -log log.lammps \
  -var shearcell "$here/in.shearcell" -var NT "${NT:-47}" -var NZ "${NZ:-32}" \
  -var p "${P:-1e4}" -var vfr "${VFR:-0.5}" -var steps "${STEPS:-600000}" \
  -var outevery 100 -var layerevery 1000 -var snapevery 100000 -var thermo 10000
/usr/bin/python3 "$top/tools/stickslip.py" shearcell3d.wall.dat || true
