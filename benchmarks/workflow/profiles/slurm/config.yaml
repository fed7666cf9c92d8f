# Snakemake 7 profile: every job of the workflow becomes a Slurm job (snakemake --profile THIS_FOLDER).
# Each job asks for its threads as CPUs, its resources.mem_mb and resources.runtime (minutes), and a GPU for
# the cuda backend (resources.slurm_extra); the logs go to logs/slurm/ in the working directory.
cluster: >-
  mkdir -p logs/slurm &&
  sbatch --parsable
  --job-name=canyon-{rule}
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --output=logs/slurm/{rule}-%j.log
  {resources.slurm_extra}
cluster-cancel: scancel
jobs: 100
latency-wait: 60
max-jobs-per-second: 10
printshellcmds: true
rerun-incomplete: true
