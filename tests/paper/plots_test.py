"""End-to-end tests of the plot and table scripts (bench/plots), run by CTest
with Debian's /usr/bin/python3.

    plots_test.py synthetic REPO          every script on a synthetic database
                                          holding every canonical experiment
                                          (tests/paper/synthetic_db.py), and on
                                          an empty one (each must skip cleanly)
    plots_test.py tiny REPO BENCH_EXE     inertigrasp-bench on
                                          bench/experiments/tiny.json, then the
                                          scripts on that real database

An image passes when the PNG and the PDF exist, are not tiny, and the PNG is
not a single colour (read back with matplotlib.image). Failures print what
was wrong and exit 1.
"""

import os
import sqlite3
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

PYTHON = sys.executable

# script -> images it must write when its experiment is present
IMAGES = {
    "quality_distributions": ["quality_histogram", "quality_violins", "quality_histogram_objects"],
    "budget_curves": ["budget_curves"],
    "first_force_closure": ["first_force_closure"],
    "first_fc_km": ["first_fc_km"],
    "quality_cpu": ["quality_cpu"],
    "closure_agreement": ["closure_agreement"],
    "metric_correlation": ["metric_correlation", "metric_time"],
    "scaling": ["scaling"],
    "obstacles": ["obstacles"],
    "refinement": ["refinement"],
}
TABLES = {"closure_agreement": ["closure_table.tex"], "metric_correlation": ["metric_table.tex"],
          "refinement": ["refinement_table.tex"], "table1": ["table1.tex", "table1.tsv"],
          "generator_table": ["generator_table.tex", "generator_table.tsv"],
          "obstacles": ["obstacles_table.tex"],
          "results": ["results.tex", "experiments.tex", "skipped.tex", "generator_tests.tex"]}
PAPER_OBJECTS = ["Horse", "Couch", "Spaceship", "Doll", "Cube"]

failures = []

# The generator comparison's tests: measures x baselines, each with these fields.
CLAIM_TESTS = [f"GenTest{m}{b}" for m in ("Small", "Full", "FirstFC") for b in ("Borst", "Surface")]
CLAIM_FIELDS = ("N", "Used", "W", "P", "HolmP", "Ratio", "RatioLow", "RatioHigh", "Better", "Worse", "Outcome")
# The ablations' tests: the full inertia method against each variant (tests/paper/synthetic_db.py ABLATION_WORLD).
ABLATION_TESTS = [f"AblTest{m}{v}" for m in ("Small", "Full", "FirstFC")
                  for v in ("BoundingBox", "RandomDirections", "Shuffled", "FinerGrid", "Jitter")]
ABLATION_NUMBERS = ["AblObjects", "AblBudget", "AblSeeds", "AblIntervalPercent", "AblVariantCount", "AblVariants", "AblTestCount", "AblFinding",
                    "AblSignificant", "AblFullBestAtSmall", "AblShuffledFirstFCRestricted", "AblJitterSeeds",
                    "AblJitterSdSmall", "AblJitterSdFull", "AblJitterCvFullPercent", "AblJitterFirstFCRange",
                    "AblJitterVariesObjects", "AblJitterFullInsideObjects"]


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message, file=sys.stderr)


def run_script(repo, script, db, out, *extra):
    path = os.path.join(repo, "bench", "plots", script + ".py")
    proc = subprocess.run([PYTHON, path, "--db", db, "--out", out, *extra], capture_output=True, text=True,
                          timeout=600)
    check(proc.returncode == 0, f"{script} exited {proc.returncode}: {proc.stderr.strip()[-800:]}")
    return proc


def check_image(out, name, context):
    png = os.path.join(out, name + ".png")
    pdf = os.path.join(out, name + ".pdf")
    for path in (png, pdf):
        if not os.path.isfile(path):
            check(False, f"{context}: {os.path.basename(path)} was not written")
            return
        check(os.path.getsize(path) > 2000, f"{context}: {os.path.basename(path)} is only "
                                            f"{os.path.getsize(path)} bytes")
    pixels = mpimg.imread(png)
    check(pixels.ndim == 3 and pixels.shape[0] > 100 and pixels.shape[1] > 100,
          f"{context}: {name}.png has shape {pixels.shape}")
    flat = pixels.reshape(-1, pixels.shape[-1])
    check(np.ptp(flat, axis=0).max() > 0.1, f"{context}: {name}.png is a single colour")
    # A figure with data has more than the frame and the text: many distinct colours.
    check(len(np.unique(flat.round(2), axis=0)) > 8, f"{context}: {name}.png has almost no distinct colours")


def check_table1(out, context, expect_ours, expect_extra=()):
    """table1.tex has every paper row verbatim, a measured row under each
    paper object in expect_ours, and a row for each object in expect_extra
    (objects not named like a paper object: their own row, or a row naming
    them under the paper object they stand in for)."""
    path = os.path.join(out, "table1.tex")
    if not os.path.isfile(path):
        check(False, f"{context}: table1.tex was not written")
        return
    text = open(path, encoding="utf-8").read()
    for obj in PAPER_OBJECTS:
        check(f"{obj} & paper & " in text, f"{context}: table1.tex lacks the paper's {obj} row")
    check("Horse & paper & 600 & -- & -- & -- & 7.41 & 17 & 0.66" in text,
          f"{context}: the paper's horse row (600 facets, 7.41 s, 17 grasps, 0.66) is not verbatim")
    blocks = {}
    current = None
    for line in text.splitlines():
        if " & paper & " in line:
            current = line.split(" & ")[0].lower()
            blocks[current] = []
        elif line.startswith(r"\midrule") or line.startswith(r"\bottomrule"):
            current = None
        elif current is not None:
            blocks[current].append(line)
    for obj in expect_ours:
        measured = [l for l in blocks.get(obj.lower(), []) if "& ours" in l and "multicolumn" not in l]
        check(bool(measured), f"{context}: table1.tex has no measured row under the paper's {obj}")
        for l in measured:
            # object, source, facets, prep., plan, CPU, total, grasps, quality, candidates; the
            # plan and CPU cells are "median [q25, q75]" over the seeds (the median alone for one).
            cells = [c.strip() for c in l.rstrip("\\ ").split("&")]
            check(all(c not in ("", "--") for c in cells[2:9]), f"{context}: incomplete Table I row: {l}")
            times = {k: [float(x) for x in cells[i].replace("[", " ").replace("]", " ").replace(",", " ").split()]
                     for k, i in (("prep", 3), ("plan", 4), ("cpu", 5), ("total", 6))}
            check(abs(times["prep"][0] + times["plan"][0] - times["total"][0]) <= 0.02 * times["total"][0] + 1e-3,
                  f"{context}: Table I total is not preprocessing + planning: {l}")
            for k in ("plan", "cpu"):
                t = times[k]
                check(len(t) == 1 or (len(t) == 3 and t[1] <= t[0] <= t[2]),
                      f"{context}: Table I {k} cell is not a median inside its interquartile range: {l}")
    for obj in expect_extra:  # its own row, or a row under the paper object it stands in for
        check(any("& ours" in l and (l.startswith(f"{obj} & ") or f"({obj})" in l) for l in text.splitlines()),
              f"{context}: table1.tex has no row for {obj}")


def macros(path):
    """{name: value} of the \\defres lines of a results.tex."""
    out = {}
    for line in open(path, encoding="utf-8"):
        if line.startswith("\\defres{"):
            name, _, value = line[len("\\defres{"):].rstrip("\n").partition("}{")
            out[name] = value[:-1]
    return out


def check_claim_worlds(repo, schema, tmp):
    """results.py on the generator comparison's "clear" world (the inertia
    generator far better on every object) must find every test significant
    after Holm's correction and say the claim is supported; on the "none"
    world (one distribution for all) no test may be, nor the claim."""
    import synthetic_db
    for world in ("clear", "none"):
        db = os.path.join(tmp, f"{world}.sqlite")
        synthetic_db.make(schema, db, generator_effect=world)
        out = os.path.join(tmp, f"{world}_out")
        run_script(repo, "results", db, out)
        m = macros(os.path.join(out, "results.tex"))
        outcomes = {t: m.get(t + "Outcome") for t in CLAIM_TESTS}
        holm = {t: m.get(t + "HolmP") for t in CLAIM_TESTS}
        if world == "clear":
            check(all(o == "inertia better" for o in outcomes.values()), f"clear: not every test says inertia "
                                                                          f"better: {outcomes} (Holm p {holm})")
            check(all(float(p) <= 0.05 for p in holm.values() if p and "$" not in p),
                  f"clear: a Holm p above alpha: {holm}")
            check(m.get("GenVerdict", "").startswith("The data support the paper's claim"),
                  f"clear: the verdict does not support the claim: {m.get('GenVerdict')}")
        else:
            check(all(o == "no significant difference" for o in outcomes.values()),
                  f"none: a test is significant without a difference: {outcomes} (Holm p {holm})")
            check(m.get("GenVerdict", "").startswith("The data do not show"),
                  f"none: the verdict claims an effect: {m.get('GenVerdict')}")
        check(m.get("GenTestCount") == "6", f"{world}: expected 6 tests, results.tex has {m.get('GenTestCount')}")


def check_ablations(m):
    """The ablation macros on the synthetic world: every test of the family,
    the shuffled order (clearly worse there) found significantly worse than
    the full method, the deterministic variants not, and the jittered
    variant's spread over its seeds measured."""
    for name in ABLATION_NUMBERS + [t + f for t in ABLATION_TESTS for f in CLAIM_FIELDS]:
        check(name in m, f"synthetic: results.tex lacks {name}")
    check(m.get("AblTestCount") == "15", f"ablations: expected 15 tests, results.tex has {m.get('AblTestCount')}")
    check(m.get("AblVariantCount") == "5", f"ablations: expected 5 variants, got {m.get('AblVariantCount')}")
    check(m.get("AblTestFullShuffledOutcome") == "full method better",
          f"ablations: the shuffled order is not found worse: {m.get('AblTestFullShuffledOutcome')}")
    check("shuffled" in m.get("AblSignificant", ""), f"ablations: AblSignificant omits shuffled: {m.get('AblSignificant')}")
    check(m.get("AblTestSmallFinerGridOutcome") == "no significant difference",
          f"ablations: the identical finer grid differs: {m.get('AblTestSmallFinerGridOutcome')}")
    check(m.get("AblFinding", "").startswith("Each ablation is summarised per object"),
          f"ablations: AblFinding reads {m.get('AblFinding')}")
    check(m.get("AblJitterSeeds") == "4", f"ablations: jitter seeds {m.get('AblJitterSeeds')}")
    check(float(m.get("AblJitterSdFull", "0")) > 0, f"ablations: no spread over seeds: {m.get('AblJitterSdFull')}")


def synthetic(repo):
    schema = os.path.join(repo, "bench", "harness", "schema.sql")
    sys.path.insert(0, os.path.join(repo, "tests", "paper"))
    import synthetic_db
    with tempfile.TemporaryDirectory() as tmp:
        db = os.path.join(tmp, "synthetic.sqlite")
        synthetic_db.make(schema, db)
        out = os.path.join(tmp, "out")
        for script, images in IMAGES.items():
            proc = run_script(repo, script, db, out)
            check("skipped" not in proc.stderr, f"synthetic: {script} skipped: {proc.stderr.strip()}")
            for image in images:
                check_image(out, image, f"synthetic {script}")
        for script in ("table1", "results", "generator_table"):
            run_script(repo, script, db, out)
        for script, tables in TABLES.items():
            for t in tables:
                check(os.path.isfile(os.path.join(out, t)) and os.path.getsize(os.path.join(out, t)) > 20,
                      f"synthetic: {script} did not write {t}")
        check_table1(out, "synthetic", expect_ours=["horse", "cube"])
        table = open(os.path.join(out, "table1.tex"), encoding="utf-8").read()
        check("skipped: file missing" in table, "synthetic: the skipped doll configuration is not listed with its reason")
        results = open(os.path.join(out, "results.tex"), encoding="utf-8").read()
        for name in ["GenAlpha", "GenSmallBudget", "GenTestCount", "GenInertiaFirstFCRestricted",
                     "GenInertiaBestAtSmall", "GenVerdict"] + [t + f for t in CLAIM_TESTS for f in CLAIM_FIELDS]:
            check("\\defres{" + name + "}" in results, f"synthetic: results.tex lacks {name}")
        check_claim_worlds(repo, schema, tmp)
        check_ablations(macros(os.path.join(out, "results.tex")))
        for name in ("GenFinding", "GenInertiaFirstFC", "ClosureFastestRate", "MetricStrongestRho",
                     "ScalingCandidateSlope", "ScalingCandidateSlopeLow", "GenPhysInertiaHeldPercent", "GenPhysVsBorstPHolm", "ObstObstacleSuccessPercent", "ObstRandomKeptPercent", "RefineImproved", "TabOneMaxSeconds",
                     # the thresholds of the committed configs, the paper's figures, the sizes
                     "TabOneDecimationMissFactor", "MetricClusterRho", "MetricEpsCmStrength", "ScalingCandidateVerdict",
                     "ScalingConstantSlopeBelow", "ObstRandomIntervalPercent", "TabOnePaperMaxQuality", "SizeTable1"):
            check("\\defres{" + name + "}" in results, f"synthetic: results.tex lacks {name}")
        # The fixture's closure table is known: li-geometric is fastest (10 us per decision vs 110 and 210).
        check("\\defres{ClosureFastest}{\\texttt{li-geometric}}" in results,
              "synthetic: results.tex does not name li-geometric the fastest closure test")
        # Budget curves are non-decreasing in the budget (best so far), per object and generator.
        rows = [l.split("\t") for l in open(os.path.join(out, "budget_curves.tsv")).read().splitlines()[1:]]
        series = {}
        for obj, gen, budget, _, mean, _, _ in rows:
            series.setdefault((obj, gen), []).append((int(budget), float(mean)))
        for key, points in series.items():
            means = [m for _, m in sorted(points)]
            check(all(b >= a - 1e-12 for a, b in zip(means, means[1:])), f"synthetic: budget curve {key} decreases")

        # generator_table.tsv against a direct query: median candidates to the
        # first FC grasp per (object, generator) over the seeds that found one
        # (empty where none did).
        conn = sqlite3.connect(db)
        direct = {}
        for obj, gen, first in conn.execute(
                "SELECT c.object_name, c.generator, r.first_force_closure_candidate FROM runs r JOIN configurations c"
                " ON c.id = r.configuration_id JOIN experiments e ON e.id = c.experiment_id"
                " WHERE e.name = 'generator_compare'"):
            direct.setdefault((obj, gen), [])
            if first is not None:
                direct[(obj, gen)].append(first + 1)
        conn.close()
        check(any(not v for v in direct.values()), "synthetic: no (object, generator) without a force-closure grasp")
        table_rows = [l.split("\t") for l in open(os.path.join(out, "generator_table.tsv")).read().splitlines()[1:]]
        check(len(table_rows) == len(direct), f"synthetic: generator_table has {len(table_rows)} rows, "
                                              f"expected {len(direct)}")
        for obj, gen, _, found, median, *_ in table_rows:
            expected = direct.get((obj, gen), [])
            check(int(found) == len(expected), f"synthetic: generator_table found count for {obj}/{gen}")
            check(median == "" if not expected else abs(float(median) - float(np.median(expected))) < 1e-9,
                  f"synthetic: generator_table median for {obj}/{gen} is {median}, expected "
                  f"{np.median(expected) if expected else 'none'}")

        # An empty database (schema only): every script skips with a message and draws nothing.
        empty = os.path.join(tmp, "empty.sqlite")
        conn = sqlite3.connect(empty)
        conn.executescript(open(schema, encoding="utf-8").read())
        conn.close()
        empty_out = os.path.join(tmp, "empty_out")
        for script in list(IMAGES) + ["table1", "generator_table"]:
            proc = run_script(repo, script, empty, empty_out)
            check("skipped" in proc.stderr, f"empty: {script} did not say it skipped: {proc.stderr.strip()}")
        run_script(repo, "results", empty, empty_out)
        drawn = [f for f in os.listdir(empty_out) if f.endswith(".png")]
        check(not drawn, f"empty: images drawn from an empty database: {drawn}")
        results = open(os.path.join(empty_out, "results.tex"), encoding="utf-8").read()
        check("\\defres{Gen" not in results, "empty: results.tex defines generator numbers without data")
        check("\\defres{Abl" not in results, "empty: results.tex defines ablation numbers without data")


def tiny(repo, bench_exe):
    config = os.path.join(repo, "bench", "experiments", "tiny.json")
    if not os.path.isfile(config):
        check(False, f"{config} does not exist")
        return
    with tempfile.TemporaryDirectory() as tmp:
        db = os.path.join(tmp, "tiny.sqlite")
        proc = subprocess.run([bench_exe, config, "--db", db, "--size", "tiny"], capture_output=True, text=True,
                              timeout=900)
        check(proc.returncode == 0, f"inertigrasp-bench exited {proc.returncode}: {proc.stderr.strip()[-800:]}")
        if proc.returncode != 0:
            return
        conn = sqlite3.connect(db)
        names = [r[0] for r in conn.execute("SELECT DISTINCT name FROM experiments")]
        counts = {t: conn.execute(f"SELECT COUNT(*) FROM {t}").fetchone()[0]
                  for t in ("runs", "candidates", "closure_decisions", "metric_values", "refinements")}
        accepted = conn.execute("SELECT COUNT(*) FROM candidates WHERE stage = 'accepted'").fetchone()[0]
        obstacle_kinds = conn.execute("SELECT COUNT(DISTINCT COALESCE(obstacle, '')) FROM configurations").fetchone()[0]
        objects = [r[0] for r in conn.execute("SELECT DISTINCT object_name FROM configurations WHERE status = 'ok'")]
        conn.close()
        check(len(names) == 1, f"tiny: expected one experiment, found {names}")
        check(counts["runs"] > 0 and counts["candidates"] > 0, f"tiny: empty database {counts}")
        check(accepted > 0, "tiny: no accepted candidate, the plots would have nothing to draw")
        name = names[0]
        out = os.path.join(tmp, "out")
        # Which plots the tiny config feeds: its data decides, and every plot
        # whose data is present must draw it.
        feeds = {"quality_distributions": accepted > 0, "budget_curves": True, "first_force_closure": True,
                 "first_fc_km": True, "quality_cpu": True,
                 "closure_agreement": counts["closure_decisions"] > 0, "metric_correlation": counts["metric_values"] > 0,
                 "scaling": True, "obstacles": obstacle_kinds >= 1, "refinement": counts["refinements"] > 0}
        for script, images in IMAGES.items():
            proc = run_script(repo, script, db, out, "--experiment", name)
            if feeds[script]:
                check("skipped" not in proc.stderr, f"tiny: {script} skipped although its data is present: "
                                                    f"{proc.stderr.strip()}")
                for image in images:
                    check_image(out, image, f"tiny {script}")
        for script in ("closure_agreement", "metric_correlation", "refinement"):
            check(feeds[script], f"tiny: the tiny config records no data for {script}")
        run_script(repo, "generator_table", db, out, "--experiment", name)
        table = open(os.path.join(out, "generator_table.tex"), encoding="utf-8").read() \
            if os.path.isfile(os.path.join(out, "generator_table.tex")) else ""
        for obj in objects:
            check(f"{obj} & " in table, f"tiny: generator_table.tex has no row for {obj}")
        run_script(repo, "table1", db, out, "--experiment", name)
        paper_named = [o for o in objects if o.lower() in {p.lower() for p in PAPER_OBJECTS}]
        check_table1(out, "tiny", expect_ours=paper_named,
                     expect_extra=[o for o in objects if o not in paper_named])


def main():
    mode, repo = sys.argv[1], sys.argv[2]
    if mode == "synthetic":
        synthetic(repo)
    elif mode == "tiny":
        tiny(repo, sys.argv[3])
    else:
        sys.exit(f"unknown mode {mode}")
    if failures:
        print(f"{len(failures)} failure(s)", file=sys.stderr)
        sys.exit(1)
    print("ok")


if __name__ == "__main__":
    main()
