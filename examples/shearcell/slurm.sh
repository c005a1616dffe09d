#!/bin/bash
# Slurm job for the shear cell with mpirun (3D: in.shearcell3d; DIM=2: in.shearcell), as a chain
# of jobs that outlives the time limit.  Submit once, from a checkout that has run tools/setup
# on the cluster (the plugin and the host LAMMPS must exist on its nodes):
#   sbatch examples/shearcell/slurm.sh                      # defaults below
#   NT=71 NZ=64 STEPS=1000000 sbatch --nodes=2 --time=12:00:00 examples/shearcell/slurm.sh
#   DIM=2 NT=147 STEPS=2000000 sbatch --ntasks=8 examples/shearcell/slurm.sh
#
# The chain: the deck writes a restart file every RESTARTEVERY steps (two files in turn, so a
# kill while writing leaves the other).  Each job first submits its follow-up, which waits for
# this job to end without success (time limit, node failure, preemption: Slurm's
# --dependency=afternotok), then runs the deck, continuing from the newest complete restart file
# in RUN_DIR when there is one.  The job that finishes the run ends with success and Slurm drops
# the follow-up (its dependency can never be met).  A LAMMPS error ends the chain (the job
# cancels its follow-up), so does a job that wrote no restart file (RESTARTEVERY too large for
# the time limit) and CHAIN_MAX jobs.  The outputs in RUN_DIR end as those of one job that ran
# to the end with the same RESTARTEVERY, bit for bit (tests/slurm); RUN_DIR/chain.txt lists the
# jobs and the step each started from.  At most RESTARTEVERY steps per job are lost: choose it so
# that a chunk takes a few minutes (sizing below).
#
# Sizing (measured on one core: ~1e7 atom-steps per CPU second in 3D above 10^4 spheres, ~2e7
# in 2D; doc/scaling.md, doc/performance.md):
#   atoms       = (NT + 1) * NT * NZ                  (NT=71, NZ=64: 327 000)
#   one cycle   ~ 0.3 * NT / v_fr time units = 3000 * NT / v_fr steps at dt = 1e-4
#                 (the stick-slip period grows with the height NT; 2D: 8 time units at NT=27)
#   core-hours  ~ atoms * steps / 1e7 / 3600           (327 000 atoms x 1e6 steps: ~9)
#   ranks       : one node (<= 32 ranks): >= 2000 atoms per rank (exchange <= 30 % of a step).
#                 Across nodes (InfiniBand class, 32 ranks per node): >= 10000 atoms per rank
#                 (exchange 25-35 %, weak efficiency ~70 % up to 1024 ranks); at ~2000 per rank
#                 the exchange takes half of the step: the floor, not the target.  327 000
#                 atoms: 32 ranks on one node, or 2-4 nodes (64-128 ranks, 5100-2600 per rank,
#                 exchange 31-45 %).  On Ethernet (10 GbE) stay on one node.  The model and
#                 its measurements: doc/scaling.md.
#   memory      : ~0.3 kB per atom plus ~4 MB per rank (1e6 spheres: 374 MB on 16 ranks).
#   checkpoints : a restart file holds ~160 bytes per atom (measured: 362 kB for the 2D cell of
#                 2256 discs; 52 MB at 327 000); RESTARTEVERY 100000 (the default) is a chunk of
#                 ~2 min at 327 000 atoms on 32 cores: a job loses at most that.
#   snapshots   : SNAPEVERY (default 100000) needs dump image with PNG support (the GRAPHICS
#                 package from LAMMPS 4 Jul 2026 on, often missing on clusters): without it the
#                 deck leaves the snapshots out and says so once in each job's log; DUMPIMAGE=off
#                 does the same on any LAMMPS.
# A job resumes only the run it belongs to: the deck checks each restart file's settings record
# against the variables below (all from the environment the follow-ups inherit) and stops the
# chain with an error naming any that differ.
#SBATCH --job-name=shearcell
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=shearcell-%j.out
#SBATCH --open-mode=append
set -euo pipefail
top=${SLURM_SUBMIT_DIR:-$PWD}
here=$top/examples/shearcell
dim=${DIM:-3}
[ "$dim" = 3 ] && deck=$here/in.shearcell3d || deck=$here/in.shearcell
# the first job names the run folder; its follow-ups inherit RUN_DIR with the environment
export RUN_DIR=${RUN_DIR:-$top/runs/shearcell${dim}d-${SLURM_JOB_ID:-local}}
export CHAIN_LINK=$((${CHAIN_LINK:-0} + 1))
chain_max=${CHAIN_MAX:-50}
mkdir -p "$RUN_DIR" && cd "$RUN_DIR"

# a job at its time limit is TIMEOUT (and its follow-up free to start) while its processes may
# still be dying: wait until they are gone before touching the run's files
if [ -n "${CHAIN_PREV:-}" ]; then
  while [ -n "$(squeue -h -j "$CHAIN_PREV" -t CG,R,S 2>/dev/null)" ]; do sleep 2; done
fi

# the newest complete restart file of this run (a file cut short by a kill does not count)
resume=$(PYTHONPATH="$top/python" /usr/bin/python3 - <<'EOF'
from grancohesive import lammps_run
found = lammps_run.newest_restart(["shearcell.restart.1", "shearcell.restart.2"])
print(f"{found[0]} {found[1]}" if found else "")
EOF
)
from_step=${resume#* }
[ -n "$resume" ] || from_step=0
if [ "$CHAIN_LINK" -gt 1 ] && [ "$(tail -n 1 chain.txt | awk '{print $7}')" = "$from_step" ]; then
  echo "slurm.sh: job ${CHAIN_LINK} of the chain would start from step $from_step again: the last" \
       "job wrote no restart file (RESTARTEVERY=${RESTARTEVERY:-100000} too large for its time limit?)" >&2
  exit 1
fi
echo "link $CHAIN_LINK job ${SLURM_JOB_ID:-local} from step $from_step $(date -u +%FT%TZ)" >> chain.txt

next=
if [ -n "${SLURM_JOB_ID:-}" ] && [ "$CHAIN_LINK" -lt "$chain_max" ]; then
  # the follow-up asks for what this job has: nodes, tasks, time limit, partition
  limit=$(squeue -h -j "$SLURM_JOB_ID" -o %l)
  per_node=${SLURM_NTASKS_PER_NODE:-$((SLURM_NTASKS / SLURM_JOB_NUM_NODES))}
  next=$(cd "$top" && CHAIN_PREV=$SLURM_JOB_ID sbatch --parsable --dependency=afternotok:"$SLURM_JOB_ID" --kill-on-invalid-dep=yes \
    --nodes="$SLURM_JOB_NUM_NODES" --ntasks="$SLURM_NTASKS" --ntasks-per-node="${per_node%%(*}" \
    --time="$limit" ${SLURM_CPUS_PER_TASK:+--cpus-per-task="$SLURM_CPUS_PER_TASK"} \
    ${SLURM_JOB_PARTITION:+--partition="$SLURM_JOB_PARTITION"} \
    --output="$RUN_DIR/slurm-%j.out" "$here/slurm.sh")
  next=${next%%;*}
fi

# one MPI rank per core; OpenMP off so that ranks do not oversubscribe the cores
export OMP_NUM_THREADS=1
args=(-in "$deck" -log "log.lammps.$CHAIN_LINK" -var shearcell "$here/in.shearcell"
      -var out shearcell -var NT "${NT:-47}" -var NZ "${NZ:-32}"
      -var p "${P:-1e4}" -var vfr "${VFR:-0.5}" -var steps "${STEPS:-600000}"
      -var restartevery "${RESTARTEVERY:-100000}" -var outevery "${OUTEVERY:-100}"
      -var layerevery "${LAYEREVERY:-1000}" -var snapevery "${SNAPEVERY:-100000}"
      -var dumpimage "${DUMPIMAGE:-auto}" -var thermo "${THERMO:-10000}")
[ -z "$resume" ] || args+=(-var resume "${resume% *}")
if ! mpirun -np "${SLURM_NTASKS:-${NP:-1}}" "$top/tools/lmp" "${args[@]}"; then
  [ -z "$next" ] || scancel "$next"
  echo "slurm.sh: LAMMPS stopped with an error (log.lammps.$CHAIN_LINK in $RUN_DIR): chain ended" >&2
  exit 1
fi
echo "done $(date -u +%FT%TZ)" >> chain.txt
/usr/bin/python3 "$top/tools/stickslip.py" shearcell.wall.dat || true
