#!/usr/bin/env bash
# The full Fig. 4 replication as a Slurm job array: task i of n runs `termes-bench --experiment
# fig4 --shard i/n` (series i, i+n, ...: a series is one compiler on one family, so at most
# 4 x compilers tasks do any work; the others write a CSV with just its header).
#
#   sbatch bench/fig4/slurm-array.sh                 # from the repository, after building
#   sbatch --array=1-8 bench/fig4/slurm-array.sh     # fewer, longer tasks
#   sbatch bench/fig4/slurm-array.sh --quick         # arguments go to termes-bench
#
# Afterwards (the shards' CSVs need no merging: readers skip repeated headers):
#   build/release/apps/termes-bench/termes-bench --summarize bench/results/fig4-full/shard-*.csv
#   gnuplot -e "csv='$(echo bench/results/fig4-full/shard-*.csv)'; output='bench/results/fig4-full'" \
#     bench/fig4/plot.gnuplot
# or one CSV: { head -n 1 shard-1.csv; tail -q -n +2 shard-*.csv; } > fig4-full.csv
#
# Environment: TERMES_BENCH (the binary; default build/release/apps/termes-bench/termes-bench),
# FIG4_OUTPUT (folder of the shard CSVs; default bench/results/fig4-full).
#SBATCH --job-name=termes-fig4
#SBATCH --array=1-24
#SBATCH --cpus-per-task=1
#SBATCH --mem=8G
#SBATCH --time=12:00:00
#SBATCH --output=fig4-%A_%a.log
set -euo pipefail

bench="${TERMES_BENCH:-build/release/apps/termes-bench/termes-bench}"
output="${FIG4_OUTPUT:-bench/results/fig4-full}"
task="${SLURM_ARRAY_TASK_ID:?run this through sbatch (or set SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT)}"
tasks="${SLURM_ARRAY_TASK_COUNT:?run this through sbatch}"
mkdir -p "$output"

# One run at a time per task (the measurement is single-threaded); a memory limit below the
# job's, so that a runaway compiler is recorded as a crash instead of Slurm killing the task.
"$bench" --experiment fig4 --shard "$task/$tasks" --memory-limit 7000 \
  --csv "$output/shard-$task.csv" "$@"
