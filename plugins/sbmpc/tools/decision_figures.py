#!/usr/bin/env python3
"""Per-behaviour decision figures from `pelorus eval` output (the table in ../README.md).

    plugins/sbmpc/tools/decision_figures.py OUT_DIR [OUT_DIR ...] [--label NAME ...]

Reads OUT_DIR/runs/*.json (one per run) and prints one Markdown row per OUT_DIR:

* give-way first action: runs with a head-on or crossing-give-way obstacle; share whose
  first manoeuvre is a starboard course change (eval `first_manoeuvre_side` starboard,
  i.e. offset >= +15 deg) / port / speed only / none;
* stand-on kept: obstacles eval classifies crossing-stand-on or overtaken; kept = the Rule 17
  score loses less than 0.1 to early changes and port turns (s17 > s_safety - 0.1, i.e.
  less than ~3 deg of course or ~5 % of speed changed while the vessel was beyond
  r_stand_on = 1100 m; the own ship settling on its own speed after the start costs ~0.06);
* overtaking: obstacles classified overtaking; passed = the own ship was abeam or ahead of
  the overtaken vessel at the CPA (|alpha_cpa| < 135 deg); time lost = median `time_lost_s`
  of those runs;
* switches: `decisions_switched` per run, median and 95th percentile; side reversals in
  single-vessel runs;
* min distance / d_safe (minimum over runs, runs below 1 and below 0.5), hull contacts.
"""
import glob
import json
import os
import statistics
import sys


def pct(values, q):
    if not values:
        return float("nan")
    v = sorted(values)
    k = (len(v) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def figures(out_dir):
    runs = []
    for f in sorted(glob.glob(os.path.join(out_dir, "runs", "*.json"))):
        with open(f) as fh:
            d = json.load(fh)
        if d.get("error") is None and d.get("obstacles") is not None:
            runs.append(d)
    gw = {"starboard": 0, "port": 0, "speed": 0, "none": 0}
    so_total = so_kept = 0
    ot_total = ot_passed = 0
    ot_lost = []
    switches, ratios = [], []
    single_rev = contacts = 0
    for d in runs:
        sits = [o["situation"] for o in d["obstacles"] if o["situation"] not in (None, "none")]
        if any(s in ("head_on", "crossing_give_way") for s in sits):
            gw[d["first_manoeuvre_side"] or "none"] += 1
        for o in d["obstacles"]:
            if o["situation"] in ("crossing_stand_on", "overtaken") and o["s17"] is not None:
                so_total += 1
                so_kept += o["s17"] > o["s_safety"] - 0.1
            if o["situation"] == "overtaking" and o["alpha_cpa_deg"] is not None:
                ot_total += 1
                ot_passed += abs(o["alpha_cpa_deg"]) < 135
        if "overtaking" in sits:
            ot_lost.append(d["time_lost_s"])
        switches.append(d["decisions_switched"])
        ratios.append(d["min_distance_ratio"])
        if len(d["obstacles"]) == 1:
            single_rev += d["side_reversals"]
        contacts += bool(d["collision"])
    n_gw = sum(gw.values())
    return {
        "runs": len(runs),
        "gw": gw,
        "n_gw": n_gw,
        "so": (so_kept, so_total),
        "ot": (ot_passed, ot_total),
        "ot_lost": statistics.median(ot_lost) if ot_lost else float("nan"),
        "sw_med": statistics.median(switches) if switches else float("nan"),
        "sw_p95": pct(switches, 0.95),
        "single_rev": single_rev,
        "ratio_min": min(ratios) if ratios else float("nan"),
        "below1": sum(r < 1 for r in ratios),
        "below05": sum(r < 0.5 for r in ratios),
        "contacts": contacts,
    }


def main(argv):
    dirs, labels = [], []
    it = iter(argv)
    for a in it:
        if a == "--label":
            labels.append(next(it))
        else:
            dirs.append(a)
    if not dirs:
        print(__doc__)
        return 1
    print("| set | runs | give-way first action stbd / port / speed / none | stand-on kept |"
          " overtaking passed | time lost overtaking (median) | switches median / p95 |"
          " side reversals (single vessel) | min dist / d_safe | runs < 1 / < 0.5 | contacts |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for i, d in enumerate(dirs):
        f = figures(d)
        g = f["gw"]
        label = labels[i] if i < len(labels) else d
        print(f"| {label} | {f['runs']} | {g['starboard']} / {g['port']} / {g['speed']} / "
              f"{g['none']} of {f['n_gw']} | {f['so'][0]} of {f['so'][1]} | "
              f"{f['ot'][0]} of {f['ot'][1]} | {f['ot_lost']:.0f} s | "
              f"{f['sw_med']:g} / {f['sw_p95']:.1f} | {f['single_rev']} | "
              f"{f['ratio_min']:.2f} | {f['below1']} / {f['below05']} | {f['contacts']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
