"""docs/robot.md's robustness table, made from Python on a dask.distributed cluster.

Every steering law at its tuned gains (read from the ``--json`` of ``polar park --compare
--tune``) on the four manoeuvres under the five perturbations, ``--runs`` seeded runs
each, spread over a LocalCluster of ``--workers`` processes (or the scheduler at
``--scheduler``). The runs, seeds and statistics are those of ``polar park --compare
--robustness``: the table printed is the one it prints for the same gains and seeds.

    python polar-python/examples/robustness_dask.py --runs 100 --json robustness.json
"""

import argparse
import json
import pathlib
import sys

from dask.distributed import Client, LocalCluster

from polar_controller import park

WORKSPACE = pathlib.Path(__file__).resolve().parents[2]
COMMITTED = WORKSPACE / "docs" / "figures" / "robots" / "compare.json"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gains", type=pathlib.Path, default=COMMITTED, help="a --json of polar park --compare --tune")
    parser.add_argument("--runs", type=int, default=100, help="seeded runs per law, manoeuvre and perturbation")
    parser.add_argument("--laws", nargs="+", default=list(park.LAWS), choices=park.LAWS)
    parser.add_argument("--perturbations", nargs="+", default=list(park.PERTURBATIONS))
    parser.add_argument("--horizon", type=float, default=60.0)
    parser.add_argument("--workers", type=int, default=2, help="processes of the LocalCluster")
    parser.add_argument("--scheduler", help="address of a running scheduler, instead of a LocalCluster")
    parser.add_argument("--json", type=pathlib.Path, help="write the rows here, in the schema of --json")
    args = parser.parse_args(argv)
    if args.runs < 1:
        parser.error(f"--runs must be at least 1, got {args.runs}")

    gains = park.tuned_gains(args.gains)
    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        # one thread per worker: each run holds a core, as the Rust study's do
        cluster = LocalCluster(
            n_workers=args.workers,
            threads_per_worker=1,
            host="127.0.0.1",
            dashboard_address=None,
        )
        client = Client(cluster)
    try:
        cases = park.study(
            gains,
            runs=args.runs,
            laws=args.laws,
            perturbations=args.perturbations,
            horizon=args.horizon,
            executor=client,
        )
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(park.table(cases), end="")
    if args.json:
        args.json.write_text(json.dumps({"rows": park.rows(cases)}, indent=2, allow_nan=False))
        print(f"{args.json} written")
    return cases


if __name__ == "__main__":
    main(sys.argv[1:])
