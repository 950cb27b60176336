#!/usr/bin/env python3
"""Figures and a summary of `kef bench SUITE` databases (the SQLite files ompl_benchmark_statistics writes, Planner
Arena's schema), with Debian's /usr/bin/python3 and python3-matplotlib:

- SUITE_progress.png per database: the median best metric length over time of every planner configuration
  (planner, objective, heuristic), with the interquartile band; divided by the run's reference geodesic length
  (2-D suites) or by the straight line's metric length (7-D suites), so that queries of different scale pool.
- energy_vs_length.png over all databases: per suite, the median metric and Euclidean (joint) lengths of the
  energy-optimal and the length-optimal paths as planned and, when the runs were refined, of both after the same
  refinement, each divided by the straight line's.
- a summary table on stdout: per suite and configuration, medians of metric length, joint length, first-solution
  time, refined lengths and the work in joules of the planned and refined paths (where logged), and the median
  over queries of the energy-optimal / length-optimal metric length ratio: as planned, the refined energy-optimal
  path against the length-optimal one as planned (the energy pipeline against plain length-optimal planning), and
  both refined (what the objective adds when both paths are refined); beside each ratio, where the runs log
  trajectory figures (kef bench: every valid path timed at constant kinetic energy over a duration common to the
  query, docs/benchmarks.md), the median mechanical work in joules (with gravity and without) and RMS torque of the
  two configurations and the median over queries of their ratio.
- on a suite with pose goals (franka_pick, whose configuration names end in the goal choice: _first, _nearest,
  _energy), a table per configuration of its goal choice, the runs that reached the pose (a valid path whose final
  pose is within the tolerances), the median goal-choice time, final position error, metric length and work in
  joules (refined where refined); the energy vs length comparison then pairs configurations of the same goal choice.

usage: plot_benchmarks.py --db results/SUITE.db [--db ...] [--out-dir results] [--planner BITstar]
"""

import argparse
import os
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


# The trajectory figures of a run (kef bench) that the summary compares, with their units, and their columns: the
# planner's path's and, with the prefix "refined_", the refined path's.
TRAJECTORY_FIGURES = (("work_J", "work", "J"), ("work_no_gravity_J", "work without gravity", "J"),
                      ("torque_rms", "RMS torque", "N m"), ("torque_rms_no_gravity", "RMS torque without gravity",
                                                            "N m"))
TRAJECTORY_KEYS = tuple(p + k for p in ("", "refined_") for k, _, _ in TRAJECTORY_FIGURES)

# The goal choices of kef bench's pose-goal suites, in the order of their "goal choice" column, and the columns of
# their runs.
GOAL_CHOICES = ("first", "nearest", "energy")
POSE_GOAL_KEYS = ("goal_choice", "goal_choice_time", "goal_candidates", "goal_pose_position_error",
                  "goal_pose_orientation_error", "pose_reached")


def goal_choice_of(cname):
    """The goal choice that ends configuration name \p cname (planner_objective_heuristic_choice), else None."""
    parts = cname.split("_")
    return parts[3] if len(parts) == 4 and parts[3] in GOAL_CHOICES else None


def columns(cur, table):
    cur.execute(f"PRAGMA table_info({table})")
    return {row[1] for row in cur.fetchall()}


def finite(x):
    return np.inf if x is None else float(x)


def load(db):
    """Experiment name, time limit, and per configuration: its runs (dicts) and progress rows per run."""
    con = sqlite3.connect(db)
    cur = con.cursor()
    for table in ("experiments", "plannerConfigs", "runs", "progress"):
        cur.execute("SELECT name FROM sqlite_master WHERE type='table' AND name=?", (table,))
        if cur.fetchone() is None:
            sys.exit(f"plot_benchmarks.py: {db}: no table '{table}'; expected a database of ompl_benchmark_statistics")
    # One experiment per query (SUITE/query_K, kef bench): the figures are the suite's, over all of them.
    cur.execute("SELECT name, timelimit FROM experiments ORDER BY id DESC LIMIT 1")
    name, timelimit = cur.fetchone()
    name = name.split("/")[0]
    runcols = columns(cur, "runs")
    wanted = [c for c in ("id", "plannerid", "metric_length", "joint_length", "first_solution_time", "valid",
                          "query", "straight_metric_length", "straight_joint_length", "reference_metric_length",
                          "time", "refined_metric_length", "refined_joint_length", "exact_solution",
                          "trajectory_duration") + TRAJECTORY_KEYS + POSE_GOAL_KEYS if c in runcols]
    cur.execute("SELECT id, name FROM plannerConfigs")
    planners = {pid: pname.replace("geometric_", "") for pid, pname in cur.fetchall()}
    configs = {}
    cur.execute(f"SELECT {','.join(wanted)} FROM runs")
    for row in cur.fetchall():
        run = dict(zip(wanted, row))
        if "exact_solution" in run and run["exact_solution"] != 1:
            # An approximate solution (a path towards the goal) is no solution of the query.
            for key in ("metric_length", "joint_length", "refined_metric_length", "refined_joint_length",
                        "first_solution_time") + TRAJECTORY_KEYS:
                run[key] = None
        configs.setdefault(planners[run["plannerid"]], {"runs": [], "progress": []})["runs"].append(run)
    progcols = columns(cur, "progress")
    for cfg in configs.values():
        for run in cfg["runs"]:
            rows = []
            if "best_metric_length" in progcols:
                cur.execute("SELECT time, best_metric_length FROM progress WHERE runid=? ORDER BY time", (run["id"],))
                rows = [(float(t), finite(v)) for t, v in cur.fetchall()]
            cfg["progress"].append(rows)
    con.close()
    return name, float(timelimit), configs


def scale_of(run):
    ref = run.get("reference_metric_length")
    if ref:
        return float(ref), "reference geodesic"
    return float(run.get("straight_metric_length") or 1.0), "straight line"


def plot_progress(name, timelimit, configs, out):
    times = np.linspace(0.0, timelimit, 200)
    fig, ax = plt.subplots(figsize=(8, 5), constrained_layout=True)
    label_scale = "straight line"
    for cname in sorted(configs):
        cfg = configs[cname]
        curves = []
        for run, rows in zip(cfg["runs"], cfg["progress"]):
            scale, label_scale = scale_of(run)
            best = np.full(times.shape, np.inf)
            for t, v in rows:
                best[times >= t] = np.minimum(best[times >= t], v)
            curves.append(best / scale)
        if not curves:
            continue
        curves = np.array(curves)
        with np.errstate(invalid="ignore"):
            q1, med, q3 = (np.percentile(curves, p, axis=0) for p in (25, 50, 75))
        line, = ax.plot(times, np.where(np.isfinite(med), med, np.nan), label=cname, linewidth=1.4)
        ok = np.isfinite(q1) & np.isfinite(q3)
        ax.fill_between(times, np.where(ok, q1, np.nan), np.where(ok, q3, np.nan), color=line.get_color(),
                        alpha=0.15, linewidth=0)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"best metric length / {label_scale}")
    ax.set_title(f"{name}: median best metric length over time (band: quartiles over runs)")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print(f"wrote {out}")


def median(values):
    v = [x for x in values if x is not None and not np.isnan(x)]
    return float(np.median(v)) if v else float("nan")


def has(runs, key):
    """Whether any run has the optional column \p key (the refined lengths exist only for refined runs)."""
    return any(r.get(key) is not None for r in runs)


def opt(runs, key):
    """The median of an optional column ('-' when no run has it), 10 characters wide. A run without a length has no
    solution and counts as infinitely long; a run without a trajectory figure was not timed and is left out."""
    if not has(runs, key):
        return f"{'-':>10s}"
    if key in TRAJECTORY_KEYS:
        return f"{median([float(r[key]) for r in runs if r.get(key) is not None]):10.5g}"
    return f"{median([finite(r.get(key)) for r in runs]):10.5g}"


def pick(configs, planner, objective, choice=None):
    """The configuration of \p planner for \p objective (and goal choice \p choice on a pose-goal suite): energy with
    the field heuristic when there is one."""
    order = ["field", "admissible"] if objective == "energy" else ["admissible"]
    for h in order:
        cname = f"{planner}_{objective}_{h}" + (f"_{choice}" if choice else "")
        if cname in configs:
            return cname
    return None


def pick_pair(configs, planner):
    """The energy and length configurations of \p planner compared; on a pose-goal suite, of the same goal choice
    (energy, else nearest, else first)."""
    choices = [c for c in reversed(GOAL_CHOICES) if any(goal_choice_of(n) == c for n in configs)] or [None]
    for choice in choices:
        e, l = pick(configs, planner, "energy", choice), pick(configs, planner, "length", choice)
        if e and l:
            return e, l
    return pick(configs, planner, "energy", choices[0]), pick(configs, planner, "length", choices[0])


def pose_goal_summary(configs, width):
    """On a pose-goal suite: per configuration, its goal choice, the runs that reached the pose, and medians of the
    goal-choice time, final position error, metric length and work (refined where the runs were refined)."""
    names = [c for c in sorted(configs) if has(configs[c]["runs"], "pose_reached")]
    if not names:
        return
    print(f"\npose goals: {'configuration':{width - 12}s} {'goal':>8s} {'reached':>9s} {'choice_s':>9s} "
          f"{'pos_err_m':>10s} {'metric':>10s} {'work_J':>10s}")
    for cname in names:
        runs = configs[cname]["runs"]
        refined = has(runs, "refined_metric_length")
        metric = "refined_metric_length" if refined else "metric_length"
        work = "refined_work_J" if refined else "work_J"
        reached = sum(1 for r in runs if r.get("pose_reached") == 1)
        print(f"{cname:{width}s} {goal_choice_of(cname) or '-':>8s} {f'{reached}/{len(runs)}':>9s} "
              f"{median([finite(r.get('goal_choice_time')) for r in runs]):9.3g} "
              f"{median([finite(r.get('goal_pose_position_error')) for r in runs]):10.3g} "
              f"{median([finite(r.get(metric)) for r in runs]):10.5g} "
              f"{median([finite(r.get(work)) for r in runs]):10.5g}")


def per_query(cfg, key):
    by = {}
    for run in cfg["runs"]:
        by.setdefault(run.get("query", 0), []).append(finite(run.get(key)))
    return {q: float(np.median(v)) for q, v in by.items()}


def summary(name, configs, planner):
    print(f"\n{name}")
    width = max([34] + [len(c) for c in configs])
    print(f"{'configuration':{width}s} {'runs':>5s} {'valid':>6s} {'metric':>10s} {'joint':>10s} {'first_s':>9s} "
          f"{'refined':>10s} {'ref_joint':>10s} {'work_J':>10s} {'ref_work_J':>10s}")
    for cname in sorted(configs):
        runs = configs[cname]["runs"]
        print(f"{cname:{width}s} {len(runs):5d} {sum(1 for r in runs if r.get('valid') == 1):6d} "
              f"{median([finite(r.get('metric_length')) for r in runs]):10.5g} "
              f"{median([finite(r.get('joint_length')) for r in runs]):10.5g} "
              f"{median([finite(r.get('first_solution_time')) for r in runs]):9.4g} "
              f"{opt(runs, 'refined_metric_length')} {opt(runs, 'refined_joint_length')} {opt(runs, 'work_J')} "
              f"{opt(runs, 'refined_work_J')}")
    pose_goal_summary(configs, width)
    e, l = pick_pair(configs, planner)
    if e and l and has(configs[e]["runs"], "trajectory_duration"):
        durations = per_query(configs[e], "trajectory_duration")
        print(f"trajectory figures: each path timed at constant kinetic energy over its query's common duration "
              f"(median {np.median(list(durations.values())):.4g} s over {len(durations)} queries)")
    if e and l:
        pairs = [("", "metric_length", "metric_length")]
        if has(configs[e]["runs"], "refined_metric_length"):
            pairs.append(("refined ", "refined_metric_length", "metric_length"))
            if has(configs[l]["runs"], "refined_metric_length"):
                pairs.append(("both refined: ", "refined_metric_length", "refined_metric_length"))
        for what, ekey, lkey in pairs:
            ratios = query_ratios(configs[e], configs[l], ekey, lkey)
            if ratios:
                against = f"refined {l}" if what.startswith("both") else l
                print(f"{what}{e} / {against}: metric length ratio, median over {len(ratios)} queries "
                      f"{np.median(ratios):.4f} ({100 * (1 - np.median(ratios)):.1f}% lower)")
            trajectory_summary(configs[e]["runs"], configs[l]["runs"], ekey.replace("metric_length", ""),
                               lkey.replace("metric_length", ""))
    return e, l


def query_ratios(ecfg, lcfg, ekey, lkey):
    """The ratios of the per-query medians of \p ekey (energy configuration) and \p lkey (length configuration)."""
    em, lm = per_query(ecfg, ekey), per_query(lcfg, lkey)
    return [em[q] / lm[q] for q in em if q in lm and np.isfinite(em[q]) and np.isfinite(lm[q]) and lm[q] != 0]


def same_without_gravity(runs, prefix, key):
    """Whether \p key is a figure without gravity that equals its figure with gravity in every run (a robot moving
    in a horizontal plane, such as planar2): then it is not printed twice."""
    if "no_gravity" not in key:
        return False
    other = prefix + key.replace("_no_gravity", "")
    return all(r.get(prefix + key) == r.get(other) for r in runs)


def trajectory_summary(eruns, lruns, eprefix, lprefix):
    """Below a metric length ratio: the trajectory figures of the same two paths (\p eprefix, \p lprefix: "" for the
    planned path, "refined_" for the refined one), where the runs log them: each configuration's median and the
    median over queries of the energy / length ratio."""
    for key, label, unit in TRAJECTORY_FIGURES:
        ekey, lkey = eprefix + key, lprefix + key
        if not has(eruns, ekey) or not has(lruns, lkey) or (same_without_gravity(eruns, eprefix, key) and
                                                            same_without_gravity(lruns, lprefix, key)):
            continue
        ratios = query_ratios({"runs": eruns}, {"runs": lruns}, ekey, lkey)
        ratio = f"{np.median(ratios):.4f}" if ratios else "-"
        timed = lambda runs, k: median([float(r[k]) for r in runs if r.get(k) is not None])  # noqa: E731
        print(f"    {label}: {timed(eruns, ekey):.4g} {unit} against {timed(lruns, lkey):.4g} {unit}, ratio median "
              f"over {len(ratios)} queries {ratio}")


def plot_energy_vs_length(entries, out):
    if not entries:
        return
    fig, axes = plt.subplots(1, 2, figsize=(4 + 1.6 * len(entries), 4.5), constrained_layout=True)
    x = np.arange(len(entries))
    series = [("energy-optimal", "tab:green", False), ("length-optimal", "tab:blue", False)]
    if any(has(configs[c]["runs"], "refined_metric_length") for _, e, l, configs in entries for c in (e, l)):
        series += [("energy-optimal, refined", "yellowgreen", True), ("length-optimal, refined", "lightskyblue", True)]
    width = 0.8 / len(series)
    for ax, key, skey, title in ((axes[0], "metric_length", "straight_metric_length", "metric length"),
                                 (axes[1], "joint_length", "straight_joint_length", "Euclidean joint length")):
        tallest = 1.0
        for k, (label, color, after) in enumerate(series):
            vals = []
            for _, e, l, configs in entries:
                runs = configs[e if label.startswith("energy") else l]["runs"]
                use = "refined_" + key if after else key
                # A suite whose runs were not refined has no refined bar (NaN draws nothing).
                vals.append(median([finite(r.get(use)) / finite(r.get(skey) or 1.0) for r in runs])
                            if has(runs, use) else float("nan"))
            ax.bar(x + (k - (len(series) - 1) / 2) * width, vals, width=width, label=label, color=color)
            tallest = max([tallest] + [v for v in vals if np.isfinite(v)])
        ax.set_ylim(0.0, 1.4 * tallest)  # room for the legend above the bars
        ax.axhline(1.0, color="grey", linewidth=0.8, linestyle="--")
        ax.set_xticks(x)
        ax.set_xticklabels([n for n, _, _, _ in entries], rotation=20, fontsize=8)
        ax.set_ylabel(f"median {title} / straight line's")
        ax.set_title(title)
        ax.legend(fontsize=7, ncol=2, loc="upper left")
    fig.suptitle("energy-optimal vs length-optimal paths")
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print(f"wrote {out}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--db", action="append", required=True, help="database written by kef bench (repeatable)")
    parser.add_argument("--out-dir", default="results", help="folder of the PNG files")
    parser.add_argument("--planner", default="BITstar", help="planner of the energy vs length comparison")
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    entries = []
    for db in args.db:
        if not os.path.exists(db):
            sys.exit(f"plot_benchmarks.py: {db}: no such file")
        name, timelimit, configs = load(db)
        plot_progress(name, timelimit, configs, os.path.join(args.out_dir, f"{name}_progress.png"))
        e, l = summary(name, configs, args.planner)
        if e and l:
            entries.append((name, e, l, configs))
    plot_energy_vs_length(entries, os.path.join(args.out_dir, "energy_vs_length.png"))


if __name__ == "__main__":
    main()
