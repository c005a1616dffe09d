#!/bin/bash
# The drum with and without the attraction, then the angle of repose of each against time:
#   examples/drum/run.sh [OUTDIR] [RANGE]      (default OUTDIR drum-out, RANGE 0.005)
# Writes OUTDIR/dry.* and OUTDIR/cohesive.* (thermo, dump, the angle per dumped step in
# *.dump.repose, snapshots where dump image writes PNG) and OUTDIR/repose.png (both angles
# against time).  Extra LAMMPS arguments from LMPARGS (e.g. LMPARGS="-var nrun 50000").
set -e
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
out=${1:-drum-out}
range=${2:-0.005}
mkdir -p "$out"
cd "$out"
R=20
for run in "dry 0" "cohesive $range"; do
  set -- $run
  "$top/tools/lmp" -in "$here/in.drum" -var out "$1" -var range "$2" -var snapevery 25000 \
    -log "$1.log" $LMPARGS > /dev/null
done
dt=$(awk '$1 == "variable" && $2 == "dt" {print $4}' "$here/in.drum")
"$top/tools/repose.py" dry.dump --radius $R --dt "$dt" --label "range 0" --from-time 100 \
  --compare cohesive.dump --label2 "range $range" --plot repose.png
