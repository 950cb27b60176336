#!/usr/bin/env python3
"""The best-known reference of every query of a benchmark suite, and the gaps of a suite run to it.

A suite's own reference ("reference metric length" of kef bench: above 3 joints, the discrete geodesic relaxed from
the straight line under the suite's validity checker) is a local minimum; among obstacles a planner can find a
shorter path in another homotopy class. The best-known reference of a query is the shortest valid path over long,
diverse runs: every exact and valid run of the given databases (the planner's path and, where refined, the refined
path) and the suite's own reference.

  best_known_references.py make --db results/franka_table.db [--db ...] --suite franka_table \\
      --out benchmarks/references/franka_table.json --command "kef bench franka_table ..."
      writes {suite, command, queries: [{query, best_known_metric_length, found_by, discrete_geodesic_metric_length}]}
  best_known_references.py gaps --db results/franka_table.db --references benchmarks/references/franka_table.json
      prints, per configuration, the median and p90 over queries of (metric length / reference - 1) in percent, for
      the planner's path and the refined path, against the best-known and against the suite's own reference.

Databases: the SQLite files ompl_benchmark_statistics writes (Planner Arena's schema), as kef bench writes them.
Standard library only.
"""

import argparse
import json
import math
import sqlite3
import statistics
import sys


def fail(what, message):
    """One line naming the thing and what was expected, exit 2."""
    print(f"best_known_references.py: {what}: {message}", file=sys.stderr)
    sys.exit(2)


def columns(db, table):
    return {r[1] for r in db.execute(f"pragma table_info({table})")}


def read_runs(path):
    """Every run of database \\p path as a dict: configuration, query, valid, exact, metric, refined, reference."""
    try:
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        have = columns(db, "runs")
    except sqlite3.Error as e:
        fail(f"database '{path}'", f"cannot be read ({e}); expected a kef bench database")
    needed = {"plannerid", "query", "valid", "exact_solution", "metric_length", "reference_metric_length"}
    if not needed <= have:
        fail(f"database '{path}'", "has no column(s) " + ", ".join(sorted(needed - have)) +
             "; expected a kef bench database")
    if "goal_choice" in have:
        fail(f"database '{path}'", "is a pose-goal suite's (each goal choice plans to its own goal configuration); "
             "expected a suite with goal configurations")
    refined = "refined_metric_length" if "refined_metric_length" in have else "NULL"
    names = dict(db.execute("select id, name from plannerConfigs"))
    rows = db.execute(f"select plannerid, query, valid, exact_solution, metric_length, {refined}, "
                      "reference_metric_length from runs")
    runs = []
    for pid, query, valid, exact, metric, refined_value, reference in rows:
        name = names.get(pid, str(pid))
        runs.append({"configuration": name[len("geometric_"):] if name.startswith("geometric_") else name,
                     "query": int(query), "valid": bool(valid), "exact": bool(exact), "metric": number(metric),
                     "refined": number(refined_value), "reference": number(reference)})
    return runs


def number(x):
    """\\p x as a float, NaN when missing or not finite."""
    try:
        v = float(x)
    except (TypeError, ValueError):
        return math.nan
    return v if math.isfinite(v) else math.nan


def make(args):
    best = {}
    for path in args.db:
        for r in read_runs(path):
            q = r["query"]
            entry = best.setdefault(q, {"query": q, "best_known_metric_length": math.inf, "found_by": "",
                                        "discrete_geodesic_metric_length": math.nan})
            if not math.isnan(r["reference"]):
                entry["discrete_geodesic_metric_length"] = r["reference"]
                if r["reference"] < entry["best_known_metric_length"]:
                    entry["best_known_metric_length"], entry["found_by"] = r["reference"], "discrete geodesic"
            if not (r["valid"] and r["exact"]):
                continue
            for value, how in ((r["metric"], r["configuration"]), (r["refined"], r["configuration"] + " refined")):
                if not math.isnan(value) and value < entry["best_known_metric_length"]:
                    entry["best_known_metric_length"], entry["found_by"] = value, how
    if not best:
        fail("--db", "no runs; expected databases of kef bench " + args.suite)
    queries = [best[q] for q in sorted(best)]
    unsolved = [e["query"] for e in queries if math.isinf(e["best_known_metric_length"])]
    if unsolved:
        fail("--db", "no valid path of quer" + ("y " if len(unsolved) == 1 else "ies ") +
             ", ".join(map(str, unsolved)) + "; expected one per query")
    with open(args.out, "w") as f:
        json.dump({"suite": args.suite, "command": args.command, "queries": queries}, f, indent=1)
        f.write("\n")
    def below(e, fraction):
        discrete = e["discrete_geodesic_metric_length"]
        return math.isnan(discrete) or e["best_known_metric_length"] < (1.0 - fraction) * discrete

    print(f"{args.out}: {len(queries)} queries; the best known is more than 0.1% / 1% below the discrete geodesic on "
          f"{sum(below(e, 1e-3) for e in queries)} / {sum(below(e, 1e-2) for e in queries)} (its straight line "
          f"invalid: {sum(math.isnan(e['discrete_geodesic_metric_length']) for e in queries)})")


def percentile(values, p):
    s = sorted(values)
    if not s:
        return math.nan
    k = (len(s) - 1) * p
    lo, hi = math.floor(k), math.ceil(k)
    if lo == hi or math.isinf(s[hi]):
        return s[hi]  # an unsolved query (infinite gap) is not interpolated
    return s[lo] + (s[hi] - s[lo]) * (k - lo)


def gaps(args):
    try:
        with open(args.references) as f:
            refs = json.load(f)
        best = {int(e["query"]): float(e["best_known_metric_length"]) for e in refs["queries"]}
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(f"--references '{args.references}'", f"cannot be read ({e}); expected a file written by make")
    per = {}
    for r in read_runs(args.db):
        if r["query"] not in best:
            fail(f"--db '{args.db}'", f"query {r['query']} has no best-known reference in {args.references}")
        for kind, value in (("planned", r["metric"]), ("refined", r["refined"])):
            ok = r["valid"] and r["exact"] and not math.isnan(value)
            key = (r["configuration"], kind)
            per.setdefault(key, {}).setdefault(r["query"], []).append(
                (value if ok else math.inf, r["reference"]))
    print(f"{'configuration':34s} {'path':8s} {'queries':>7s} {'best-known gap %: median':>25s} {'p90':>7s}"
          f" {'discrete-geodesic gap %: median':>32s} {'p90':>7s}")
    for (name, kind), queries in sorted(per.items()):
        if all(math.isinf(v) for runs in queries.values() for v, _ in runs) and kind == "refined":
            continue
        to_best, to_discrete = [], []
        for q, runs in queries.items():
            value = statistics.median(v for v, _ in runs)
            to_best.append(100.0 * (value / best[q] - 1.0))
            reference = runs[0][1]
            to_discrete.append(100.0 * (value / reference - 1.0) if not math.isnan(reference) else math.nan)
        finite_discrete = [g for g in to_discrete if not math.isnan(g)]
        print(f"{name:34s} {kind:8s} {len(queries):7d} {percentile(to_best, 0.5):25.2f} "
              f"{percentile(to_best, 0.9):7.2f} {percentile(finite_discrete, 0.5):32.2f} "
              f"{percentile(finite_discrete, 0.9):7.2f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command_name", required=True)
    m = sub.add_parser("make", help="write the best-known references of a suite from long runs")
    m.add_argument("--db", action="append", required=True, help="kef bench database (repeatable)")
    m.add_argument("--suite", required=True, help="the suite's name")
    m.add_argument("--out", required=True, help="the references file (JSON)")
    m.add_argument("--command", default="", help="the kef bench command(s) that made the databases, stored")
    g = sub.add_parser("gaps", help="gaps of a suite run to the best-known and the suite's own reference")
    g.add_argument("--db", required=True, help="kef bench database")
    g.add_argument("--references", required=True, help="references file written by make")
    args = parser.parse_args()
    make(args) if args.command_name == "make" else gaps(args)


if __name__ == "__main__":
    main()
