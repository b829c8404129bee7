#!/usr/bin/env python3
"""The summary plot of a terraplan bench: time, planner memory and path cost per planner.

Usage: python3 plot_summary.py BENCHMARK_DB OUT_PNG

Reads the SQLite database ompl_benchmark_statistics made from the bench's logs (runs joined
with their planner configuration and experiment, i.e. query) and draws three bar charts side
by side, one bar per planner and query: the median time [s] (log scale), the median planner
memory [bytes] (log scale; the planner's own working memory, else OMPL's process memory) and
the median path cost of the solved runs. Needs matplotlib (Debian: python3-matplotlib, so run
it with /usr/bin/python3 where another python3 comes first on PATH).

`terraplan bench` and `terraplan merge` run it on the results folder's benchmark.db to make
summary.png; it is installed with terraplan as share/terraplan/plot_summary.py.
"""
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")  # no display: write the file only
import matplotlib.pyplot as plt

# (column of the selected rows, title, log scale) of the three charts.
CHARTS = ((2, "time [s]", True), (3, "planner memory [bytes]", True), (4, "path cost (solved runs)", False))


def read_runs(db):
    """(query, planner, time, memory, cost) of every run; cost None without a path cost column."""
    con = sqlite3.connect(db)
    cols = [r[1] for r in con.execute("PRAGMA table_info(runs)")]
    cost = "path_cost" if "path_cost" in cols else None
    mem = "planner_memory_bytes" if "planner_memory_bytes" in cols else "memory"
    return con.execute("SELECT experiments.name, plannerConfigs.name, runs.time, runs.%s, %s FROM runs "
                       "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                       "JOIN experiments ON runs.experimentid = experiments.id"
                       % (mem, "runs." + cost if cost else "NULL")).fetchall()


def planner_name(row):
    return row[1].replace("geometric_", "")


def median(rows, query, planner, idx):
    """The median (upper one of an even count) of column idx over the runs of planner on query; 0 if none."""
    v = [r[idx] for r in rows if r[0] == query and planner_name(r) == planner and r[idx] is not None]
    v.sort()
    return v[len(v) // 2] if v else 0


def draw(ax, rows, planners, queries, idx, title, log):
    """One chart: a group of bars per planner, one bar per query."""
    width = 0.8 / max(1, len(queries))
    for qi, q in enumerate(queries):
        vals = [median(rows, q, p, idx) for p in planners]
        ax.bar([i + qi * width for i in range(len(planners))], vals, width, label=q)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(planners))])
    ax.set_xticklabels(planners, rotation=45, ha="right")
    ax.set_title(title + " (median)")
    if log:
        ax.set_yscale("log")


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: plot_summary.py BENCHMARK_DB OUT_PNG")
    db, out = argv[1], argv[2]
    rows = read_runs(db)
    planners = sorted({planner_name(r) for r in rows})
    queries = sorted({r[0] for r in rows})
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    for ax, (idx, title, log) in zip(axes, CHARTS):
        draw(ax, rows, planners, queries, idx, title, log)
    axes[2].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv)
