#!/usr/bin/env python3
"""Regenerates docs/validation.md: runs the seed paper's five drop cases
(models/cases/*.xml) with both engines, draws their figures, tabulates the
drop metrics, and checks each of the paper's claims with a verdict computed
from the metrics by the criteria written below. Where a claim is not
reproduced, probe runs (parameter changes through --set, or a perturbation)
measure what would produce it.

usage: scripts/make_validation_report.py [--app PATH] [--work DIR]

  --app PATH   the rotordrop executable (default: the newest build*/apps/rotordrop)
  --work DIR   folder for the runs' results (default: a temporary folder)

Writes docs/validation.md and docs/validation/*.png. Needs python3 (standard
library only) and gnuplot. Takes about two minutes on one core.
"""

import argparse
import csv
import glob
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import urllib.parse

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCS = os.path.join(ROOT, "docs")
FIGURES = os.path.join(DOCS, "validation")
RPM = 60 / (2 * math.pi)

# The paper's cases: (key, model file, the paper's figure, short description).
CASES = [
    ("A", "A_journal_active.xml", "Fig. 7", "journal bearing active, Kb 1e7 N/m, Cb 200 N s/m"),
    ("B", "B_journal_lost_Kb1e7_Cb200.xml", "Fig. 8", "journal bearing lost, Kb 1e7 N/m, Cb 200 N s/m"),
    ("C", "C_journal_lost_Kb1e7_Cb1000.xml", "Fig. 9", "journal bearing lost, Kb 1e7 N/m, Cb 1000 N s/m"),
    ("D", "D_journal_lost_Kb5e7_Cb200.xml", "Fig. 10", "journal bearing lost, Kb 5e7 N/m, Cb 200 N s/m"),
    ("E", "E_journal_lost_Kb5e7_Cb1000.xml", "Fig. 11", "journal bearing lost, Kb 5e7 N/m, Cb 1000 N s/m"),
]
ENGINES = ["simbody", "direct"]
# Output interval of the validation runs: a linear contact of Kc = 5e8 N/m
# on the shaft/race pair (reduced mass ~1.8 kg) lasts ~190 us per impact, so
# 10 us resolves its peak; the model files' 100 us would clip it.
OUTPUT_INTERVAL = "1e-5"

# Verdict criteria (documented in the report next to each verdict).
PAPER_IMPACT_FORCE_N = 80e3
IMPACT_FORCE_TOLERANCE = 0.5        # "about 80 kN": within +-50 %
DAMPED_WITHIN_S = 0.2 * 1.25        # "damped out in about 0.2 s": +25 %
DAMPED_RMS_FRACTION = 0.1           # ... and RMS motion below 10 % of c
DIFFERENT_MOTION_FRACTION = 0.1     # end masses differ by more than 10 % of c


# summary.json formats this script reads (docs/results-format.md): format 2
# adds run_id, rotordrop_version, git_revision and warnings to format 1.
SUMMARY_FORMATS = ("rotordrop-summary-1", "rotordrop-summary-2")
# rotordrop run's exit status 4: results written, figures not drawn.
EXIT_FIGURES_FAILED = 4


def read_trajectory(folder):
    """trajectory.csv of a results folder: (run id or None, header, rows of
    floats). The file may start with comment lines ("# rotordrop trajectory
    run_id=ID version=V"), which csv.reader would take for the header."""
    run_id = None
    with open(os.path.join(folder, "trajectory.csv"), newline="") as f:
        lines = []
        for line in f:
            if line.startswith("#"):
                for field in line[1:].split():
                    if field.startswith("run_id="):
                        run_id = urllib.parse.unquote(field[len("run_id="):])
                continue
            lines.append(line)
    rows = csv.reader(lines)
    header = next(rows)
    return run_id, header, [[float(v) for v in row] for row in rows if row]


def read_summary(folder):
    """summary.json of a results folder, checked to be a format this script
    knows and to describe the same run as the folder's trajectory.csv."""
    path = os.path.join(folder, "summary.json")
    with open(path) as f:
        summary = json.load(f)
    if summary.get("format") not in SUMMARY_FORMATS:
        raise ValueError(f"{path}: format {summary.get('format')!r}, expected one of {', '.join(SUMMARY_FORMATS)}")
    run_id = summary.get("run_id")
    csv_run_id, _, _ = read_trajectory(folder)
    if run_id is not None and csv_run_id is not None and run_id != csv_run_id:
        raise ValueError(f"{folder}: summary.json is run {run_id}, trajectory.csv run {csv_run_id}")
    return summary


def find_app():
    candidates = glob.glob(os.path.join(ROOT, "build*", "apps", "rotordrop"))
    candidates = [c for c in candidates if os.access(c, os.X_OK)]
    if not candidates:
        sys.exit("no build*/apps/rotordrop found; build the project or pass --app")
    return max(candidates, key=os.path.getmtime)


class Runner:
    """Runs rotordrop and loads what a run wrote."""

    def __init__(self, app, work):
        self.app, self.work = app, work

    def run(self, name, model, engine="simbody", sets=(), options=(), plot=False):
        out = os.path.join(self.work, name)
        command = [self.app, "run", model, "--engine", engine, "--out", out, "--quiet"]
        if "--output-interval" not in options:
            command += ["--output-interval", OUTPUT_INTERVAL]
        command += list(options)
        for s in sets:
            command += ["--set", s]
        if plot:
            command.append("--plot")
        print("  " + " ".join(os.path.relpath(c, ROOT) if c.startswith(ROOT) else c
                             for c in command[1:]), file=sys.stderr, flush=True)
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode == EXIT_FIGURES_FAILED:
            # The numeric results are there; only the figure is missing.
            print(f"  {name}: figures not drawn: {done.stderr.strip()}", file=sys.stderr)
        elif done.returncode != 0:
            return Result(name, out, None, done.stderr.strip() or done.stdout.strip())
        try:
            return Result(name, out, read_summary(out), None)
        except (OSError, ValueError) as error:
            return Result(name, out, None, str(error))


class Result:
    def __init__(self, name, folder, summary, error):
        self.name, self.folder, self.summary, self.error = name, folder, summary, error

    @property
    def ok(self):
        return self.summary is not None

    def contacts(self, race_only=True):
        return [c for c in self.summary["contacts"] if c["race"] or not race_only]

    def contact(self, name):
        return next(c for c in self.summary["contacts"] if c["name"] == name)

    def station(self, name):
        return next(s for s in self.summary["stations"] if s["name"] == name)

    def end_stations(self):
        """The first and last station that sit in a race (M1 and M3)."""
        names = [c["station"] for c in self.summary["model"]["contacts"] if c["race"]]
        return names[0], names[-1]

    def end_mass_difference_m(self):
        """Largest distance between the two end stations' centres after the drop."""
        first, last = self.end_stations()
        drop = self.summary["model"]["drop_time_s"]
        largest = 0.0
        _, header, rows = read_trajectory(self.folder)
        col = {name: i for i, name in enumerate(header)}
        x1, y1 = col[first + ".x [m]"], col[first + ".y [m]"]
        x3, y3 = col[last + ".x [m]"], col[last + ".y [m]"]
        for row in rows:
            if row[0] < drop:
                continue
            largest = max(largest, math.hypot(row[x1] - row[x3], row[y1] - row[y3]))
        return largest


    def swing_frequency_Hz(self, station, start_s, end_s):
        """Dominant frequency of the station's horizontal motion (y) in a time
        window, from the zero crossings of y about its mean."""
        times, values = [], []
        _, header, rows = read_trajectory(self.folder)
        y = {name: i for i, name in enumerate(header)}[station + ".y [m]"]
        for row in rows:
            if start_s <= row[0] <= end_s:
                times.append(row[0])
                values.append(row[y])
        if len(values) < 3:
            return float("nan")
        mean = sum(values) / len(values)
        crossings = [times[i] for i in range(1, len(values))
                     if (values[i - 1] - mean) * (values[i] - mean) < 0]
        if len(crossings) < 3:
            return float("nan")
        return (len(crossings) - 1) / (2 * (crossings[-1] - crossings[0]))


def window(contact_or_station, label):
    return next(w for w in contact_or_station["windows"] if w["label"] == label)


def fmt(value, pattern="{:.1f}", missing="–"):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return missing
    return pattern.format(value)


def motion_text(w):
    text = w["motion_text"]
    if w["motion"] in ("forward_whirl", "backward_whirl"):
        text += " {:.0f} Hz".format(abs(w["whirl_frequency_Hz"]))
    return text


def first_impact_estimate(summary, contact):
    """Peak force of the first impact from energy and momentum alone: the rotor
    falls freely through the clearance (v = sqrt(2 g c)) and strikes the race;
    over the contact's short duration the shaft station and the race act as a
    two-mass oscillator on the contact spring, so N_peak = v sqrt(Kc m_red)
    (+ Cc v for the damper). Independent of both engines."""
    model = summary["model"]
    g = math.hypot(model["gravity_m_s2"][0], model["gravity_m_s2"][1])
    spec = next(c for c in model["contacts"] if c["name"] == contact["name"])
    station = next(s for s in model["stations"] if s["name"] == spec["station"])
    race = next(r for r in model["races"] if r["name"] == spec["race"])
    m_red = station["mass_kg"] * race["mass_kg"] / (station["mass_kg"] + race["mass_kg"])
    v = math.sqrt(2 * g * spec["radial_clearance_m"])
    return v, m_red, v * math.sqrt(spec["contact_stiffness"] * m_red) + spec["contact_damping_N_s_m"] * v


def built_from(results):
    """What the report's runs were made with: "VERSION, git REV" from their
    summaries (format 2), else the source tree's revision."""
    versions = sorted({(r.summary.get("rotordrop_version"), r.summary.get("git_revision"))
                       for r in results if r.ok and r.summary.get("rotordrop_version")},
                      key=str)
    if not versions:
        return git_revision()
    return "; ".join(v + (f", git {rev}" if rev else ", git revision unknown") for v, rev in versions)


def git_revision():
    try:
        rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return rev + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def copy_figure(result, name):
    source = os.path.join(result.folder, "drop_figure.png")
    if not os.path.exists(source):
        return None
    target = os.path.join(FIGURES, name + ".png")
    shutil.copyfile(source, target)
    return "validation/" + name + ".png"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--app", default=None)
    parser.add_argument("--work", default=None)
    args = parser.parse_args()
    app = os.path.abspath(args.app) if args.app else find_app()
    work = args.work or tempfile.mkdtemp(prefix="rotordrop-validation-")
    os.makedirs(FIGURES, exist_ok=True)
    runner = Runner(app, work)
    cases_dir = os.path.join(ROOT, "models", "cases")
    model_of = {key: os.path.join(cases_dir, file) for key, file, _, _ in CASES}

    print("paper cases:", file=sys.stderr)
    base = {}
    for key, _, _, _ in CASES:
        for engine in ENGINES:
            base[key, engine] = runner.run(f"{key}_{engine}", model_of[key], engine,
                                           plot=(engine == "simbody"))
    failed = [r for r in base.values() if not r.ok]
    if failed:
        for r in failed:
            print(f"{r.name}: {r.error}", file=sys.stderr)
        sys.exit("a paper case failed to run; no report written")

    print("probes:", file=sys.stderr)
    probes = []  # (claim key, description, Result)

    def probe(claim, name, description, key, sets=(), options=(), model=None, plot=False,
              engine="simbody"):
        result = runner.run("probe_" + name, model or model_of[key], engine, sets, options, plot)
        probes.append((claim, description, key, result))
        return result

    def friction(mu):
        return [f"{c}.kinetic_friction={mu}" for c in ("contact1", "contact3", "jb_bore")]

    # 80 kN: contact stiffness, resolved finely (a stiff contact's impact lasts
    # microseconds), over the first 0.1 s after the drop.
    fine = ["--output-interval", "2e-6", "--end-time", "0.2"]
    for kc in ("5e9", "5e10", "5e11"):
        probe("force", f"C_Kc{kc}", f"case C, Kc = {kc} N/m (both races)", "C",
              [f"contact1.stiffness={kc}", f"contact3.stiffness={kc}"], fine,
              plot=(kc == "5e11"))
    # Backward whirl: friction and unbalance, the two sources of a tangential
    # drive; then the stiff cases at the friction that makes case C whirl.
    for mu in ("0.25", "0.3", "0.35", "0.4"):
        probe("whirl", f"C_mu{mu}", f"case C, kinetic friction {mu}", "C", friction(mu),
              plot=(mu == "0.35"))
    probe("whirl", "C_mu0.35_direct", "case C, kinetic friction 0.35, direct engine", "C",
          friction("0.35"), engine="direct")
    for e in ("2e-5", "4e-5", "7e-5"):
        probe("whirl", f"C_eu{e}", f"case C, unbalance e_u = {e} m on M2", "C", [f"M2.unbalance={e}"])
    for key in ("D", "E"):
        probe("whirl", f"{key}_mu0.35", f"case {key}, kinetic friction 0.35", key, friction("0.35"))
    # Damping of the post-drop motion in the stiff cases: longer run, support
    # and contact damping, race drag, clearance, and friction removed.
    longer = ["--end-time", "0.6"]
    probe("damped", "E_long", "case E run to 0.6 s", "E", (), longer)
    probe("damped", "E_Cb5000", "case E, Cb = 5000 N s/m", "E", ["aux1.damping=5000", "aux3.damping=5000"])
    probe("damped", "E_Cc1e4", "case E, contact damping Cc = 1e4 N s/m", "E",
          ["contact1.damping=1e4", "contact3.damping=1e4"])
    probe("damped", "E_drag", "case E, race drag coefficient 0.05", "E",
          ["aux1.drag_coefficient=0.05", "aux3.drag_coefficient=0.05"])
    probe("damped", "E_c100", "case E, clearance 100 um", "E",
          ["contact1.clearance=100um", "contact3.clearance=100um"])
    probe("damped", "E_nofriction", "case E, no friction, run to 0.6 s", "E",
          [f"{c}.friction=none" for c in ("contact1", "contact3", "jb_bore")], longer)
    # Different end masses: a 1 um sideways nudge of M1 at the drop.
    for key in ("D", "E"):
        model = os.path.join(work, f"{key}_perturbed.xml")
        with open(model, "w") as f:
            f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
                    f'<rotordrop format="1" title="Case {key} with M1 moved 1 um sideways at the drop">\n'
                    f'  <include file="{model_of[key]}"/>\n'
                    '  <perturbation time="0.1" body="M1" dy="1 um"/>\n'
                    '</rotordrop>\n')
        probe("different", f"{key}_perturbed", f"case {key}, M1 moved 1 um along y at 0.1 s", key,
              model=model, plot=(key == "D"))

    write_report(app, base, probes)
    print("wrote " + os.path.relpath(os.path.join(DOCS, "validation.md"), ROOT), file=sys.stderr)


def write_report(app, base, probes):
    lines = []
    add = lines.append
    sim = {key: base[key, "simbody"] for key, _, _, _ in CASES}
    add("# Validation against the seed paper")
    add("")
    add("> Generated by `scripts/make_validation_report.py` (rotordrop " +
        built_from(list(base.values()) + [r for _, _, _, r in probes]) +
        "); do not edit by hand, rerun the script. Metrics are defined in "
        "[metrics.md](metrics.md).")
    add("")
    add("The paper (*Transient drop analysis of auxiliary bearings in fluid film/magnetic "
        "bearing supported rotor*) drops a three-mass rotor spinning at 22000 rpm onto two "
        "auxiliary bearings when both AMBs fail at 0.1 s, with the journal bearing active "
        "(case A) or lost too (cases B–E, two race-support stiffnesses Kb and dampings Cb). "
        "We run its five cases (`models/cases/*.xml`, Table 1 of the paper; the geometry the "
        "paper omits is fixed in `models/paper_rig.xml`: auxiliary clearance 0.25 mm, journal "
        "clearance 0.30 mm, shaft radius 63.5 mm) with both engines, sampled every "
        f"{float(OUTPUT_INTERVAL) * 1e6:.0f} µs.")
    add("")

    # --- claims first: they are what a reader wants.
    add("## The paper's claims and our verdicts")
    add("")
    claims = judge_claims(sim, base, probes)
    add("| # | claim (paper) | verdict |")
    add("|---|---|---|")
    for i, (claim, where, verdict, _, _) in enumerate(claims, 1):
        add(f"| {i} | {claim} ({where}) | **{verdict}** |")
    add("")
    for i, (claim, where, verdict, reason, needed) in enumerate(claims, 1):
        add(f"### {i}. {claim}")
        add("")
        add(f"*{where}.* **Verdict: {verdict}.**")
        add("")
        add(reason)
        add("")
        if needed:
            add("**What would produce it (measured):** " + needed)
            add("")

    # --- validity warnings of the paper cases (summary format 2).
    warned = [(key, engine, w) for (key, engine), r in sorted(base.items())
              for w in r.summary.get("warnings", [])]
    if warned:
        add("## Validity warnings")
        add("")
        add("What the runs of the five cases flagged as outside the model's validity range "
            "(codes in [metrics.md](metrics.md)):")
        add("")
        add("| case | engine | code | element | time [s] | message |")
        add("|---|---|---|---|---|---|")
        for key, engine, w in warned:
            add("| {} | {} | {} | {} | {} | {} |".format(key, engine, w["code"], w["element"] or "–",
                                                        fmt(w["time_s"], "{:.4f}"), w["message"]))
        add("")

    # --- metrics tables.
    add("## Metrics of the five cases")
    add("")
    add("Simbody engine; windows 0.1–0.2 s (drop) and 0.2–0.3 s (after the drop). "
        "Motion classes: no contact / bouncing / rolling at rest at the bottom / forward or "
        "backward whirl (thresholds in [metrics.md](metrics.md)); \"angle\" is the largest angle "
        "from the bottom at which the shaft touched.")
    add("")
    add("| case | contact | first contact [ms] | impacts | peak N [kN] | median impact peak [kN] | "
        "peak penetration [µm] | in contact 0.1–0.2 / 0.2–0.3 | motion 0.1–0.2 s | motion 0.2–0.3 s | "
        "angle 0.2–0.3 s [°] | settled since [s] | friction energy [J] | race spin at end [rpm] |")
    add("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for key, _, _, _ in CASES:
        r = sim[key]
        for c in r.summary["contacts"]:
            drop, after = window(c, "drop"), window(c, "after drop")
            race_spin = c["race_final_spin_rad_s"]
            add("| {} | {} | {} | {} | {} | {} | {} | {:.0f} % / {:.0f} % | {} | {} | {} | {} | {} | {} |".format(
                key, c["name"], fmt(c["first_contact_time_s"] and c["first_contact_time_s"] * 1e3),
                c["impact_count"], fmt(c["peak_normal_force_N"] / 1e3, "{:.2f}"),
                fmt(c["median_impact_peak_N"] / 1e3, "{:.2f}"),
                fmt(c["peak_penetration_m"] * 1e6), drop["contact_fraction"] * 100,
                after["contact_fraction"] * 100, motion_text(drop), motion_text(after),
                fmt(after["max_contact_angle_from_bottom_deg"], "{:.0f}"),
                fmt(c["settled_since_s"], "{:.3f}"), fmt(c["friction_energy_J"]),
                fmt(race_spin * RPM if race_spin is not None else None, "{:.0f}")))
    add("")
    add("| case | station | max \\|r\\| / c (housing) | max \\|r − r_ring\\| / c | RMS motion 0.2–0.3 s [µm] | "
        "rotor speed loss [rpm] | M1–M3 largest distance after the drop [µm] |")
    add("|---|---|---|---|---|---|---|")
    for key, _, _, _ in CASES:
        r = sim[key]
        loss = r.summary["rotor"]["speed_loss_rad_s"] * RPM
        difference = r.end_mass_difference_m() * 1e6
        for i, s in enumerate(r.summary["stations"]):
            add("| {} | {} | {} | {} | {} | {} | {} |".format(
                key, s["name"], fmt(s["max_radius_over_clearance"], "{:.2f}"),
                fmt(s["max_relative_radius_over_clearance"], "{:.2f}"),
                fmt(window(s, "after drop")["rms_motion_m"] * 1e6),
                f"{loss:.0f}" if i == 0 else "", f"{difference:.1f}" if i == 0 else ""))
    add("")

    add("### The two engines")
    add("")
    add("Both engines solve `docs/theory.md` independently (Simbody's multibody formulation vs. the "
        "paper's state-space equations with Dormand–Prince 5(4)). Per auxiliary contact:")
    add("")
    add("| case | contact | engine | impacts | peak N [kN] | first contact [ms] | motion 0.2–0.3 s | "
        "race spin at end [rpm] | steps | wall time [s] |")
    add("|---|---|---|---|---|---|---|---|---|---|")
    for key, _, _, _ in CASES:
        for engine in ENGINES:
            r = base[key, engine]
            for c in r.contacts():
                add("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2f} |".format(
                    key, c["name"], engine, c["impact_count"], fmt(c["peak_normal_force_N"] / 1e3, "{:.2f}"),
                    fmt(c["first_contact_time_s"] and c["first_contact_time_s"] * 1e3),
                    motion_text(window(c, "after drop")),
                    fmt(c["race_final_spin_rad_s"] * RPM, "{:.0f}"),
                    r.summary["run"]["steps_taken"], r.summary["run"]["wall_time_s"]))
    add("")
    add("Impact counts of a chaotic bouncing motion are not expected to agree exactly between two "
        "integrators (see claim 5: a 1 µm difference changes the motion); first contact, "
        "peak force and the motion class are, except in case D: it amplifies differences "
        "exponentially from the first bounces on and has two outcomes, bouncing and a late "
        "backward whirl ([sensitivity.md](sensitivity.md)), so two integrators at accuracy 1e-6 "
        "may end in different ones. Since the engines no longer stop at output times (their "
        "steps are bounded by the contacts, not by the 10 µs output grid), the steps taken here "
        "are those of the models' own settings; the robust metrics moved by the integration "
        "tolerance against the previous report, and the direct engine's case D now ends in the "
        "whirl outcome, with the validity warnings listed above.")
    add("")

    # --- probes.
    add("## Probe runs")
    add("")
    add("Changes to one case through `rotordrop run --set` (or a perturbation), Simbody engine "
        "unless stated. "
        "The stiffness probes are sampled every 2 µs over 0.1 s after the drop, since a stiff "
        "contact's impact lasts microseconds.")
    add("")
    add("| probe | peak N [kN] | first impact peak [kN] | median impact peak [kN] | impacts | motion 0.1–0.2 s | "
        "motion after 0.2 s | peak penetration [µm] | M1 max \\|r\\| / c | rotor speed loss [rpm] | "
        "M1–M3 distance [µm] |")
    add("|---|---|---|---|---|---|---|---|---|---|---|")
    for _, description, _, r in probes:
        if not r.ok:
            add(f"| {description} | failed: {r.error} | | | | | | | | | |")
            continue
        c = r.contact("contact1")
        windows = {w["label"]: w for w in c["windows"]}
        after = motion_text(windows["after drop"]) if "after drop" in windows else "–"
        add("| {} | {:.1f} | {:.1f} | {:.1f} | {} | {} | {} | {:.0f} | {:.1f} | {:.0f} | {:.0f} |".format(
            description, c["peak_normal_force_N"] / 1e3, c["first_impact_peak_N"] / 1e3,
            c["median_impact_peak_N"] / 1e3, c["impact_count"], motion_text(windows["drop"]), after,
            c["peak_penetration_m"] * 1e6, r.station("M1")["max_radius_over_clearance"],
            round(r.summary["rotor"]["speed_loss_rad_s"] * RPM) + 0.0, r.end_mass_difference_m() * 1e6))
    add("")

    # --- figures.
    add("## Figures")
    add("")
    add("The paper's layout: a row per station (M1, M2, M3) with the orbit before the drop, the "
        "orbit after the drop with the clearance circle (centred on the housing; the grey line is "
        "the race centre), x and y against time, and the normal contact force; the last row has "
        "race and rotor spin. Gravity points down the page (+x). Drawn by `rotordrop plot`; the "
        "gnuplot script is kept next to each figure in the results folder.")
    add("")
    for key, _, figure, description in CASES:
        path = copy_figure(sim[key], f"case_{key}")
        add(f"### Case {key} ({description}; paper {figure})")
        add("")
        if path:
            add(f"![case {key}]({path})")
            add("")
    for claim, description, key, r in probes:
        if r.ok and os.path.exists(os.path.join(r.folder, "drop_figure.png")):
            path = copy_figure(r, r.name)
            add(f"### Probe: {description}")
            add("")
            add(f"![{description}]({path})")
            add("")

    with open(os.path.join(DOCS, "validation.md"), "w") as f:
        f.write("\n".join(lines).rstrip() + "\n")


def judge_claims(sim, base, probes):
    """Each claim: (claim, where, verdict, reason, what would be needed)."""
    claims = []
    by_name = {r.name: r for _, _, _, r in probes}

    # 1. No impact with the journal bearing active.
    a = [base["A", e] for e in ENGINES]
    touched = [c["name"] for r in a for c in r.summary["contacts"] if c["touched"]]
    gaps = ", ".join("{} {:.0f} µm".format(c["name"], -c["peak_penetration_m"] * 1e6)
                     for c in sim["A"].summary["contacts"])
    claims.append((
        "No impact with the journal bearing active", "case A, Fig. 7 and conclusions",
        "reproduced" if not touched else "not reproduced",
        ("Criterion: no contact of any ring in either engine. " +
         ("No contact touches in either engine; the smallest gaps (Simbody) are " + gaps +
          ": the journal bearing's 2.17e9 N/m carries the rotor, which sags only a few µm when "
          "the AMBs fail." if not touched else "Touching: " + ", ".join(touched) + ".")),
        None))

    # 2. About 80 kN per impact.
    rows, worst = [], 0.0
    for key in "BCDE":
        for c in sim[key].contacts():
            rows.append((key, c))
            worst = max(worst, c["median_impact_peak_N"])
    peaks = max(c["peak_normal_force_N"] for _, c in rows)
    within = [abs(c["median_impact_peak_N"] - PAPER_IMPACT_FORCE_N) <= IMPACT_FORCE_TOLERANCE * PAPER_IMPACT_FORCE_N
              for _, c in rows]
    v, m_red, estimate = first_impact_estimate(sim["C"].summary, sim["C"].contact("contact1"))
    c_first = sim["C"].contact("contact1")
    kc_probes = [(n, by_name.get("probe_C_Kc" + n)) for n in ("5e9", "5e10", "5e11")]
    kc_text = ", ".join("Kc = {} N/m → {:.1f} kN".format(n, r.contact("contact1")["peak_normal_force_N"] / 1e3)
                        for n, r in kc_probes if r and r.ok)
    r511 = by_name.get("probe_C_Kc5e11")
    v2, m2, estimate_511 = (first_impact_estimate(r511.summary, r511.contact("contact1"))
                            if r511 and r511.ok else (0, 0, 0))
    whirl_probe = by_name.get("probe_C_mu0.35")
    whirl_force = ""
    if whirl_probe and whirl_probe.ok:
        wc = whirl_probe.contact("contact1")
        w = window(wc, "after drop")
        whirl_force = (" In the backward whirl of claim 3's probe (μ_d = 0.35) the force is not "
                       "\"almost constant at 80 kN\" either: over 0.2–0.3 s it averages {:.0f} kN and peaks at "
                       "{:.0f} kN; over the whole run it peaks at {:.0f} kN with a penetration of {:.1f} mm, far "
                       "beyond where a linear contact law means anything.").format(
                           w["mean_normal_force_N"] / 1e3, w["peak_normal_force_N"] / 1e3,
                           wc["peak_normal_force_N"] / 1e3, wc["peak_penetration_m"] * 1e3)
    claims.append((
        "The contact force is about 80 kN for each impact", "cases B–E, Fig. 8 and conclusions",
        "reproduced" if all(within) else "not reproduced",
        ("Criterion: the median of the per-impact peak forces of each auxiliary contact within "
         f"±{IMPACT_FORCE_TOLERANCE * 100:.0f} % of 80 kN. Measured: the largest single peak in cases B–E is "
         f"{peaks / 1e3:.1f} kN and the largest median impact peak {worst / 1e3:.2f} kN — about 30 times less. "
         "This is what the paper's own parameters give, independently of either engine: the rotor falls "
         f"freely through the clearance and strikes the race at v = √(2 g c) = {v * 1e3:.0f} mm/s; over the "
         f"contact's ~0.2 ms the station and the 2 kg race act as a reduced mass of {m_red:.2f} kg on the "
         f"contact spring, so the first impact peaks at N ≈ v √(Kc m_red) + Cc v = {estimate / 1e3:.2f} kN; "
         f"case C's first impact peaks at {c_first['first_impact_peak_N'] / 1e3:.2f} kN (Simbody) and "
         f"{base['C', 'direct'].contact('contact1')['first_impact_peak_N'] / 1e3:.2f} kN (direct).") + whirl_force,
        ("for the first impact, a contact about 1000 times stiffer. With output every 2 µs over 0.1 s after the "
         "drop, case C's largest peak is " + kc_text +
         (" (at 5e11 N/m the first impact peaks at {:.1f} kN against the estimate {:.0f} kN). 5e11 N/m is what the paper's \"5e8\" would be "
          "in N/mm; the paper's table has other unit slips (Cc printed in N/m). But even then only the first "
          "impact is that hard: the stiff contact chatters, and its median impact peak is {:.1f} kN (probe "
          "table), so \"80 kN for each impact\" needs more than a stiffer contact; we have not found what. "
          "A larger clearance helps little: the impact speed grows only with √c.").format(
              r511.contact("contact1")["first_impact_peak_N"] / 1e3 if r511 and r511.ok else 0,
              estimate_511 / 1e3,
              r511.contact("contact1")["median_impact_peak_N"] / 1e3 if r511 and r511.ok else 0))))

    # 3. Backward whirl for Kb 1e7, Cb 1000 (case C), 0.2–0.3 s.
    c_motion = {c["name"]: window(c, "after drop")["motion"] for c in sim["C"].contacts()}
    direct_motion = {c["name"]: window(c, "after drop")["motion"] for c in base["C", "direct"].contacts()}
    whirls = all(m == "backward_whirl" for m in c_motion.values())
    c1 = sim["C"].contact("contact1")
    after = window(c1, "after drop")
    swing = sim["C"].swing_frequency_Hz("M1", 0.2, 0.3)
    onset = []
    for label, names in (("kinetic friction μ_d", ["0.25", "0.3", "0.35", "0.4"]),
                         ("unbalance e_u", ["2e-5", "4e-5", "7e-5"])):
        prefix = "probe_C_mu" if label.startswith("kinetic") else "probe_C_eu"
        outcome = []
        for n in names:
            r = by_name.get(prefix + n)
            if r and r.ok:
                w = window(r.contact("contact1"), "after drop")
                outcome.append((n, w["motion"], motion_text(w), r.summary["rotor"]["speed_loss_rad_s"] * RPM))
        text = "; ".join(f"{label} = {n}: {t}" for n, _, t, _ in outcome)
        first = next((i for i, o in enumerate(outcome) if o[1] == "backward_whirl"), None)
        if first is not None:
            if first > 0:
                text += f" — the onset lies between {outcome[first - 1][0]} and {outcome[first][0]}"
            else:
                text += f" — it whirls already at {outcome[0][0]}"
            text += f", and once it whirls the rotor loses {outcome[first][3]:.0f} of its 22000 rpm"
        onset.append(text)
    whip_text = ""
    whip, whip_direct = by_name.get("probe_C_mu0.35"), by_name.get("probe_C_mu0.35_direct")
    if whip and whip.ok:
        whip_text = (" At μ_d = 0.35 M1's orbit grows to {:.0f} times the clearance (the race support, "
                     "linear and unbounded, lets it) and the rotor all but stops".format(
                         whip.station("M1")["max_radius_over_clearance"]))
        if whip_direct and whip_direct.ok:
            whip_text += ("; the direct engine gives the same: peak {:.0f} kN vs {:.0f} kN, speed loss "
                          "{:.0f} vs {:.0f} rpm").format(
                              whip_direct.contact("contact1")["peak_normal_force_N"] / 1e3,
                              whip.contact("contact1")["peak_normal_force_N"] / 1e3,
                              whip_direct.summary["rotor"]["speed_loss_rad_s"] * RPM,
                              whip.summary["rotor"]["speed_loss_rad_s"] * RPM)
        whip_text += "."
    stiff = []
    for key in "DE":
        r = by_name.get(f"probe_{key}_mu0.35")
        if r and r.ok:
            stiff.append(f"case {key}: {motion_text(window(r.contact('contact1'), 'after drop'))}")
    claims.append((
        "Backward whirl for Kb = 1e7 N/m with Cb = 1000 N s/m from 0.2 to 0.3 s", "case C, Fig. 9",
        "reproduced" if whirls else "not reproduced",
        ("Criterion: both auxiliary contacts classified backward whirl in 0.2–0.3 s (net ψ turns ≥ 1 "
         "against the spin with ≥ 20 % contact). Measured (Simbody): " +
         ", ".join(f"{n}: {m.replace('_', ' ')}" for n, m in c_motion.items()) +
         " (direct engine: " + ", ".join(f"{n}: {m.replace('_', ' ')}" for n, m in direct_motion.items()) + "). "
         f"The shaft stays on the race {after['contact_fraction'] * 100:.0f} % of the time and swings back and "
         f"forth across the bottom up to {after['max_contact_angle_from_bottom_deg']:.0f}° from it, with "
         f"{after['net_revolutions']:+.2f} net turns: a swing at {swing:.0f} Hz (zero crossings of y), the "
         f"pendulum frequency √(g/c)/2π = {math.sqrt(9.81 / c1['radial_clearance_m']) / (2 * math.pi):.0f} Hz of "
         "a body sliding in the clearance, not a whirl. The races spin up to "
         f"{c1['race_final_spin_rad_s'] * RPM:.0f} rpm, so slip, and with it the friction drive, persists."),
        ("more tangential drive. " + " ".join(s + "." for s in onset) +
         whip_text +
         " The whirl is a dry-friction whip, a runaway rather than the paper's steady 80 kN orbit (see claim 2). "
         "At μ_d = 0.35 the stiff bearings whirl too (" + "; ".join(stiff) +
         "), so in our model the stiffer support does not by itself prevent the whirl (claim 4).")))

    # 4. Kb 5e7: no backward whirl, damped out in about 0.2 s.
    parts, no_whirl, damped = [], True, True
    for key in "DE":
        r = sim[key]
        drop_time = r.summary["model"]["drop_time_s"]
        texts = []
        for c in r.contacts():
            motions = [w["motion"] for w in c["windows"]]
            no_whirl = no_whirl and "backward_whirl" not in motions
            settled = c["settled_since_s"]
            rms = window(r.station(c["station"]), "after drop")["rms_motion_m"]
            damped = damped and (settled is not None and settled - drop_time <= DAMPED_WITHIN_S and
                                 rms <= DAMPED_RMS_FRACTION * c["radial_clearance_m"])
            texts.append((c["name"], "{}; last impact at {:.3f} s, {}; RMS motion in 0.2–0.3 s {:.0f} µm "
                          "({:.0f} % of c); contact up to {:.0f}° from the bottom".format(
                              ", then ".join(motion_text(w) for w in c["windows"][1:]),
                              c["last_impact_time_s"],
                              "in contact from then on" if settled is not None else "still bouncing at the end",
                              rms * 1e6, rms / c["radial_clearance_m"] * 100,
                              window(c, "after drop")["max_contact_angle_from_bottom_deg"])))
        if len(texts) == 2 and texts[0][1] == texts[1][1]:
            parts.append(f"case {key}, {texts[0][0]} and {texts[1][0]} alike: {texts[0][1]}")
        else:
            parts.extend(f"case {key}, {name}: {text}" for name, text in texts)
    damping_text = []
    for claim, description, _, r in probes:
        if claim != "damped" or not r.ok:
            continue
        c = r.contact("contact1")
        w = window(c, "after drop")
        damping_text.append("{}: {} after 0.2 s, RMS motion {:.0f} µm, contact up to {:.0f}° from the bottom".format(
            description, motion_text(w), window(r.station("M1"), "after drop")["rms_motion_m"] * 1e6,
            w["max_contact_angle_from_bottom_deg"] or 0))
    verdict = ("reproduced" if no_whirl and damped else
               "partly reproduced: no backward whirl, but not damped out" if no_whirl else "not reproduced")
    claims.append((
        "For Kb = 5e7 N/m no backward whirl, and the motion damped out in about 0.2 s",
        "cases D and E, Figs. 10–11 and conclusions", verdict,
        (f"Criteria: no window classified backward whirl; damped out = the last impact within "
         f"{DAMPED_WITHIN_S:.2f} s of the drop with the contact closed from then on, and RMS motion in "
         f"0.2–0.3 s below {DAMPED_RMS_FRACTION * 100:.0f} % of the clearance. Measured (Simbody): " +
         "; ".join(parts) + ". No backward whirl, as the paper says; but where the impacts stop (case E) "
         "the rotor keeps swinging from side to side across the bottom of the races, and in case D it "
         "still bounces at 0.3 s."),
        ("not any of the single changes we tried — " + "; ".join(damping_text) +
         ". Only removing friction lets the rotor come to rest at the bottom: the sideways swing is "
         "started by the friction force at the impacts, and nothing in the model damps it quickly once "
         "started. We have not found the paper's damping mechanism; its Fig. 10–11 cannot be read for it.")))

    # 5. The two end masses move differently.
    differences = {key: sim[key].end_mass_difference_m() for key in "DE"}
    c_clear = sim["D"].contacts()[0]["radial_clearance_m"]
    different = all(d > DIFFERENT_MOTION_FRACTION * c_clear for d in differences.values())
    pert = [(key, by_name.get(f"probe_{key}_perturbed")) for key in "DE"]
    claims.append((
        "The two end masses M1 and M3 move differently (\"due to the randomness of the motion after the impact\")",
        "cases D and E, Fig. 10 and conclusions",
        "reproduced" if different else "not reproduced as stated; reproduced with a 1 µm perturbation",
        (f"Criterion: the largest distance between the M1 and M3 centres after the drop exceeds "
         f"{DIFFERENT_MOTION_FRACTION * 100:.0f} % of the clearance. Measured: " +
         ", ".join(f"case {k} {d * 1e6:.2f} µm" for k, d in differences.items()) +
         ". Our model is mirror-symmetric (equal end masses, races and supports; the unbalance sits on "
         "the central mass; the journal's cross-coupled terms are lost with the journal), and both engines "
         "keep the symmetry exactly, so nothing random can set the ends apart."),
        ("any asymmetry, however small, because the drop is chaotic: moving M1 by 1 µm sideways at the drop gives " +
         ", ".join("case {}: M1 and M3 up to {:.0f} µm apart ({:.1f} c)".format(
             k, r.end_mass_difference_m() * 1e6, r.end_mass_difference_m() / c_clear)
             for k, r in pert if r and r.ok) +
         " — the \"randomness\" the paper reports is this sensitivity to the initial state. Any asymmetry "
         "of the paper's own computation (round-off, integration error, an unbalance not exactly central) "
         "would act the same way; which one it had, we cannot tell.")))
    return claims


if __name__ == "__main__":
    main()
