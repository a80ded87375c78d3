# The gap workflow's evaluation on flights as a sweep: one job per case of gap-eval's plan, so the
# campaign can go to a cluster (`--backend slurm`, docs/cluster.md). Each job writes
# DIR/jobs/<id>/cases/<case>/score.json; DIR/sweep.csv has every case's score. For the README's
# table, copy the score.json files into one gap-eval directory and run
# `hongsim gap-eval --out THAT_DIR --summary-only` (as scripts/gap_eval_campaign.sh does).
name: gap_eval_flight
command: gap-eval
plan: {seeds: 5, only: flight}
cases: all
