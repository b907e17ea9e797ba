#!/usr/bin/env bash
# A swarmbench sweep on a Slurm cluster, one MPI job: rank 0 stores into the database,
# every other rank runs tasks on its node's cores. Submit from a clone that has been
# built (cmake --preset release && cmake --build --preset release):
#
#   sbatch scripts/slurm-sweep.sbatch experiments/specs/hbmo-sweep.toml results/hbmo-sweep.db
#
# Resubmitting the same command after a timeout, a node failure or scancel runs only
# the missing tasks (docs/experiments.md, "Across machines").
#SBATCH --job-name=swarmbench
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=04:00:00
#SBATCH --output=swarmbench-%j.log
set -euo pipefail
spec=${1:?usage: sbatch scripts/slurm-sweep.sbatch SPEC DB}
db=${2:?usage: sbatch scripts/slurm-sweep.sbatch SPEC DB}
# One rank per node runs tasks on its 32 cores, and one extra rank, rank 0, stores: it
# mostly sleeps, so it shares the first node (OpenMPI's mpirun reads the allocation
# from Slurm; `srun --mpi=pmix` works too where Slurm has PMIx).
mpirun -np $((SLURM_NTASKS + 1)) --oversubscribe \
  build/release/cli/swarmbench run "$spec" --mpi --db "$db" --threads "$SLURM_CPUS_PER_TASK" --quiet
