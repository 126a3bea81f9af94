#!/bin/bash
# Production driver for the YADE cylinder reference (paper Sec. 4.4).
# Runs, one after another (never two YADE processes at once), for every domain length in LS and
# every seed in SEEDS: cylflow.py phase=all (prepare, freed, fixed), then the post-processing.
#
#   cd /work/main && mkdir -p validation/yade/results && nohup validation/yade/runAll.sh > validation/yade/results/runAll.out 2>&1 &
#
# Environment overrides (defaults in brackets):
#   LS      domain lengths in grain diameters      ["100", the paper's]
#   SEEDS   random packings                        ["1 2 3 4"]
#   EXTRA   extra key=value for cylflow.py          [""]   e.g. EXTRA="rhoCyl=bulk release=fixedEnd tFreed=6"
#   YADE    YADE executable                         [yade]
#   THREADS YADE threads (-j): 1 is bit-for-bit repeatable, 2 uses both cores of this machine [1]
#   OUTDIR  where results/ and states/ are written  [this directory]
# Re-running the same command continues where it stopped: finished phases are skipped and an
# interrupted phase restarts from its last checkpoint (states/<case>/<phase>_ckpt.yade.gz).
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
LS=${LS:-"100"}
SEEDS=${SEEDS:-"1 2 3 4"}
EXTRA=${EXTRA:-""}
YADE=${YADE:-yade}
THREADS=${THREADS:-1}
OUTDIR=${OUTDIR:-$HERE}
RES="$OUTDIR/results"
mkdir -p "$RES/logs"
LOG="$RES/runAll.log"

# one YADE at a time: a second runAll.sh refuses to start
exec 9>"$HERE/.runAll.lock"
if ! flock -n 9; then
    echo "another runAll.sh is running (lock $HERE/.runAll.lock)"; exit 1
fi

echo "$(date '+%F %T') runAll start: LS='$LS' SEEDS='$SEEDS' EXTRA='$EXTRA' THREADS=$THREADS host=$(hostname) nproc=$(nproc)" | tee -a "$LOG"
for L in $LS; do
    for s in $SEEDS; do
        out="$RES/logs/L${L}_s${s}${EXTRA:+_$(echo "$EXTRA" | tr ' =/' '_-_')}.out"
        for attempt in 1 2; do
            t0=$(date +%s)
            echo "$(date '+%F %T') start L=$L seed=$s attempt=$attempt: $YADE -j$THREADS -n -x cylflow.py phase=all seed=$s L=$L $EXTRA" | tee -a "$LOG"
            # shellcheck disable=SC2086
            ( cd "$HERE" && nice -n 19 "$YADE" -j"$THREADS" -n -x cylflow.py phase=all seed="$s" L="$L" outDir="$OUTDIR" $EXTRA ) >> "$out" 2>&1
            rc=$?
            t1=$(date +%s)
            echo "$(date '+%F %T') end   L=$L seed=$s rc=$rc wall=$((t1 - t0)) s (log $out)" | tee -a "$LOG"
            [ $rc -eq 0 ] && break      # a failed attempt is retried once; it resumes from the checkpoint
        done
    done
done
/usr/bin/python3 "$HERE/post.py" "$RES" >> "$LOG" 2>&1
echo "$(date '+%F %T') runAll done; summary in $RES/summary/" | tee -a "$LOG"
