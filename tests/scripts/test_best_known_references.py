#!/usr/bin/env python3
"""Checks scripts/best_known_references.py on a hand-made kef bench database: the best-known reference of each query
is the shortest valid path of any run (planned or refined) or the suite's own reference, invalid and approximate runs
never count, and the gaps are measured to it; bad input is refused with one line and exit status 2.

usage: test_best_known_references.py SCRIPT WORKDIR"""

import json
import os
import sqlite3
import subprocess
import sys


def make_db(path):
    if os.path.exists(path):
        os.remove(path)
    db = sqlite3.connect(path)
    db.execute("create table plannerConfigs (id integer primary key, name text)")
    db.execute("create table runs (id integer primary key, plannerid integer, query integer, valid integer, "
               "exact_solution integer, metric_length real, refined_metric_length real, "
               "reference_metric_length real)")
    db.executemany("insert into plannerConfigs values (?, ?)",
                   [(1, "geometric_BITstar_energy_field"), (2, "geometric_KEF_energy_field")])
    rows = [
        # query 0: the refined BIT* path (2.0) beats the discrete geodesic (2.5); KEF's shorter path is invalid.
        (1, 0, 1, 1, 3.0, 2.0, 2.5), (2, 0, 0, 1, 1.0, None, 2.5),
        # query 1: nothing beats the discrete geodesic (4.0); an approximate path of 3.0 does not count.
        (1, 1, 1, 1, 5.0, 4.4, 4.0), (2, 1, 1, 0, 3.0, None, 4.0),
    ]
    db.executemany("insert into runs (plannerid, query, valid, exact_solution, metric_length, "
                   "refined_metric_length, reference_metric_length) values (?, ?, ?, ?, ?, ?, ?)", rows)
    db.commit()


def run(script, *args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


def main():
    script, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    db, refs = os.path.join(work, "bk.db"), os.path.join(work, "bk.json")
    make_db(db)
    r = run(script, "make", "--db", db, "--suite", "test_suite", "--out", refs, "--command", "kef bench test")
    assert r.returncode == 0, r.stderr
    with open(refs) as f:
        data = json.load(f)
    assert data["suite"] == "test_suite" and data["command"] == "kef bench test", data
    q = {e["query"]: e for e in data["queries"]}
    assert q[0]["best_known_metric_length"] == 2.0 and q[0]["found_by"] == "BITstar_energy_field refined", q[0]
    assert q[0]["discrete_geodesic_metric_length"] == 2.5, q[0]
    assert q[1]["best_known_metric_length"] == 4.0 and q[1]["found_by"] == "discrete geodesic", q[1]

    r = run(script, "gaps", "--db", db, "--references", refs)
    assert r.returncode == 0, r.stderr
    lines = {tuple(line.split()[:2]): line.split() for line in r.stdout.splitlines()[1:]}
    # BIT* refined: query 0 at 2.0 / 2.0, query 1 at 4.4 / 4.0: gaps 0 % and 10 %, median 5 %.
    refined = lines[("BITstar_energy_field", "refined")]
    assert abs(float(refined[3]) - 5.0) < 1e-9, r.stdout
    # ... against the discrete geodesic: 2.0 / 2.5 - 1 = -20 % and 10 %, median -5 %.
    assert abs(float(refined[5]) + 5.0) < 1e-9, r.stdout
    # KEF has no valid exact path: its gaps are infinite, not those of its invalid path.
    assert lines[("KEF_energy_field", "planned")][3] == "inf", r.stdout

    bad = run(script, "gaps", "--db", os.path.join(work, "missing.db"), "--references", refs)
    assert bad.returncode == 2 and "missing.db" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1, bad
    with open(os.path.join(work, "bad.json"), "w") as f:
        f.write("{\"queries\": 3}")
    bad = run(script, "gaps", "--db", db, "--references", os.path.join(work, "bad.json"))
    assert bad.returncode == 2 and "--references" in bad.stderr, bad
    print("best_known_references.py: ok")


if __name__ == "__main__":
    main()
