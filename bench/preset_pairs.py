#!/usr/bin/env python3
"""Paired comparison of two sweeps of the same cases run two ways.

    bench/preset_pairs.py SOURCE_DIR FAST_DIR [--csv OUT.csv] [--markdown]

SOURCE_DIR and FAST_DIR are `rampart sweep --out` folders of studies that
differ only in how the DEM steps (cases/studies/presets_*_source.toml and
presets_*_fast.toml). Runs are grouped by what the sample is (biaxial:
shape and deposition friction; wall: condition and wall friction) and
paired by scene.seed. For every measure it prints, per group, each way's
mean with its 95 % interval over the seeds (Student t), the paired
difference fast - source with its interval, and whether each mean lies
inside the other's interval. Finished runs only; a group is shown with
the seeds both sweeps have finished.
"""
import argparse
import csv
import json
import math
import os
import statistics
import sys

# Two-sided 95 % Student t quantiles by degrees of freedom.
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447,
       7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228}

BIAXIAL = ["phi_peak_deg", "phi_crit_deg", "void_ratio_initial",
           "coordination_initial", "fabric_anisotropy_initial",
           "inertial_number_max", "setup_seconds", "test_seconds"]
WALL = ["K_peak", "K_critical", "K_at_0.5pct", "H0", "particles",
        "setup_seconds", "test_seconds"]


def runs(folder):
    """Finished runs of a sweep folder: (case dict, summary, run dir)."""
    root = os.path.join(folder, "runs")
    for h in sorted(os.listdir(root)):
        d = os.path.join(root, h)
        try:
            with open(os.path.join(d, "run.json")) as f:
                if json.load(f).get("status") != "done":
                    continue
            with open(os.path.join(d, "summary.json")) as f:
                s = json.load(f)
        except (OSError, ValueError):
            continue
        yield s["case"], s, d


def fabric_anisotropy(run_dir):
    """Major minus minor principal value of the contact-normal fabric at
    the start of shearing (row 0 of series.csv)."""
    try:
        with open(os.path.join(run_dir, "series.csv")) as f:
            row = next(csv.DictReader(f))
        # Header cells carry their unit ("fabric_major [-]").
        row = {k.split(" [")[0]: v for k, v in row.items()}
        return float(row["fabric_major"]) - float(row["fabric_minor"])
    except (OSError, StopIteration, KeyError, ValueError):
        return float("nan")


def measures(case, s, run_dir):
    test_stage = "shear" if s["scene"] == "biaxial" else "motion"
    setup = sum(x["seconds"] for x in s["stages"] if x["stage"] != test_stage)
    test = sum(x["seconds"] for x in s["stages"] if x["stage"] == test_stage)
    m = {k: s.get(k) for k in BIAXIAL + WALL if k in s}
    m["setup_seconds"] = setup
    m["test_seconds"] = test
    if s["scene"] == "biaxial":
        m["fabric_anisotropy_initial"] = fabric_anisotropy(run_dir)
        group = "%s, deposition friction %g" % (
            case["particles"]["shape"], case["dem"]["deposition_friction"])
    else:
        group = "condition %s, tan delta_w %g" % (
            case["wall"]["condition"], case["wall"]["friction"])
    return group, int(case["scene"]["seed"]), m


def interval(values):
    """Mean and 95 % half-width (nan with fewer than two values)."""
    vals = [v for v in values if v is not None and math.isfinite(v)]
    if not vals:
        return float("nan"), float("nan"), 0
    mean = statistics.fmean(vals)
    if len(vals) < 2:
        return mean, float("nan"), len(vals)
    half = T95.get(len(vals) - 1, 1.96) * statistics.stdev(vals) / \
        math.sqrt(len(vals))
    return mean, half, len(vals)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("source")
    ap.add_argument("fast")
    ap.add_argument("--csv")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    table = {}
    for way, folder in (("source", a.source), ("fast", a.fast)):
        for case, s, d in runs(folder):
            group, seed, m = measures(case, s, d)
            table.setdefault(group, {}).setdefault(seed, {})[way] = (m, s)
    rows = []
    for group in sorted(table):
        seeds = sorted(k for k, v in table[group].items()
                       if "source" in v and "fast" in v)
        if not seeds:
            continue
        scene = table[group][seeds[0]]["source"][1]["scene"]
        for name in (BIAXIAL if scene == "biaxial" else WALL):
            src = [table[group][k]["source"][0].get(name) for k in seeds]
            fst = [table[group][k]["fast"][0].get(name) for k in seeds]
            if any(v is None for v in src + fst):
                continue
            sm, sh, n = interval(src)
            fm, fh, _ = interval(fst)
            dm, dh, _ = interval([f - s for f, s in zip(fst, src)])
            rows.append({
                "group": group, "measure": name, "seeds": n,
                "source_mean": sm, "source_ci95": sh,
                "fast_mean": fm, "fast_ci95": fh,
                "paired_diff": dm, "paired_diff_ci95": dh,
                "fast_in_source_ci": abs(fm - sm) <= sh,
                "source_in_fast_ci": abs(fm - sm) <= fh,
                "diff_ci_holds_0": abs(dm) <= dh,
            })
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else [])
            w.writeheader()
            for r in rows:
                w.writerow({k: ("%.6g" % v if isinstance(v, float) else v)
                            for k, v in r.items()})
    fmt = "| %s | %s | %d | %.4g ± %.2g | %.4g ± %.2g | %+.3g ± %.2g | %s |"
    if a.markdown:
        print("| sample | measure | seeds | source | fast | fast − source "
              "(paired) | inside |")
        print("|---|---|---:|---:|---:|---:|---|")
    for r in rows:
        inside = "/".join(x for x, ok in (
            ("fast in source's", r["fast_in_source_ci"]),
            ("source in fast's", r["source_in_fast_ci"]),
            ("0 in paired", r["diff_ci_holds_0"])) if ok) or "none"
        line = fmt % (r["group"], r["measure"], r["seeds"], r["source_mean"],
                      r["source_ci95"], r["fast_mean"], r["fast_ci95"],
                      r["paired_diff"], r["paired_diff_ci95"], inside)
        print(line if a.markdown else line.strip("| ").replace(" | ", "  "))
    return 0


if __name__ == "__main__":
    sys.exit(main())
