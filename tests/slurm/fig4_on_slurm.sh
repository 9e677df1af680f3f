#!/usr/bin/env bash
# The Fig. 4 job array on a real Slurm cluster (tests/CMakeLists.txt, fig4_on_slurm; docs/bench.md,
# "On a Slurm cluster"):
#   fig4_on_slurm.sh REPOSITORY TERMES_BENCH SCRATCH [TASKS]
# brings up a one-node cluster from Debian's packages (munge, slurmctld, slurmd), all of it in
# SCRATCH: munged with a key and socket of its own, slurmctld and slurmd on free unprivileged
# ports with process tracking by /proc (proctrack/linuxproc, task/none: no cgroups needed).
# It submits bench/fig4/slurm-array.sh as a job array of TASKS tasks (default 5) on a small
# ladder, waits for it, summarises the shards with termes-bench --summarize, and checks that
# together they hold every run of the experiment exactly once, with the statuses of the same
# experiment run here without Slurm. Every daemon it started is stopped at the end, whatever
# happens. Exit 77 (ctest: skipped) where Slurm cannot run: not root, a package missing, or a
# daemon that does not start (the reason and its log are printed).
set -uo pipefail
repository="$1" bench="$2" scratch="$3" tasks="${4:-5}"
# The ladder: two sizes, 6 and 7 (the unbuildable families start at 6; Edge-CSP needs 7 s on the
# 9 x 9 rafts and times out on 10 x 10), two runs each, every registered compiler on the four
# families: every run finishes, so the statuses do not depend on the machine's speed.
ladder=(--sizes 6,7 --runs 2 --time-limit 60)

skip() {
  echo "skipped: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "not root: munged, slurmctld and slurmd are started as root here"
for program in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$program" >/dev/null ||
    skip "$program is not installed (Debian packages munge slurmctld slurmd slurm-client; build.sh installs them)"
done

rm -rf "$scratch"
mkdir -p "$scratch"/{munge,state,spool,log,shards}
chmod 700 "$scratch/munge"
pids=()
stop_cluster() {
  local pid
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  for _ in $(seq 50); do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.2
  done
  for pid in "${pids[@]}"; do
    if kill -0 "$pid" 2>/dev/null; then
      echo "note: $pid did not stop on SIGTERM; killed"
      kill -KILL "$pid" 2>/dev/null
    fi
  done
  pids=()
}
trap stop_cluster EXIT
show_logs() {
  for log in "$scratch"/log/*.log; do
    [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
  done
}

# A free TCP port on the loopback address (the kernel's choice; free when this runs).
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# munge: a key of its own, its socket in the scratch folder.
socket="$scratch/munge/munge.socket"
mungekey --create --keyfile="$scratch/munge/munge.key" --force >/dev/null 2>&1 ||
  skip "mungekey cannot create a key"
munged --foreground --force --socket="$socket" --key-file="$scratch/munge/munge.key" \
  --pid-file="$scratch/munge/munged.pid" --log-file="$scratch/log/munged.log" \
  --seed-file="$scratch/munge/munged.seed" 2>>"$scratch/log/munged.log" &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || { show_logs; skip "munged did not start"; }

host="$(hostname -s)"
controller_port="$(free_port)"
node_port="$(free_port)"
export SLURM_CONF="$scratch/slurm.conf"
cat >"$SLURM_CONF" <<EOF
# A one-node cluster of tests/slurm/fig4_on_slurm.sh, everything under $scratch.
ClusterName=termes-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$controller_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/state/slurmctld.pid
SlurmdPidFile=$scratch/spool/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=2048 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -i -f "$SLURM_CONF" >>"$scratch/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >>"$scratch/log/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 100); do
  state="$(sinfo -h -n "$host" -o %t 2>/dev/null)"
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || { show_logs; skip "the Slurm node did not come up (state '${state:-none}')"; }
echo "slurm: $(sinfo -V) cluster up, node $host idle (ports $controller_port, $node_port)"

# The job array, as docs/bench.md has users submit it; command-line options override the
# script's #SBATCH lines (the sizes of a real cluster: 24 tasks, 8 GB, 12 hours).
start=$SECONDS
submitted="$(timeout 300 sbatch --wait --parsable --array=1-"$tasks" --mem=500M --time=30 \
  --chdir="$repository" --output="$scratch/log/fig4-%A_%a.log" \
  --export=ALL,TERMES_BENCH="$bench",FIG4_OUTPUT="$scratch/shards" \
  "$repository/bench/fig4/slurm-array.sh" "${ladder[@]}" --quiet)"
status=$?
echo "slurm: job array $submitted of $tasks tasks ended with status $status after $((SECONDS - start)) s"
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
[ "$status" -eq 0 ] || { show_logs; fail "the job array failed (sbatch --wait: $status)"; }
[ -z "$(squeue -h 2>/dev/null)" ] || fail "jobs are left in the queue: $(squeue -h)"
stop_cluster
trap - EXIT

shards=()
for task in $(seq "$tasks"); do
  shard="$scratch/shards/shard-$task.csv"
  [ -f "$shard" ] || fail "task $task wrote no $shard"
  shards+=("$shard")
done
echo "--- termes-bench --summarize shard-*.csv"
"$bench" --summarize "${shards[@]}" || fail "termes-bench --summarize of the shards"

# The same experiment here, without Slurm (one shard: every series).
"$bench" --experiment fig4 "${ladder[@]}" --quiet --csv "$scratch/local.csv" >/dev/null ||
  fail "the local run"
# One line per run, "compiler,family,size,run,seed status", sorted; headers skipped.
runs() { awk -F, '$1 != "compiler" && NF == 10 { print $1 "," $2 "," $3 "," $6 "," $7 " " $8 }' "$@" | sort; }
runs "${shards[@]}" >"$scratch/shard-runs.txt"
runs "$scratch/local.csv" >"$scratch/local-runs.txt"
repeated="$(cut -d' ' -f1 "$scratch/shard-runs.txt" | uniq -d)"
[ -z "$repeated" ] || fail "runs in more than one shard: $repeated"
count="$(wc -l <"$scratch/shard-runs.txt")"
[ "$count" -gt 0 ] || fail "the shards hold no run"
if ! diff "$scratch/local-runs.txt" "$scratch/shard-runs.txt" >"$scratch/difference.txt"; then
  head -n 20 "$scratch/difference.txt"
  fail "the shards' runs and statuses differ from the local run's (< local, > shards)"
fi
echo "shards: $count runs in $tasks shards, each exactly once, statuses as in the local run: $(cut -d' ' -f2 "$scratch/shard-runs.txt" | sort | uniq -c | awk '{printf "%s%s %s", (NR > 1 ? ", " : ""), $1, $2}')"
if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "fig4 on slurm: every check passed"
