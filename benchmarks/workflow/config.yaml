# The benchmark matrix of the workflow; override any key with --configfile FILE or --config KEY=VALUE.
canyon: canyon          # the canyon program: a path, or a name on PATH
sequences: []           # sequence directories (their names label the runs, so they must differ)
methods: [all]          # registry names, or all
backends: [cpu, cuda]   # unavailable ones are skipped with a notice (see assume_backends)
report: report          # the report directory; runs go to REPORT/runs/SEQ/METHOD/BACKEND
threads: 2              # CPU threads per run (and the cores a job asks for)
max_frames: 0           # frames per run, 0: all
delta_meters: 0         # > 0: RPE also over pose pairs this many metres of path apart
params_file: ""         # JSON parameters for every run (canyon odometry --config)
period: 0.1             # seconds between scans when a sequence has no stamps
assume_backends: false  # true: keep backends the submitting machine lacks (cluster nodes may have them)
mem_mb: 4000            # memory a run asks the cluster for
runtime_min: 120        # wall time a run asks the cluster for
