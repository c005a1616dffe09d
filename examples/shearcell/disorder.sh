#!/usr/bin/env bash
# The ensembles behind doc/disorder.md: the lattice, jittered, polydisperse and poured shear cells
# at p = 1e4, v_fr = 0.5 and 5, several seeds each; one tools/sweep call per (size, v_fr,
# kind of disorder), one run at a time.  Every call resumes (finished runs are skipped), so an
# interrupted ensemble goes on where it stopped when this is called again with the same OUTDIR.
#   examples/shearcell/disorder.sh [OUTDIR] [part ...]
# parts: small (729 discs: NT 27), medium (2209: NT 47), large (5041: NT 71): lattice, jitter
# 0.1, poly 0.1 and poured; ladder: jitter and poly 0.02 and 0.05 at 729 discs; fine: jitter and
# poly 0.005 at 729 discs (gaps of 2r (s - 1) = 0.014 and 0.01, below the attraction range);
# fine47: the same at 2209 discs; large5, large05: large at one velocity; friction: the friction
# law (figure 6) of jitter 0.1, poly 0.1 and poured at 729 discs, v_fr = 5, p = 1e3 .. 3e5;
# wallfreeze: jitter 0.1, poly 0.1 and poured with wallfreeze 2.5 (the settled bottom row frozen
# into the wall) at 729 and 2209 discs, v_fr = 5; wallfreeze71: the same at 5041; xl5: 10201
# discs (NT 101) at v_fr = 5, each run on 2 MPI ranks; xl05: the same at v_fr = 0.5; default
# small medium.  KINDS="poured lattice" (a subset of lattice jitter poly poured, the default) runs
# only those kinds of cell; NP=N sets the MPI ranks per run of xl5 and xl05 (default 2).
# The deck is copied to OUTDIR/in.shearcell on the first call and that copy is run by every
# later call, so that edits of the deck in the checkout do not mix into one ensemble.
# Every run first settles under the load (settle), then shears.  A deck with restke (the pour and
# the settle stop at rest, doc/disorder.md) settles until the cell is at rest, at most 500000 steps
# (SETTLE=N another cap; POURSTEPS=N a cap for the pours other than the deck's 500000); an OUTDIR
# whose copy of the deck is older settles 50000 steps, as its ensembles did.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-/tmp/grancoh-disorder}; shift || true
parts=${*:-small medium}
seeds=${SEEDS:-1,2,3}
kinds=" ${KINDS:-lattice jitter poly poured} "
sweep=$top/tools/sweep
mkdir -p "$out"
if [ ! -f "$out/in.shearcell" ]; then
  cp "$top/examples/shearcell/in.shearcell" "$out/in.shearcell"
  (cd "$top" && git log -1 --format='%H %cd' -- examples/shearcell/in.shearcell) > "$out/deck.commit" 2>/dev/null || true
fi
deck=$out/in.shearcell
pour=()
if grep -q '^variable restke ' "$deck"; then
  settle=${SETTLE:-500000}
  if [ -n "${POURSTEPS:-}" ]; then pour=(--set poursteps "$POURSTEPS"); fi
else
  settle=50000
fi
common=(--set p 1e4 --set settle "$settle" ${pour[@]+"${pour[@]}"})

# one size and velocity: the lattice once (it has no randomness: every seed gives the same cell),
# then jitter, poly and poured over the seeds
ensemble() {  # NT vfr steps outevery [MPI ranks per run]
  local nt=$1 vfr=$2 steps=$3 every=$4 d=$out/NT$1_vfr$2
  local fixed=("${common[@]}" --set NT "$nt" --set vfr "$vfr" --set steps "$steps" --set outevery "$every" --np "${5:-1}")
  local kind
  for kind in $kinds; do
    case $kind in
      lattice) "$sweep" "$deck" "$d/lattice" "${fixed[@]}" --var seed 1 ;;
      jitter) "$sweep" "$deck" "$d/jitter" "${fixed[@]}" --var jitter 0.1 --var seed "$seeds" ;;
      poly) "$sweep" "$deck" "$d/poly" "${fixed[@]}" --var poly 0.1 --var seed "$seeds" ;;
      poured) "$sweep" "$deck" "$d/poured" "${fixed[@]}" --set packing poured --var seed "$seeds" ;;
      *) echo "disorder.sh: unknown kind $kind in KINDS (lattice, jitter, poly, poured)" >&2; exit 1 ;;
    esac
  done
}

# one size, both velocities: jitter and poly at the given amounts (comma-separated) over the seeds
amounts() {  # NT steps-at-v_fr-0.5 amounts
  local nt=$1 steps05=$2 values=$3 vfr steps every kind
  for vfr in 5 0.5; do
    if [ $vfr = 5 ]; then steps=150000 every=20; else steps=$steps05 every=50; fi
    local fixed=("${common[@]}" --set NT "$nt" --set vfr $vfr --set steps $steps --set outevery $every)
    for kind in jitter poly; do
      "$sweep" "$deck" "$out/NT${nt}_vfr$vfr/$kind" "${fixed[@]}" --var $kind "$values" --var seed "$seeds"
    done
  done
}

# the friction law: mean shear against p, each kind over the seeds
friction() {  # vfr steps outevery
  local fixed=(--set settle "$settle" ${pour[@]+"${pour[@]}"} --set NT 27 --set vfr "$1" --set steps "$2" --set outevery "$3")
  local d=$out/friction_vfr$1 pressures=1e3,1e4,3e4,1e5,3e5    # 1e6 crushes the loose cells (overlap 0.5)
  "$sweep" "$deck" "$d/jitter" "${fixed[@]}" --set jitter 0.1 --var p $pressures --var seed "$seeds"
  "$sweep" "$deck" "$d/poly" "${fixed[@]}" --set poly 0.1 --var p $pressures --var seed "$seeds"
  "$sweep" "$deck" "$d/poured" "${fixed[@]}" --set packing poured --var p $pressures --var seed "$seeds"
}

# wallfreeze 2.5: does the cell still slide on its bottom?  One size, v_fr = 5
frozen_wall() {  # NT
  local fixed=("${common[@]}" --set NT "$1" --set vfr 5 --set steps 150000 --set outevery 20 --set wallfreeze 2.5)
  local d=$out/wallfreeze/NT$1
  "$sweep" "$deck" "$d/jitter" "${fixed[@]}" --set jitter 0.1 --var seed "$seeds"
  "$sweep" "$deck" "$d/poly" "${fixed[@]}" --set poly 0.1 --var seed "$seeds"
  "$sweep" "$deck" "$d/poured" "${fixed[@]}" --set packing poured --var seed "$seeds"
}

for part in $parts; do
  case $part in
    small)  ensemble 27 5 150000 20; ensemble 27 0.5 400000 50 ;;
    medium) ensemble 47 5 150000 20; ensemble 47 0.5 600000 50 ;;
    large)  ensemble 71 5 150000 20; ensemble 71 0.5 600000 50 ;;
    large5) ensemble 71 5 150000 20 ;;
    large05) ensemble 71 0.5 600000 50 ;;
    xl5) ensemble 101 5 150000 20 "${NP:-2}" ;;    # 10201 discs on 2 MPI ranks
    xl05) ensemble 101 0.5 600000 50 "${NP:-2}" ;;
    fine47) amounts 47 600000 0.005 ;;    # the smallest disorder at 2209 discs: its period law
    ladder) amounts 27 400000 0.02,0.05 ;;    # the amount of disorder, 729 discs
    fine) amounts 27 400000 0.005 ;;    # the smallest: the lattice's bonds still within reach
    friction) friction 5 150000 20 ;;
    wallfreeze) frozen_wall 27; frozen_wall 47 ;;
    wallfreeze71) frozen_wall 71 ;;
    *) echo "disorder.sh: unknown part $part (small, medium, large, large5, large05, ladder, fine, fine47, friction, wallfreeze, wallfreeze71, xl5, xl05)" >&2; exit 1 ;;
  esac
done
