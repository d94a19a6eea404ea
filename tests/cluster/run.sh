#!/usr/bin/env bash
# The cluster test (issue #15; `make cluster-test`, also the last step of .ci/run): from
# scratch, a real one-node SLURM from Debian's packages, then tests/cluster/test_slurm.py
# sends a small study and a failing run through `--executor slurm` with the project's
# profile. Every daemon it started is stopped by PID when it ends, also on failure.
# Needs root (apt-get, daemons); installs the venv's slurm extra itself. Prints its wall
# time: set-up, run, stop.
set -euo pipefail
cd "$(dirname "$0")/../.."
source tests/cluster/slurm_node.sh

#: The partition of the test cluster: given to Snakemake as a user would, never in the
#: project's profile.
PARTITION=ci
#: Bound of the pytest run (s); the test's own Snakemake calls are bounded tighter.
RUN_TIMEOUT_S=600
PYTHON=${PYTHON_BIN:-.venv/bin/python}

if [[ $(id -u) != 0 ]]; then
    echo "the cluster test installs packages and starts daemons: run it as root" >&2
    exit 2
fi
SCRATCH=$(mktemp -d /tmp/dascs-cluster-test.XXXXXX)
chmod 755 "$SCRATCH"
stopped=
stop_cluster() {
    [[ -n $stopped ]] && return 0
    stopped=1
    slurm_stop "$SCRATCH/slurm"
}
trap stop_cluster EXIT
trap 'exit 130' INT TERM

start=$SECONDS
make --no-print-directory .venv/.installed-slurm
slurm_install
slurm_configure "$SCRATCH/slurm" "$PARTITION"
slurm_start "$SCRATCH/slurm"
setup_s=$((SECONDS - start))

start=$SECONDS
status=0
DASCS_SLURM_DIR=$SCRATCH/slurm DASCS_SLURM_PARTITION=$PARTITION MPLBACKEND=Agg \
    timeout -k 10 "$RUN_TIMEOUT_S" "$PYTHON" -m pytest tests/cluster -v -s -p no:cacheprovider \
    --basetemp "$SCRATCH/pytest" || status=$?
run_s=$((SECONDS - start))

start=$SECONDS
stop_cluster
stop_s=$((SECONDS - start))
echo "cluster test wall time: set-up ${setup_s} s (plugin, packages, slurm.conf, daemons, node" \
     "idle), run ${run_s} s (the tests), stop ${stop_s} s; total $((setup_s + run_s + stop_s)) s"
if ((status == 0)); then
    rm -rf "$SCRATCH"
else
    echo "cluster test FAILED (exit $status); SLURM's logs and the runs are kept in $SCRATCH" >&2
fi
exit "$status"
