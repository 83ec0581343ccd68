#!/usr/bin/env bash
# A Slurm job array over a grasp-dataset manifest: task I of N runs
# `inertigrasp batch MANIFEST --out DIR --shard I/N`, i.e. the objects with
# manifest index % N == I, so the N tasks cover the manifest exactly once.
# Each object is written to DIR/<name>.h5 through a temporary name, so a
# cancelled, preempted or failed task is resumed by resubmitting the same
# array (finished objects are skipped), and re-sharding (another N) is safe.
#
#   sbatch --array=0-63 python/batch/slurm_array.sh MANIFEST DIR [plan options...]
#
# (--array=0-63 makes 64 tasks; SLURM_ARRAY_TASK_COUNT is their number.)
# Needs the tool, the manifest, the meshes and DIR on a file system every
# node sees. Not tested here (no Slurm on this machine); the same command
# with --shard I/N is what tests/apps/batch_cli_test.py checks.
#SBATCH --job-name=inertigrasp-batch
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=2G
#SBATCH --time=04:00:00
#SBATCH --output=inertigrasp-batch-%A_%a.log
set -euo pipefail

manifest=${1:?usage: sbatch --array=0-N python/batch/slurm_array.sh MANIFEST DIR [plan options]}
out=${2:?usage: sbatch --array=0-N python/batch/slurm_array.sh MANIFEST DIR [plan options]}
shift 2
tool=${INERTIGRASP_TOOL:-${SLURM_SUBMIT_DIR:-.}/build/apps/inertigrasp}

# SLURM_ARRAY_TASK_COUNT counts the tasks of the array; an array given with
# a step or a list (--array=0-63:2) would leave gaps: use a plain range.
task=${SLURM_ARRAY_TASK_ID:?not a Slurm array task (submit with sbatch --array=0-N)}
count=${SLURM_ARRAY_TASK_COUNT:?}
[ "${SLURM_ARRAY_TASK_MIN:-0}" -eq 0 ] || { echo "slurm_array.sh: the array must start at 0" >&2; exit 2; }

# One object per CPU, each planned with one thread (results do not depend on it).
exec "$tool" batch "$manifest" --out "$out" --shard "$task/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
