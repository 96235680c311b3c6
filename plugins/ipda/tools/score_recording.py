#!/usr/bin/env python3
"""Score a `pelorus run --record X.mcap` recording: /tracker/tracks against /sim/truth.

Why a script: the recording is only reachable through `pelorus export` (JSON lines), and
this is a measurement tool for tuning, not a CI path. Definitions follow
plugins/ipda/include/pelorus/ipda/evaluation.hpp (GOSPA with optimal assignment, pairing
within --pair-m, track break = target paired with a different ID than last time, false track =
confirmed ID paired in fewer than half of its reported scans), with distances suited to a
20 m / 2.3 deg radar at kilometres (defaults c = pair = 100 m).

Usage: score_recording.py X.mcap [--pelorus BIN] [--c 100] [--pair-m 100] [--json]
Prints one JSON object; `near_own_false` counts false IDs first seen < 1 km from own ship.
"""
import argparse
import bisect
import itertools
import json
import math
import subprocess
import sys


def export(binary, mcap, topic):
    out = subprocess.run([binary, "export", mcap, "--topic", topic, "--format", "jsonl"],
                         check=True, capture_output=True, text=True).stdout
    return [json.loads(line) for line in out.splitlines() if line.strip()]


def assign(cost, n_rows, n_cols):
    """Optimal assignment by brute force (few targets), rows <= cols after a swap."""
    if n_rows == 0 or n_cols == 0:
        return []
    swap = n_rows > n_cols
    if swap:
        cost = [[cost[i][j] for i in range(n_rows)] for j in range(n_cols)]
        n_rows, n_cols = n_cols, n_rows
    best, best_perm = math.inf, None
    if math.perm(n_cols, n_rows) > 200000:  # too many: greedy
        pairs, used_r, used_c = [], set(), set()
        for c, i, j in sorted((cost[i][j], i, j) for i in range(n_rows) for j in range(n_cols)):
            if i not in used_r and j not in used_c:
                used_r.add(i)
                used_c.add(j)
                pairs.append((i, j))
        best_perm = [j for _, j in sorted(pairs)]
    else:
        for perm in itertools.permutations(range(n_cols), n_rows):
            s = sum(cost[i][perm[i]] for i in range(n_rows))
            if s < best:
                best, best_perm = s, perm
    pairs = [(i, best_perm[i]) for i in range(n_rows)]
    return [(j, i) for i, j in pairs] if swap else pairs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mcap")
    ap.add_argument("--pelorus", default="pelorus")
    ap.add_argument("--c", type=float, default=100.0)
    ap.add_argument("--p", type=float, default=2.0)
    ap.add_argument("--pair-m", type=float, default=100.0)
    ap.add_argument("--tracks-topic", default="/tracker/tracks")
    ap.add_argument("--truth-topic", default="/sim/truth")
    ap.add_argument("--start-s", type=float, default=0.0, help="ignore scans before this time")
    a = ap.parse_args()

    truth = export(a.pelorus, a.mcap, a.truth_topic)
    tracks = export(a.pelorus, a.mcap, a.tracks_topic)
    t_truth = [m["header.stamp_ns"] for m in truth]

    gospa_sum, n_scans = 0.0, 0
    last_id = {}
    breaks = 0
    reported, paired_count, first_seen = {}, {}, {}
    target_scans, target_paired = 0, 0
    first_pair = {}
    first_target_scan = {}
    for m in tracks:
        stamp = m["header.stamp_ns"]
        if stamp < a.start_s * 1e9:
            continue
        k = max(0, bisect.bisect_right(t_truth, stamp) - 1)
        tr = truth[k]
        dt = (stamp - tr["header.stamp_ns"]) / 1e9
        own = next((v for v in tr["vessels"] if v["flags"] & 1), None)
        tgts = [(v["id"], v["north_m"] + v["v_north_mps"] * dt, v["east_m"] + v["v_east_mps"] * dt)
                for v in tr["vessels"] if not (v["flags"] & 1)]
        conf = [(t["id"], t["state"][0], t["state"][1]) for t in m["tracks"] if t["status"] == 1]
        for tid, _, _ in tgts:
            first_target_scan.setdefault(tid, stamp)
        for i, n, e in conf:
            reported[i] = reported.get(i, 0) + 1
            if i not in first_seen:
                d_own = math.hypot(n - own["north_m"], e - own["east_m"]) if own else math.nan
                first_seen[i] = (stamp / 1e9, d_own)
        dist = [[math.hypot(t[1] - x[1], t[2] - x[2]) for x in conf] for t in tgts]
        cost = [[min(d, a.c) ** a.p for d in row] for row in dist]
        pairs = assign(cost, len(tgts), len(conf))
        g = sum(cost[i][j] for i, j in pairs)
        g += (a.c ** a.p / 2) * (len(tgts) + len(conf) - 2 * len(pairs))
        gospa_sum += g ** (1 / a.p)
        n_scans += 1
        target_scans += len(tgts)
        for i, j in pairs:
            if dist[i][j] > a.pair_m:
                continue
            tid, cid = tgts[i][0], conf[j][0]
            target_paired += 1
            paired_count[cid] = paired_count.get(cid, 0) + 1
            first_pair.setdefault(tid, stamp)
            if tid in last_id and last_id[tid] != cid:
                breaks += 1
            last_id[tid] = cid
    false_ids = sorted(i for i in reported if paired_count.get(i, 0) * 2 < reported[i])
    ttc = {str(t): (first_pair[t] - first_target_scan[t]) / 1e9 for t in first_pair}
    out = {
        "scans": n_scans,
        "gospa_mean": gospa_sum / max(1, n_scans),
        "coverage": target_paired / max(1, target_scans),
        "confirmed_ids": len(reported),
        "false_tracks": len(false_ids),
        "near_own_false": sum(1 for i in false_ids if first_seen[i][1] < 1000),
        "false_detail": [{"id": i, "first_s": round(first_seen[i][0], 1),
                          "range_from_own_m": round(first_seen[i][1], 1), "scans": reported[i]}
                         for i in false_ids][:20],
        "track_breaks": breaks,
        "time_to_confirm_s": ttc,
        "targets_never_tracked": sorted(t for t in first_target_scan if t not in first_pair),
    }
    json.dump(out, sys.stdout)
    print()


if __name__ == "__main__":
    main()
