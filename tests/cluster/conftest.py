"""The cluster tests need the SLURM that tests/cluster/run.sh starts (`make cluster-test`);
without it (DASCS_SLURM_DIR unset, as in `make test`) they are not collected at all."""
import os

collect_ignore_glob = [] if os.environ.get("DASCS_SLURM_DIR") else ["test_*.py"]
