#!/usr/bin/env python3
"""The thesis's chapter-5 RMS tables beside ours, as GitHub Markdown.

    python3 docs/tools/chapter5_side_by_side.py --thesis studies/thesis/chapter5_tables.toml \
        --study section_5_1 --results section_5_1_results

Reads the thesis tables (studies/thesis/chapter5_tables.toml) and the rms.csv that
`railsim study` writes into its results directory, and prints, for every thesis table whose
`study` is --study, one Markdown table of displacements and one of accelerations:

    passive, thesis / passive, ours / ratio ours/thesis /
    <run>, thesis / <run>, ours /
    variation % thesis (printed) / variation % thesis (recomputed) / variation % ours

"recomputed" is 100 (passive - controlled) / passive from the thesis's printed RMS. A thesis
cell the TOML has a note on carries a superscript marker; the notes follow the table. Each note
is expected to start with "<row> <column>:", <row> one of the six arrays of a table
(passive_displacement, controlled_displacement, variation_displacement, and the same for
acceleration) and <column> one of `columns`; a note without that prefix is listed unmarked.
At the end, per run and column, the mean over the speeds of the thesis's variation % and ours.

Python 3.11 standard library only.
"""

import argparse
import csv
import math
import os
import re
import sys
import tomllib

KINDS = ("displacement", "acceleration")
UNITS = {"displacement": "mm, θ_A mrad", "acceleration": "m/s², θ_A rad/s²"}
HEADERS = {"theta_A": "θ_A"}
SUPERSCRIPTS = "¹²³⁴⁵⁶⁷⁸⁹"
NOTE_PREFIX = re.compile(r"^\s*(passive|controlled|variation)_(displacement|acceleration)\s+(\S+)\s*:")
DASH = "—"


def fmt(x, strip=False):
    """3-4 significant digits: 4 for |x| >= 0.01, e-notation with 3 below (e.g. 8.20e-4).
    `strip` drops trailing zeros (for the thesis's printed values, so 0.054 stays 0.054)."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return DASH
    if x == 0:
        return "0"
    if abs(x) < 0.01:
        mantissa, exponent = f"{x:.2e}".split("e")
        if strip:
            mantissa = mantissa.rstrip("0")
            if mantissa.endswith("."):
                mantissa += "0"
        return f"{mantissa}e{int(exponent)}"
    decimals = max(0, 3 - math.floor(math.log10(abs(x))))
    text = f"{x:.{decimals}f}"
    if strip and "." in text:
        text = text.rstrip("0").rstrip(".")
    return text


def variation(passive, controlled):
    if passive is None or controlled is None or passive == 0:
        return None
    return 100.0 * (passive - controlled) / passive


def read_results(directory):
    """{(run, speed_km_h, kind, quantity): (rms, variation_percent)} from <directory>/rms.csv,
    and the run labels in order of first appearance."""
    path = directory if os.path.isfile(directory) else os.path.join(directory, "rms.csv")
    cells, runs = {}, []
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        missing = {"speed_km_h", "run", "quantity", "kind", "rms"} - set(reader.fieldnames or [])
        if missing:
            sys.exit(f"{path}: no column(s) {', '.join(sorted(missing))}")
        for row in reader:
            speed = round(float(row["speed_km_h"]), 3)
            rms = float(row["rms"])
            var = row.get("variation_percent", "")
            var = float(var) if var not in ("", None) else None
            cells[(row["run"], speed, row["kind"], row["quantity"])] = (rms, var)
            if row["run"] not in runs:
                runs.append(row["run"])
    return path, cells, runs


def passive_label(runs):
    for r in runs:
        if r.lower() == "passive":
            return r
    return runs[0] if runs else "Passive"


def parse_notes(table, columns):
    """[(marker, text)] and {(row, column): marker} for one table."""
    listed, marks = [], {}
    for i, note in enumerate(table.get("notes", [])):
        marker = SUPERSCRIPTS[i] if i < len(SUPERSCRIPTS) else f"({i + 1})"
        m = NOTE_PREFIX.match(note)
        if m and m.group(3) in columns:
            key = (f"{m.group(1)}_{m.group(2)}", m.group(3))
            marks[key] = marks.get(key, "") + marker
            listed.append((marker, note))
        else:
            listed.append(("", note))
    return listed, marks


def markdown_row(label, cells):
    return "| " + label + " | " + " | ".join(cells) + " |"


def print_table(table, columns, cells, passive_run, out):
    number, run, speed = table["number"], table["run"], float(table["speed_km_h"])
    notes, marks = parse_notes(table, columns)
    out.append(f"### Table {number}: section {table['section']}, {run} "
               f"(thesis K_PC {fmt(float(table['thesis_kpc']), strip=True)}), "
               f"{fmt(speed, strip=True)} km/h")
    out.append("")
    missing = 0
    variations = {}
    for kind in KINDS:
        thesis_p = [float(v) for v in table[f"passive_{kind}"]]
        thesis_c = [float(v) for v in table[f"controlled_{kind}"]]
        thesis_v = [float(v) for v in table[f"variation_{kind}"]]

        def ours(label, q):
            return cells.get((label, round(speed, 3), kind, q))

        ours_p = [ours(passive_run, q) for q in columns]
        ours_c = [ours(run, q) for q in columns]
        missing += sum(x is None for x in ours_p + ours_c)
        ours_pv = [x[0] if x else None for x in ours_p]
        ours_cv = [x[0] if x else None for x in ours_c]
        ours_var = []
        for p, c in zip(ours_pv, ours_c):
            if c is None:
                ours_var.append(None)
            else:
                ours_var.append(c[1] if c[1] is not None else variation(p, c[0]))
        recomputed = [variation(p, c) for p, c in zip(thesis_p, thesis_c)]
        variations[kind] = (thesis_v, recomputed, ours_var)

        def thesis_cells(row, values):
            return [fmt(v, strip=True) + marks.get((f"{row}_{kind}", q), "")
                    for v, q in zip(values, columns)]

        out.append(markdown_row(f"{kind} [{UNITS[kind]}]",
                                [HEADERS.get(q, q) for q in columns]))
        out.append("|---" * (len(columns) + 1) + "|")
        out.append(markdown_row("passive, thesis", thesis_cells("passive", thesis_p)))
        out.append(markdown_row("passive, ours", [fmt(v) for v in ours_pv]))
        out.append(markdown_row("ratio ours/thesis",
                                [fmt(o / t) if o is not None and t else DASH
                                 for o, t in zip(ours_pv, thesis_p)]))
        out.append(markdown_row(f"{run}, thesis", thesis_cells("controlled", thesis_c)))
        out.append(markdown_row(f"{run}, ours", [fmt(v) for v in ours_cv]))
        out.append(markdown_row("variation % thesis (printed)",
                                thesis_cells("variation", thesis_v)))
        out.append(markdown_row("variation % thesis (recomputed)", [fmt(v) for v in recomputed]))
        out.append(markdown_row("variation % ours", [fmt(v) for v in ours_var]))
        out.append("")
    for marker, note in notes:
        out.append(f"- {marker + ' ' if marker else ''}{note}")
    if notes:
        out.append("")
    if missing:
        print(f"warning: Table {number}: {missing} of our cells not in the results "
              f"(runs \"{passive_run}\" and \"{run}\" at {fmt(speed, strip=True)} km/h)",
              file=sys.stderr)
    return variations


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def print_summary(study, run, speeds, per_speed, columns, out):
    out.append(f"### {study}, {run}: mean over {', '.join(fmt(s, strip=True) for s in speeds)} "
               f"km/h of the variation %")
    out.append("")
    for i, q in enumerate(columns):
        parts = []
        for kind in KINDS:
            printed = mean([v[kind][0][i] for v in per_speed])
            recomputed = mean([v[kind][1][i] for v in per_speed])
            ours = [v[kind][2][i] for v in per_speed]
            n = sum(o is not None for o in ours)
            ours_text = fmt(mean(ours)) + ("" if n == len(per_speed) else f" ({n} speeds)")
            parts.append(f"{kind}: thesis {fmt(printed)} (recomputed {fmt(recomputed)}), "
                         f"ours {ours_text}")
        out.append(f"- {HEADERS.get(q, q)}: " + "; ".join(parts))
    out.append("")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--thesis", required=True, help="studies/thesis/chapter5_tables.toml")
    parser.add_argument("--study", required=True,
                        help="the study file's stem, e.g. section_5_1 (a path or .toml is fine)")
    parser.add_argument("--results", required=True,
                        help="the study's results directory (holding rms.csv), or rms.csv itself")
    args = parser.parse_args()

    study = os.path.splitext(os.path.basename(args.study))[0]
    with open(args.thesis, "rb") as f:
        thesis = tomllib.load(f)
    columns = thesis["columns"]
    tables = [t for t in thesis["table"] if t["study"] == study]
    if not tables:
        known = sorted({t["study"] for t in thesis["table"]})
        sys.exit(f"{args.thesis}: no table has study = \"{study}\" (known: {', '.join(known)})")
    path, cells, runs = read_results(args.results)
    passive_run = passive_label(runs)

    out = [f"## {study}: thesis Tables "
           f"{', '.join(t['number'] for t in tables)} beside ours ({path})", ""]
    by_run = {}
    run_order = list(dict.fromkeys(t["run"] for t in tables))
    for table in sorted(tables, key=lambda t: (run_order.index(t["run"]), float(t["speed_km_h"]))):
        if table["run"] not in runs:
            print(f"warning: Table {table['number']}: run \"{table['run']}\" not in {path} "
                  f"(runs: {', '.join(runs)})", file=sys.stderr)
        variations = print_table(table, columns, cells, passive_run, out)
        by_run.setdefault(table["run"], []).append((float(table["speed_km_h"]), variations))
    for run, entries in by_run.items():
        print_summary(study, run, [s for s, _ in entries], [v for _, v in entries], columns, out)
    print("\n".join(out).rstrip() + "\n")


if __name__ == "__main__":
    main()
