#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's default sigma0 sweep (issue 8) as a Slurm batch job:
#   sbatch experiments/sigma0/sweep.slurm            (from the repository root, after scripts/bootstrap.sh)
#   SLIVERKIT=/path/to/sliverkit SIGMA0_OUT=/scratch/sigma0 sbatch experiments/sigma0/sweep.slurm
# Scale out with more tasks (e.g. sbatch --nodes=4 --ntasks-per-node=8 experiments/sigma0/sweep.slurm):
# the runs are shared out statically, the t-th run to rank t mod K; rank 0 gathers one CSV that
# does not depend on K.  Only rank 0 writes under SIGMA0_OUT; each worker's temporary point files
# go to its node's TMPDIR.  A requeued (or re-submitted) job resumes: --resume keeps the finished
# rows of the partial CSV and runs only the others.  Outside Slurm the script runs as it is (2 ranks).
#SBATCH --job-name=sliverkit-sigma0
#SBATCH --nodes=1
#SBATCH --ntasks=2
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=2G
#SBATCH --time=00:30:00
#SBATCH --output=sigma0-%j.log
#SBATCH --requeue
set -euo pipefail
sk=${SLIVERKIT:-./build/sliverkit}
out=${SIGMA0_OUT:-experiments/sigma0/main}
ranks=${SLURM_NTASKS:-2}
jobs=${SLURM_CPUS_PER_TASK:-1}
# Open MPI's mpirun takes the hosts and slots from the Slurm allocation (srun --mpi=pmix works
# too where Slurm was built with PMIx).  --bind-to none: with --cpus-per-task > 1 each rank's
# local workers (--jobs) must not share the one core mpirun would bind the rank to.
# Root (containers, not a cluster) needs Open MPI's explicit consent.
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
echo "sigma0 sweep: $ranks ranks x $jobs jobs, $("$sk" --version 2>/dev/null || echo sliverkit), out $out"
mpirun -np "$ranks" --bind-to none "$sk" sigma0 \
  --rho0 1.5,2,3 --n 5000 --omega0 0.1,0.2,0.3,0.45 --order random,worst-first --criterion sigma --seeds 5 \
  --jobs "$jobs" --resume --out "$out"
