#!/usr/bin/env bash
# The runs behind doc/reproduction.md, one tools/sweep call per figure; each call resumes
# (finished runs are skipped).  Usage: examples/shearcell/reproduce.sh [OUTDIR] [part ...]
# parts: fig3 fig4 fig6 fig6long sens big (default: all in that order).  Wall-clock on one core of a
# shared 2-core machine is given in doc/reproduction.md.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-/tmp/grancoh-repro}; shift || true
deck=$top/examples/shearcell/in.shearcell
sweep=$top/tools/sweep
parts=${*:-fig3 fig4 fig6 fig6long sens big}
for part in $parts; do
  case $part in
    fig3) # p = 1e4, v_fr = 0.5: 729 and 2209 discs; rows' velocity and snapshots on the small one
      $sweep "$deck" "$out/fig3" --var NT 27 --set steps 400000 --set outevery 50 \
        --set layerevery 100 --set snapevery 20000
      $sweep "$deck" "$out/fig3" --var NT 47 --set steps 800000 --set outevery 50 \
        --set snapevery 100000 ;;
    fig4) # as fig3 with v_fr = 5
      $sweep "$deck" "$out/fig4" --var NT 27,47 --set vfr 5 --set steps 150000 --set outevery 20 ;;
    fig6) # the friction law, 729 discs: v_fr = 0.5 at pressures 10 .. 3e5 (p = 1e6 needs
      # a longer run: its period grows with the critical stress) and v_fr = 5 at 10 .. 1e6
      $sweep "$deck" "$out/fig6" --var vfr 0.5 --var p 10,100,1e3,1e4,1e5,3e5 \
        --set steps 500000 --set outevery 50
      $sweep "$deck" "$out/fig6" --var vfr 5 --var p 10,100,1e3,1e4,1e5,3e5,1e6 \
        --set steps 150000 --set outevery 20 ;;
    fig6long) # p = 1e6 at v_fr = 0.5
      $sweep "$deck" "$out/fig6" --var vfr 0.5 --var p 1e6 --set steps 1200000 --set outevery 50 ;;
    sens) # choices that move the numbers: mass, top-row rotation, load per disc, noise
      $sweep "$deck" "$out/sens" --var mass 10,100 --set steps 400000 --set outevery 50
      $sweep "$deck" "$out/sens" --var toprot 1 --set steps 400000 --set outevery 50
      $sweep "$deck" "$out/sens" --var vnoise 0.01 --set steps 400000 --set outevery 50 ;;
    big) # 5041 discs, v_fr = 0.5: the first slips, with snapshots (figure 2)
      $sweep "$deck" "$out/big" --var NT 71 --set steps 400000 --set outevery 50 \
        --set snapevery 25000 ;;
    *) echo "unknown part $part" >&2; exit 1 ;;
  esac
done
