#!/usr/bin/env python3
"""Writes the results table of scenarios/trondheim/README.md from `pelorus eval` summaries.

    scenarios/trondheim/make_table.py LABEL=OUT_DIR [LABEL=OUT_DIR ...] [--commit C] [--readme F]

Each OUT_DIR is a `pelorus eval scenarios/trondheim --out OUT_DIR` folder (its summary.json).
Rows with a grounding or a collision in any graph come first. With --readme the table replaces
the text between the README's `<!-- results -->` and `<!-- /results -->` markers; otherwise it
is printed.
"""
import json
import os
import subprocess
import sys


def load(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        return {r["scenario"].rsplit("/", 1)[-1].rsplit(".", 1)[0]: r for r in json.load(f)}


def fmt(v, digits=0):
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    return f"{v:.{digits}f}"


def main(argv):
    sets, commit, readme = [], None, None
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--commit":
            commit, i = argv[i + 1], i + 2
            continue
        if a == "--readme":
            readme, i = argv[i + 1], i + 2
            continue
        label, _, path = a.partition("=")
        if not path:
            sys.exit(f"usage: {__doc__}")
        sets.append((label, load(path)))
        i += 1
    if not sets:
        sys.exit(f"usage: {__doc__}")
    if commit is None:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True).stdout.strip() or "?"
    names = sorted(set().union(*[s.keys() for _, s in sets]))

    def bad(n):
        return any(s.get(n, {}).get("grounding") or s.get(n, {}).get("collision") or
                   s.get(n, {}).get("error") for _, s in sets)

    names.sort(key=lambda n: (not bad(n), n))
    head = "| scenario |"
    rule = "|---|"
    for label, _ in sets:
        head += f" {label}: grounding | collision | min d to land [m] | min d [m] | 1st manoeuvre |"
        rule += "---|---|---|---|---|"
    lines = [head, rule]
    totals = []
    for label, s in sets:
        runs = list(s.values())
        totals.append(
            f"{label}: {len(runs)} runs, {sum(bool(r.get('grounding')) for r in runs)} groundings, "
            f"{sum(bool(r.get('collision')) for r in runs)} collisions, "
            f"{sum(r.get('error') is not None for r in runs)} not analysed, min distance "
            f"{fmt(min((r['min_distance_m'] for r in runs if r.get('min_distance_m') is not None), default=None), 1)} m, "
            f"min distance to land "
            f"{fmt(min((r['min_distance_to_land_m'] for r in runs if r.get('min_distance_to_land_m') is not None), default=None), 1)} m")
    for n in names:
        row = f"| {n} |"
        for _, s in sets:
            r = s.get(n)
            if r is None:
                row += " – | – | – | – | – |"
                continue
            if r.get("error"):
                row += f" **not analysed** | | | | {r['error'][:60]} |"
                continue
            g = r.get("grounding")
            c = r.get("collision")
            side = r.get("first_manoeuvre_side") or "none"
            t = r.get("first_manoeuvre_time_s")
            row += (f" {'**yes**' if g else 'no'} | {'**yes**' if c else 'no'} |"
                    f" {fmt(r.get('min_distance_to_land_m'), 1)} | {fmt(r.get('min_distance_m'), 1)} |"
                    f" {side}{'' if t is None else f' at {t:.0f} s'} |")
        lines.append(row)
    text = (f"Commit `{commit}`. " + "; ".join(totals) + ".\n\n" + "\n".join(lines) + "\n")
    if readme:
        with open(readme) as f:
            doc = f.read()
        a, b = doc.index("<!-- results -->"), doc.index("<!-- /results -->")
        doc = doc[:a] + "<!-- results -->\n" + text + doc[b:]
        with open(readme, "w") as f:
            f.write(doc)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main(sys.argv[1:])
