#!/usr/bin/python3
"""Markdown tables of the quality distribution, for bench/run_distribution.sh.

  tabulate.py RUNS.tsv MEASURE_PY

RUNS.tsv, one run a line: mesh, boundary, run, kind (input|dmo|netgen), file, reports (the
repeats' reports, comma-separated), seconds, status ("-" where there is none). The runs of a
mesh are consecutive, its input first. Seconds: the best of the repeats.

Every file of a mesh is measured by MEASURE_PY run as a program (one call per mesh):
min, mean, p1 (its "p01", numpy's linearly interpolated percentile) and inverted tets.
Its JSON has no p5, so p5 is numpy's percentile of the qualities that measure.py's own
readers and quality functions give (imported); that they reproduce the JSON's min, mean and
p1 is checked. Against dmo's report (after; the input against before) the check compares
min, mean and the nearest-rank p1 and p5 (the report's definition) and the element count;
two differences are explained rather than flagged: dmo gives surface triangles folded against
their neighbours a negative quality (measure.py's is unsigned), and meshio reads some files
(Medit version 1, VTK "float") in single precision.
Quad meshes are left out of the check and shown with the report's figures: measure.py
measures a quad as the two triangles of a fan.
"""
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np

AGREE = 1e-9  # largest difference between measure.py and dmo's report that counts as agreeing


def measure_json(measure_py, files):
    """measure.py's JSON object per file (None where it failed), one call for all files."""
    r = subprocess.run([measure_py, *files, "--no-deviation", "--compact"], capture_output=True, text=True)
    if r.returncode == 0 and r.stdout.strip():
        d = json.loads(r.stdout.strip().splitlines()[-1])
        return d if isinstance(d, list) else [d]
    if len(files) == 1:
        sys.stderr.write("measure.py failed on %s: %s\n" % (files[0], r.stderr.strip()[-300:]))
        return [None]
    return [measure_json(measure_py, [f])[0] for f in files]


def element_qualities(M, path):
    """The per-element qualities measure.py computes (its readers, orientation rule and formulas)."""
    P, T, K, _ = M.read_mesh(path)
    if K is not None and len(K):
        V = M.tet_volume(P, K)
        if V.sum() < 0:  # measure.py takes the file's convention to be the opposite one
            K, V = K[:, [0, 2, 1, 3]], -V
        return M.tet_quality(P, K, V)
    return M.tri_quality(P, T)[0]


def nearest_rank(sorted_q, p):
    n = len(sorted_q)
    return float(sorted_q[min(max(math.ceil(p / 100.0 * n), 1), n) - 1])


def measured_stats(M, js, path):
    """min, p1, p5, mean, inverted, count from measure.py, the nearest-rank p1/p5, and a note if
    the imported qualities do not reproduce the JSON."""
    q = element_qualities(M, path)
    s = np.sort(q)
    jq = js["quality"]
    st = {"min": jq["min"], "p1": jq["p01"], "p5": float(np.percentile(q, 5)), "mean": jq["mean"],
          "inverted": js.get("n_inverted"), "count": js["n_elements"],
          "nr1": nearest_rank(s, 1), "nr5": nearest_rank(s, 5), "note": ""}
    if (len(q) != js["n_elements"] or abs(float(s[0]) - jq["min"]) > 1e-15 or abs(float(q.mean()) - jq["mean"]) > 1e-12
            or abs(float(np.percentile(q, 1)) - jq["p01"]) > 1e-15):
        st["note"] = "p5 source differs from measure.py's JSON"
    return st


def report_stats(side):
    p = side["percentiles"]
    return {"min": side["min"], "p1": p["p1"], "p5": p["p5"], "mean": side["mean"], "inverted": side["inverted"],
            "count": side["count"], "nr1": p["p1"], "nr5": p["p5"], "note": ""}


def agreement(st, side, single_precision, triangles):
    """'yes (largest difference)', an explained difference, or 'NO: ...' between measured
    stats and a report side."""
    if st["count"] != side["count"]:
        return "NO: %d elements measured, %d in the report" % (st["count"], side["count"])
    p = side["percentiles"]
    diffs = {"min": abs(st["min"] - side["min"]), "mean": abs(st["mean"] - side["mean"]),
             "p1": abs(st["nr1"] - p["p1"]), "p5": abs(st["nr5"] - p["p5"])}
    worst = max(diffs, key=diffs.get)
    if diffs[worst] <= AGREE:
        return "yes (%.0e)" % diffs[worst]
    folded = side["inverted"]
    if triangles and folded > 0 and side["min"] < 0 and diffs["mean"] <= 2.0 * folded / side["count"] + AGREE:
        # dmo gives a triangle folded against its neighbours a negative quality, measure.py |q|:
        # the means then differ by 2·sum|q| over the folded ones / count at most
        return "≈: the report's %d folded triangles are negative (min %.4f), measure.py's unsigned" % (
            folded, side["min"])
    if single_precision and diffs[worst] <= 1e-5:
        return "≈ (%s: %.0e; measure.py read the file's coordinates in single precision)" % (worst, diffs[worst])
    return "NO: %s differs by %.2e" % (worst, diffs[worst])


def fmt(v, digits=4):
    return "-" if v is None else ("%.*f" % (digits, v))


def read_runs(path):
    meshes = []
    with open(path, newline="") as f:
        for row in csv.reader(f, delimiter="\t"):
            r = dict(zip(["mesh", "boundary", "run", "kind", "file", "report", "seconds", "status"], row))
            if not meshes or meshes[-1][0] != r["mesh"]:
                meshes.append((r["mesh"], []))
            meshes[-1][1].append(r)
    return meshes


def table_for_mesh(M, measure_py, mesh, runs):
    """Prints the mesh's table; returns its rows (dicts with the stats) for the summary."""
    reports, best_seconds = {}, {}  # per output: its first report; the best timing.seconds of its repeats
    for r in runs:
        if r["report"] != "-":
            for i, path in enumerate(r["report"].split(",")):
                with open(path) as f:
                    rep = json.load(f)
                if i == 0:
                    reports[r["file"]] = rep
                best_seconds[r["file"]] = min(best_seconds.get(r["file"], math.inf), rep["timing"]["seconds"])
    first = next(iter(reports.values()), None)
    kinds = set(first["element_counts"]) if first else set()
    by_report = bool(kinds - {"tetrahedron", "triangle"})  # quads: measure.py would measure fan triangles
    files = [r["file"] for r in runs if r["file"] != "-"]
    js = dict(zip(files, measure_json(measure_py, files))) if files and not by_report else {}

    rows = []
    for r in runs:
        rep = reports.get(r["file"])
        st, check = None, ""
        if r["file"] == "-":
            check = r["status"]
        elif by_report:
            side = first["before"] if r["kind"] == "input" else (rep["after"] if rep else None)
            st = report_stats(side) if side else None
            check = "n/a (quads: report's figures)"
        elif js.get(r["file"]) is None:
            check = "measure.py failed"
        else:
            st = measured_stats(M, js[r["file"]], r["file"])
            single, tri = bool(js[r["file"]].get("single_precision")), js[r["file"]]["type"] == "triangle"
            if r["kind"] == "dmo":
                check = agreement(st, rep["after"], single, tri)
            elif r["kind"] == "input" and first:
                check = agreement(st, first["before"], single, tri) + " (before)"
                befores = {(x["before"]["min"], x["before"]["mean"], x["before"]["count"]) for x in reports.values()}
                if len(befores) > 1:
                    check += "; the reports' before differ"
            else:
                check = "-"
            if st["note"]:
                check += "; " + st["note"]
        if rep is not None:
            secs, sweeps = best_seconds[r["file"]], rep["iterations"]
        else:
            secs, sweeps = (float(r["seconds"]) if r["seconds"] != "-" else None), None
        if r["status"] not in ("ok", "-") and r["file"] != "-":
            check += "; " + r["status"]
        rows.append({"run": r, "st": st, "seconds": secs, "sweeps": sweeps, "check": check})

    count = next((x["st"]["count"] for x in rows if x["st"]), None)
    kind = "+".join(sorted(kinds)) if kinds else "tetrahedron"
    print("#### %s (%s elements: %s)" % (mesh, "?" if count is None else count, kind))
    print()
    print("| run | boundary | min | p1 | p5 | mean | inverted | sweeps | seconds | measure.py = dmo report |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---|")
    for x in rows:
        r, st = x["run"], x["st"]
        cells = [r["run"], r["boundary"]]
        cells += [fmt(st[k]) for k in ("min", "p1", "p5", "mean")] if st else ["-"] * 4
        cells += [str(st["inverted"]) if st and st["inverted"] is not None else "-",
                  "-" if x["sweeps"] is None else str(x["sweeps"]), fmt(x["seconds"], 3), x["check"]]
        print("| " + " | ".join(cells) + " |")
    print()
    return rows


def summary(all_rows):
    """One line per mesh and boundary mode, then the lists the comparison is about."""
    lines, lists = [], {k: [] for k in ("mean_in", "mean_ng", "p1_in", "p5_in", "min_p0", "p1_p0", "p5_p0", "check", "explained")}
    for mesh, rows in all_rows:
        inp = next((x["st"] for x in rows if x["run"]["kind"] == "input"), None)
        ng = next((x for x in rows if x["run"]["kind"] == "netgen"), None)
        ngst = ng["st"] if ng else None
        for x in rows:
            where = "%s, %s%s" % (mesh, x["run"]["run"], "" if x["run"]["boundary"] == "-" else " " + x["run"]["boundary"])
            if x["check"].startswith("NO") or "differ" in x["check"] or "failed" in x["check"]:
                lists["check"].append("%s: %s" % (where, x["check"]))
            elif x["check"].startswith("≈"):
                lists["explained"].append(where)
        for b in dict.fromkeys(x["run"]["boundary"] for x in rows if x["run"]["kind"] == "dmo"):
            p0 = next((x for x in rows if x["run"]["boundary"] == b and x["run"]["run"] == "dmo --polish 0"), None)
            de = next((x for x in rows if x["run"]["boundary"] == b and x["run"]["run"] == "dmo default"), None)
            if not (inp and p0 and de and p0["st"] and de["st"]):
                continue
            a, z = p0["st"], de["st"]
            tag = "%s (%s)" % (mesh, b)
            if z["mean"] < inp["mean"]:
                lists["mean_in"].append("%s: %.4f < %.4f" % (tag, z["mean"], inp["mean"]))
            if ngst and z["mean"] < ngst["mean"]:
                lists["mean_ng"].append("%s: %.4f < Netgen %.4f" % (tag, z["mean"], ngst["mean"]))
            for k, name in (("p1", "p1_in"), ("p5", "p5_in")):
                if z[k] < inp[k]:
                    lists[name].append("%s: %.4f < %.4f" % (tag, z[k], inp[k]))
            if z["min"] < a["min"]:
                lists["min_p0"].append("%s: %.6f < %.6f" % (tag, z["min"], a["min"]))
            if z["nr1"] < a["nr1"]:
                lists["p1_p0"].append("%s: %.6f < %.6f" % (tag, z["nr1"], a["nr1"]))
            if z["p5"] < a["p5"]:
                lists["p5_p0"].append("%s: %.4f < %.4f" % (tag, z["p5"], a["p5"]))
            lines.append("| %s | %s | %s | %s | %s | %s | %s → %s | %s → %s | %s / %s |" % (
                mesh, b, fmt(inp["mean"]), fmt(a["mean"]), fmt(z["mean"]), fmt(ngst["mean"]) if ngst else "-",
                fmt(inp["p1"]), fmt(z["p1"]), fmt(inp["p5"]), fmt(z["p5"]), fmt(p0["seconds"], 3), fmt(de["seconds"], 3)))
    print("#### Summary")
    print()
    print("| mesh | boundary | mean input | mean --polish 0 | mean default | mean Netgen | p1 input → default "
          "| p5 input → default | seconds --polish 0 / default |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    print("\n".join(lines))
    print()
    heads = {"mean_in": "default's mean below the input's", "mean_ng": "default's mean below Netgen's",
             "p1_in": "default's p1 below the input's", "p5_in": "default's p5 below the input's",
             "min_p0": "default's min below --polish 0's", "p1_p0": "default's p1 (nearest rank) below --polish 0's",
             "p5_p0": "default's p5 below --polish 0's (the polish's room above p1)",
             "check": "measure.py disagreeing with dmo's report", "explained": "explained differences (≈)"}
    for k, head in heads.items():
        print("* %s: %s" % (head, "; ".join(lists[k]) if lists[k] else "none"))


def main():
    runs_tsv, measure_py = sys.argv[1], sys.argv[2]
    sys.path.insert(0, os.path.dirname(os.path.abspath(measure_py)))
    import measure as M  # the peers' own convert.py imports it the same way

    all_rows = [(mesh, table_for_mesh(M, measure_py, mesh, runs)) for mesh, runs in read_runs(runs_tsv)]
    print("Figures: measure.py's (min, mean, p1 from its JSON; p5 from its per-element qualities), "
          "percentiles linearly interpolated; the check against dmo's report uses the report's nearest-rank "
          "p1/p5 and agrees within %g. Seconds: the best of the repeats; dmo: the report's timing.seconds "
          "(the optimisation, without reading and writing); Netgen: /usr/bin/time's wall time of netgen_opt "
          "(with its reading and writing of .node/.ele). Netgen keeps every boundary vertex fixed; the summary "
          "compares both dmo modes with that one Netgen run." % AGREE)
    print()
    summary(all_rows)


if __name__ == "__main__":
    main()
