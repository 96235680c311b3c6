#!/usr/bin/env python3
"""Collects Google Benchmark JSON files into one summary.

Each figure is a benchmark's real time per iteration plus any user counters.
A benchmark whose name ends in `/baseline` (or that is named `*_Baseline*`) is
the baseline of the others in the same file; the summary gives their ratio.
"""
import json
import pathlib
import sys

out = []
for f in sorted(pathlib.Path(sys.argv[1]).glob("bench_*.json")):
    try:
        data = json.loads(f.read_text())
    except Exception as e:  # a crashed benchmark leaves a partial file
        out.append({"file": f.name, "error": str(e)})
        continue
    rows = [b for b in data.get("benchmarks", []) if b.get("run_type", "iteration") == "iteration"]
    base = next((b for b in rows if "baseline" in b["name"].lower()), None)
    for b in rows:
        fig = {"figure": f"{f.stem}:{b['name']}", "value": b["real_time"], "unit": b.get("time_unit", "ns")}
        for k, v in b.items():
            if k not in ("name", "family_index", "per_family_instance_index", "run_name", "run_type",
                         "repetitions", "repetition_index", "threads", "iterations", "real_time",
                         "cpu_time", "time_unit", "label", "aggregate_name", "aggregate_unit") and isinstance(v, (int, float)):
                fig.setdefault("counters", {})[k] = v
        if base is not None and base is not b:
            fig["baseline"] = base["name"]
            fig["ratio_to_baseline"] = b["real_time"] / base["real_time"] if base["real_time"] else None
        out.append(fig)
print(json.dumps(out, indent=1))
