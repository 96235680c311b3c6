#!/usr/bin/env python3
"""Writes docs/results.md from the campaigns of scripts/results.sh.

usage: results_table.py RESULTS_DIR OUT.md [--readme README.md]

The README's block between the results markers is replaced too (default: the repository's
README.md; tests pass their own copy).

Every figure comes from a campaign's campaign.json (the eval's own statistics, 95 % Wilson
intervals) or summary.json (per-run fields); nothing is typed by hand. Campaigns missing from
RESULTS_DIR keep the section (and README row) they had in OUT.md / the README, which names
its own command and commit, so one campaign can be re-measured without re-running the others;
a campaign measured nowhere is listed as not measured.
"""
import json
import statistics
import sys
from pathlib import Path

ORDER = ["test-radar", "test-gt", "imazu-gt", "imazu-radar", "paper-radar", "trondheim"]
TITLES = {
    "test-radar": "Generated test suite, full radar chain (held out: never used for tuning)",
    "test-gt": "Generated test suite, ground-truth obstacles (held out)",
    "imazu-gt": "Imazu 1-22 x 10 perturbed seeds, ground-truth obstacles",
    "imazu-radar": "Imazu 1-22 x 3 perturbed seeds, full radar chain",
    "paper-radar": "The paper's three field runs x 10 perturbed seeds, full radar chain",
    "trondheim": "Trondheimsfjord set (real coastline), full radar chain",
}


def rate(x):
    if not x or x.get("n", 0) == 0:
        return "-"
    lo, hi = x["ci95"]
    return f"{x['count']}/{x['n']} [{100 * lo:.1f}, {100 * hi:.1f} %]"


def num(v, fmt="{:.2f}"):
    return "-" if v is None else fmt.format(v)


def stats_row(name, c):
    md = c.get("min_distance_ratio", {})
    sw = c.get("switches", {})
    cs = c.get("colregs_score", {})
    ci = cs.get("ci95") or [None, None]
    return (
        f"| {name} | {c.get('runs', 0)} | {rate(c.get('collision'))} | {rate(c.get('grounding'))} | "
        f"{rate(c.get('below_half_dsafe'))} | {rate(c.get('below_dsafe'))} | "
        f"{rate(c.get('wrong_side'))} | {rate(c.get('stand_on_broken'))} | "
        f"{num(md.get('p1'))} / {num(md.get('p5'))} / {num(md.get('p50'))} | "
        f"{num(sw.get('p50'), '{:.0f}')} / {num(sw.get('p95'), '{:.0f}')} / {num(sw.get('max'), '{:.0f}')} | "
        f"{num(cs.get('mean'))} [{num(ci[0])}, {num(ci[1])}] |"
    )


def decision_targets(runs):
    """The decision figures issue 15 asks for, from the per-run fields."""
    # Runs where the own ship had to manoeuvre (a give-way vessel passing clear needs none).
    gw = [
        r
        for r in runs
        if r.get("situation_type") in ("HO", "CR_GW") and r.get("first_manoeuvre_side") not in (None, "none")
    ]
    # Rule 8(b)/(c): the first action is a course change to starboard, readily apparent;
    # a speed reduction with it is allowed, a speed change alone is not.
    gw_sb = [
        r
        for r in gw
        if r.get("first_manoeuvre_side") == "starboard"
        and abs(r.get("first_manoeuvre_course_offset_deg") or 0) > 0
    ]
    gw_full = [r for r in gw_sb if r.get("first_manoeuvre_speed_factor") in (None, 1, 1.0)]
    so = [r for r in runs if r.get("situation_type") in ("CR_SO", "OT_en")]
    so_kept = [r for r in so if not r.get("stand_on_broken")]
    ot = [r["time_lost_s"] for r in runs if r.get("situation_type") == "OT_ing" and r.get("time_lost_s") is not None]
    single = [r for r in runs if r.get("situation_type") not in (None, "MS")]
    reversals = sum(1 for r in single if (r.get("side_reversals") or 0) > 0)
    out = []
    if gw:
        out.append(
            f"give-way (HO, CR_GW) runs with a manoeuvre whose first action is a starboard course change: "
            f"{len(gw_sb)}/{len(gw)} ({100 * len(gw_sb) / len(gw):.1f} %; at full speed {len(gw_full)}/{len(gw)})"
        )
    if so:
        out.append(f"stand-on (CR_SO, OT_en) kept to the Rule 17 point: {len(so_kept)}/{len(so)} ({100 * len(so_kept) / len(so):.1f} %)")
    if ot:
        out.append(f"overtaking (OT_ing) time lost: median {statistics.median(ot):.0f} s")
    if single:
        out.append(f"single-vessel runs with a side reversal: {reversals}/{len(single)}")
    return out


def tracking_line(runs):
    tr = [r["tracking"] for r in runs if isinstance(r.get("tracking"), dict)]
    if not tr:
        return None
    hours = sum(r.get("duration_s") or 0 for r in runs if isinstance(r.get("tracking"), dict)) / 3600
    ft = sum(t.get("false_tracks", 0) for t in tr)
    cov = statistics.mean(t.get("coverage", 0) for t in tr)
    sw = sum(t.get("id_switches", 0) for t in tr)
    per_h = ft / hours if hours > 0 else 0
    return (
        f"tracking: {ft} false confirmed tracks in {hours:.1f} simulated hours ({per_h:.2f} per hour), "
        f"mean coverage {cov:.3f}, {sw} id switches"
    )


def main():
    args = sys.argv[1:]
    readme = Path(__file__).resolve().parent.parent / "README.md"
    if len(args) == 4 and args[2] == "--readme":
        readme = Path(args[3])
        args = args[:2]
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root, out = Path(args[0]), Path(args[1])
    previous = previous_sections(out)
    lines = [
        "# Measured results",
        "",
        "Generated by `scripts/results.sh` (campaigns) and `scripts/results_table.py` (this file) from",
        "the campaigns' `campaign.json` and `summary.json`; do not edit by hand. Realistic world (the",
        "default of `pelorus eval`): Table II plot error (20 m / 2.3 deg), sea state 3 sea clutter and",
        "residual clutter plots, +-15 % own-hull mismatch against the vessel file SB-MPC uses, current",
        "up to 0.3 m/s, navigation noise, per-seed perturbed geometry (scenarios/README.md). Rates are",
        "count/n with a 95 % Wilson interval; distances are min distance / d_safe.",
        "",
    ]
    for c in ORDER:
        d = root / c
        lines.append(f"## {TITLES[c]}")
        lines.append("")
        if not (d / "campaign.json").exists():
            if c in previous:
                lines += previous[c]
            else:
                lines += ["not measured in this revision (`scripts/results.sh " + c + "`)", ""]
            continue
        camp = json.loads((d / "campaign.json").read_text())
        runs = json.loads((d / "summary.json").read_text())
        meta = json.loads((d / "meta.json").read_text()) if (d / "meta.json").exists() else {}
        failed = [r["name"] for r in runs if r.get("error")]
        lines.append(
            f"`{meta.get('command', '?')}` at commit {meta.get('commit', '?')}: {camp.get('runs')} runs "
            f"({camp.get('analysed')} analysed), {meta.get('wall_s', 0) / 60:.1f} min wall with "
            f"{meta.get('jobs', '?')} jobs on {meta.get('cores', '?')} cores."
        )
        lines.append("")
        lines.append("| | runs | hull contact | grounding | < d_safe/2 | < d_safe | wrong first side | stand-on broken | min dist p1 / p5 / p50 | switches p50 / p95 / max | COLREGs mean [95 %] |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
        lines.append(stats_row("all", camp))
        for t, ct in camp.get("by_type", {}).items():
            lines.append(stats_row(t, ct))
        lines.append("")
        extra = decision_targets(runs)
        tl = tracking_line(runs)
        if tl:
            extra.append(tl)
        if failed:
            extra.append(f"failed runs: {', '.join(failed)}")
        worst = sorted((r for r in runs if r.get("min_distance_ratio") is not None), key=lambda r: r["min_distance_ratio"])[:3]
        if worst:
            extra.append("closest: " + ", ".join(f"{r['name']} {r['min_distance_ratio']:.2f}" for r in worst))
        lines += [f"- {e}" for e in extra]
        lines.append("")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines) + "\n")
    if readme.exists():
        update_readme(readme, root)
    return 0


def previous_sections(out):
    """The body of each measured campaign's section in an existing OUT.md, by campaign."""
    if not out.exists():
        return {}
    by_title = {f"## {t}": c for c, t in TITLES.items()}
    sections, current = {}, None
    for line in out.read_text().splitlines():
        if line.startswith("## "):
            current = by_title.get(line)
            if current is not None:
                sections[current] = []
            continue
        if current is not None:
            sections[current].append(line)
    # Drop blank lines at both ends (the caller writes the one after the heading), then end
    # each body with exactly one.
    kept = {}
    for c, body in sections.items():
        while body and not body[0].strip():
            body.pop(0)
        while body and not body[-1].strip():
            body.pop()
        if body and not body[0].startswith("not measured"):
            kept[c] = body + [""]
    return kept


BEGIN, END = "<!-- results:begin (scripts/results_table.py) -->", "<!-- results:end -->"


def update_readme(readme, root):
    """Replaces the block between the markers with one line per measured campaign."""
    text = readme.read_text()
    if BEGIN not in text or END not in text:
        return
    old_rows = {}
    for line in text[text.index(BEGIN) : text.index(END)].splitlines():
        for c, t in TITLES.items():
            if line.startswith(f"| {t} |"):
                old_rows[c] = line
    rows = [
        "| campaign (realistic world) | runs | hull contact | grounding | < d_safe/2 | < d_safe | wrong first side | stand-on broken | switches p50 / p95 / max | false tracks per hour | commit |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for c in ORDER:
        d = root / c
        if not (d / "campaign.json").exists():
            if c in old_rows:
                rows.append(old_rows[c])
            continue
        camp = json.loads((d / "campaign.json").read_text())
        runs = json.loads((d / "summary.json").read_text())
        meta = json.loads((d / "meta.json").read_text()) if (d / "meta.json").exists() else {}
        tr = [r for r in runs if isinstance(r.get("tracking"), dict)]
        hours = sum(r.get("duration_s") or 0 for r in tr) / 3600
        fth = f"{sum(r['tracking'].get('false_tracks', 0) for r in tr) / hours:.2f}" if hours else "-"
        sw = camp.get("switches", {})
        rows.append(
            f"| {TITLES[c]} | {camp.get('runs')} | {rate(camp.get('collision'))} | {rate(camp.get('grounding'))} | {rate(camp.get('below_half_dsafe'))} | "
            f"{rate(camp.get('below_dsafe'))} | {rate(camp.get('wrong_side'))} | {rate(camp.get('stand_on_broken'))} | "
            f"{num(sw.get('p50'), '{:.0f}')} / {num(sw.get('p95'), '{:.0f}')} / {num(sw.get('max'), '{:.0f}')} | {fth} | {meta.get('commit', '?')} |"
        )
    block = BEGIN + "\n" + "\n".join(rows) + "\n" + END
    a, b = text.index(BEGIN), text.index(END) + len(END)
    readme.write_text(text[:a] + block + text[b:])


if __name__ == "__main__":
    sys.exit(main())
