#!/usr/bin/env bash
# The cluster test (issue #15; `make cluster-test`, also run by .ci/run, in the background beside its tests): from
# scratch, a real one-node SLURM from Debian's packages, then tests/cluster/slurm_checks.py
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
#: The venv it runs in, with the slurm extra added: the project's own by default;
#: DASCS_CLUSTER_VENV names another (CI runs this test beside the other tests, whose venv
#: must not get the executor plugin while they run: it imports pandas at every parse).
#: That one is layered on the project's (see layer_venv).
VENV_DIR=${DASCS_CLUSTER_VENV:-.venv}
PYTHON=$VENV_DIR/bin/python

# layer_venv DIR: a venv in DIR that sees .venv's packages (a .pth file runs
# site.addsitedir on .venv's site-packages, so .venv's own .pth files count too) and holds
# only what pip adds to it: the slurm extra's few packages, about 5 s of CPU where a full
# install of the lock takes about a minute, while the tests beside it need both cores.
# .venv stays as it was. Nothing to do if DIR has a Python already.
layer_venv() {
    local dir=$1 site base
    [[ -x $dir/bin/python ]] && return 0
    .venv/bin/python -m venv --without-pip "$dir"
    site=$("$dir/bin/python" -c 'import sysconfig; print(sysconfig.get_path("purelib"))')
    base=$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_path("purelib"))')
    echo "import site; site.addsitedir('$base')" >"$site/dascs-base-venv.pth"
    touch "$dir/.installed"  # the Makefile's stamp of a full venv: .venv's packages are in it
}

if [[ $(id -u) != 0 ]]; then
    # A CI runner that is not root but may sudo without a password (GitHub's): go again
    # as root, keeping the environment (PYTHON, MPLBACKEND).
    if sudo -n true 2>/dev/null; then
        exec sudo -E bash "$0" "$@"
    fi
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
tests_pid=
# Stopped from outside: end the tests first (their Snakemake's process group goes with
# them, see slurm_checks.py; `timeout -k` below bounds that), then the EXIT trap stops SLURM.
on_signal() {
    if [[ -n $tests_pid ]]; then
        kill -TERM "$tests_pid" 2>/dev/null || true
        wait "$tests_pid" 2>/dev/null || true
    fi
    exit 130
}
# Any exit, also a failed set-up: stop SLURM; keep its files and the runs if it failed.
on_exit() {
    local code=$?
    stop_cluster
    if ((code == 0)); then
        rm -rf "$SCRATCH"
    else
        echo "cluster test FAILED (exit $code); SLURM's logs and the runs are kept in $SCRATCH" >&2
    fi
}
trap on_exit EXIT
trap on_signal INT TERM

start=$SECONDS
[[ $VENV_DIR == .venv ]] || layer_venv "$VENV_DIR"
make --no-print-directory VENV="$VENV_DIR" "$VENV_DIR/.installed-slurm"
slurm_install
slurm_configure "$SCRATCH/slurm" "$PARTITION"
slurm_start "$SCRATCH/slurm"
setup_s=$((SECONDS - start))

start=$SECONDS
status=0
# In the background, so that a signal to this script is handled at once (see on_signal).
DASCS_SLURM_DIR=$SCRATCH/slurm DASCS_SLURM_PARTITION=$PARTITION MPLBACKEND=Agg \
    timeout -k 30 "$RUN_TIMEOUT_S" "$PYTHON" -m pytest tests/cluster/slurm_checks.py -v -s \
    -p no:cacheprovider \
    --basetemp "$SCRATCH/pytest" &
tests_pid=$!
wait "$tests_pid" || status=$?
tests_pid=
run_s=$((SECONDS - start))

start=$SECONDS
stop_cluster
stop_s=$((SECONDS - start))
echo "cluster test wall time: set-up ${setup_s} s (plugin, packages, slurm.conf, daemons, node" \
     "idle), run ${run_s} s (the tests), stop ${stop_s} s; total $((setup_s + run_s + stop_s)) s"
exit "$status"
