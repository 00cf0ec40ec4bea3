#!/usr/bin/env bash
# The step after sweep-array.sh: joins every shard of $OUT into $MERGED (rows, summary or chart,
# plan). It refuses shards of different plans and a shard whose last row was cut off by a killed
# task (resubmit that task first), and says how many episodes of the plan are still missing.
#SBATCH --job-name=cnl-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=cnl-merge-%j.log
set -euo pipefail

OUT="${OUT:-cnl-shards}"
MERGED="${MERGED:-cnl-merged}"
read -r -a CNL <<< "${CNL:-java -jar target/cnl-cli.jar}"

shopt -s nullglob
shards=("$OUT"/shard-*)
if [ "${#shards[@]}" -eq 0 ]; then
    echo "merge.sh: no shard in $OUT (expected $OUT/shard-1, $OUT/shard-2, ...)" >&2
    exit 2
fi
exec "${CNL[@]}" merge --out "$MERGED" "${shards[@]}"
