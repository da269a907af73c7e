#!/bin/bash
# A scan on a Slurm cluster: 4 nodes x 32 tasks, one case per task at a
# time (rank 0 also runs cases while it hands out the others).
#SBATCH --job-name=flange-scan
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
# The scan folder must be on a file system every node sees (the cases'
# results, prepared/ and the journal are written there); keep it off a
# node-local /tmp. A job that hits its time limit is started again with the
# same command and runs only the cases its journal does not hold.
set -euo pipefail
module load openmpi 2>/dev/null || true
srun --mpi=pmix flange scan vehicle1_speed_inclination.toml -o "$SLURM_SUBMIT_DIR/speed_inclination" -q
# or, with OpenMPI's own launcher inside the allocation:
#   mpirun flange scan vehicle1_speed_inclination.toml -o "$SLURM_SUBMIT_DIR/speed_inclination" -q
