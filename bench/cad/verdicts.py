#!/usr/bin/python3
"""What each mesh's default run meets, from check_cad.py's JSON lines (bench/run_cad.sh).

usage: verdicts.py CHECKS.jsonl

Per mesh, for the run labelled 'default': planar faces, curves (seams counted apart) and model
points exact; on multi-material meshes the interface vertices moved, the interface's two-sided
Hausdorff distance within the boundary's bound, and the minimum quality above that of the run
labelled 'interface frozen'; the boundary's Hausdorff distance within its bound.
"""
import json
import sys


def yes(ok, why=""):
    return "yes" if ok else ("NO" + (" (%s)" % why if why else ""))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    runs = {}
    with open(sys.argv[1]) as f:
        for line in f:
            r = json.loads(line)
            runs.setdefault(r["mesh"], {})[r["run"]] = r
    print("| mesh (default run) | planes exact | curves exact | points identical | interface moves "
          "| interface within bound | min above frozen | boundary within bound |")
    print("|---|---|---|---|---|---|---|---|")
    for mesh, by_run in runs.items():
        r = by_run.get("default")
        if r is None:
            print("| %s | no default run |||||||" % mesh)
            continue
        pl, cu, pt, it, bd = r["planes"], r["curves"], r["points"], r["interface"], r["boundary"]
        seam_off = sum(c["off"] for c in cu["per_curve"] if c["seam"])
        cells = [mesh, yes(pl["off"] == 0, "%d vertices, up to %.1e" % (pl["off"], pl["max_distance"])),
                 yes(cu["off"] == 0, "%d vertices, %d on seams, up to %.1e" % (cu["off"], seam_off, cu["max_distance"])),
                 yes(pt["moved"] == 0, "%d of %d" % (pt["moved"], pt["points"]))]
        if it is None:
            cells += ["-", "-", "-"]
        else:
            frozen = by_run.get("interface frozen")
            cells += [yes(it["moved"] > 0, "0 of %d" % it["vertices"]),
                      yes(it["hausdorff"] <= bd["bound"], "%.1e > %g" % (it["hausdorff"], bd["bound"])),
                      "-" if frozen is None else
                      yes(r["quality"]["min_after"] > frozen["quality"]["min_after"],
                          "%.3f vs %.3f" % (r["quality"]["min_after"], frozen["quality"]["min_after"]))]
        cells.append(yes(bd["within"], "%.1e > %g" % (bd["hausdorff"], bd["bound"])))
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
