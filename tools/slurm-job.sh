#!/bin/bash
# An example Slurm batch script for Shard: `sbatch tools/slurm-job.sh deck.toml`.
# Adjust the resources to your cluster; Shard needs nothing but MPI on the compute nodes.
#SBATCH --job-name=shard
#SBATCH --ntasks=64
#SBATCH --time=04:00:00
#SBATCH --output=shard-%j.log
set -euo pipefail
deck=${1:?usage: sbatch tools/slurm-job.sh deck.toml}
srun build/shard "$deck"
