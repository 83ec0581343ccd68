"""A SYNTHETIC results database for testing the plot scripts (test fixture
only: its numbers are random and must never be presented as results).

It is created from the harness's schema file (bench/harness/schema.sql) and
holds one experiment under each canonical config name the plots read by
default (table1, closure_compare, metric_compare, generator_compare,
scaling, obstacles, refinement), so every plot's full code path runs even
when the tiny config exercises only part of them.

    synthetic_db.py SCHEMA.sql OUT.sqlite
"""

import json
import sqlite3
import sys

import numpy as np

GENERATORS = ["inertia", "borst-random", "surface-random"]
OBJECTS = [("horse", 600), ("cube", 12)]
CLOSURES = ["li-geometric", "lp-margin", "hull-qhull"]
METRICS = ["epsilon-l1/fast", "epsilon-linf", "gm-isotropy", "cm-distance"]


def make(schema_path, out_path):
    rng = np.random.default_rng(7)
    conn = sqlite3.connect(out_path)
    with open(schema_path, encoding="utf-8") as f:
        conn.executescript(f.read())

    def experiment(name):
        cur = conn.execute(
            "INSERT INTO experiments (name, size, config_json, host, cpu, cores, compiler, build_type, git_commit,"
            " library_version, started_at, finished_at) VALUES (?, 'synthetic', '{}', 'fixture', 'fixture', 2,"
            " 'none', 'none', 'none', 'none', '', '')", (name,))
        return cur.lastrowid

    def configuration(exp, obj, facets, generator, closure="li-geometric", metric="epsilon-l1/fast", budget=200,
                      obstacle=None, refine=None, decimate_to=None, status="ok", preprocessing=None):
        params = dict(object=obj, facets=facets, generator=generator, closure=closure, metric=metric, budget=budget,
                      obstacle=obstacle, refine=refine, decimate_to=decimate_to)
        key = json.dumps(params, sort_keys=True)
        cur = conn.execute(
            "INSERT INTO configurations (experiment_id, key, object_name, object_file, longest_side, decimate_to,"
            " facets, gripper, generator, closure, metric, budget, stop_after, obstacle, refine, params_json, status,"
            " skip_reason, preprocessing_seconds) VALUES (?, ?, ?, ?, 0.12, ?, ?, 'two-finger-three-contact', ?, ?,"
            " ?, ?, NULL, ?, ?, ?, ?, ?, ?)",
            (exp, key, obj, obj + ".off", decimate_to, facets, generator, closure, metric, budget, obstacle, refine,
             key, status, None if status == "ok" else "file missing",
             preprocessing if preprocessing is not None else 1e-6 * facets + 0.001))
        return cur.lastrowid

    def run(config, seed, budget, p_fc, quality_scale, seconds_per_candidate=1e-4):
        scores = {}
        stages = []
        for idx in range(budget):
            if rng.random() < p_fc:
                scores[idx] = float(rng.gamma(2.0, quality_scale))
                stages.append((idx, "accepted", None, scores[idx]))
            else:
                stage = str(rng.choice(["generation", "collision", "closure"]))
                stages.append((idx, stage, "synthetic" if stage == "generation" else None, None))
        first = min(scores) if scores else None
        total = budget * seconds_per_candidate
        cur = conn.execute(
            "INSERT INTO runs (configuration_id, seed, threads, status, total_seconds, planning_seconds,"
            " generate_seconds, candidates, force_closure_grasps, first_force_closure_candidate, best_quality,"
            " finished_at) VALUES (?, ?, 1, 'ok', ?, ?, ?, ?, ?, ?, ?, '')",
            (config, seed, total * 1.1, total, total * 0.6, budget, len(scores), first,
             max(scores.values()) if scores else None))
        run_id = cur.lastrowid
        conn.executemany("INSERT INTO candidates (run_id, idx, stage, reason, score) VALUES (?, ?, ?, ?, ?)",
                         [(run_id, *s) for s in stages])
        return run_id, scores

    exp = experiment("table1")
    for obj, facets in OBJECTS:
        for decimate in (None, facets):
            c = configuration(exp, obj, facets * (1 if decimate else 50), "inertia", decimate_to=decimate)
            run(c, 0, 300, 0.1, 0.05)
    configuration(exp, "doll", 0, "inertia", status="skipped")

    exp = experiment("generator_compare")
    for obj, facets in OBJECTS:
        for gi, gen in enumerate(GENERATORS):
            c = configuration(exp, obj, facets, gen)
            for seed in range(4):
                run(c, seed, 200, 0.15 - 0.04 * gi, 0.05 - 0.01 * gi)

    exp = experiment("closure_compare")
    c = configuration(exp, "horse", 600, "borst-random")
    run_id, _ = run(c, 0, 100, 0.2, 0.05)
    rows = []
    for idx in range(100):
        truth = rng.random() < 0.3
        for ti, test in enumerate(CLOSURES):
            decision = int(truth if rng.random() > 0.05 * ti else not truth)
            rows.append((run_id, idx, test, decision, 1e-5 * (1 + 10 * ti) * rng.uniform(0.5, 1.5)))
    conn.executemany("INSERT INTO closure_decisions (run_id, idx, test, decision, seconds) VALUES (?, ?, ?, ?, ?)", rows)

    exp = experiment("metric_compare")
    c = configuration(exp, "horse", 600, "borst-random")
    run_id, scores = run(c, 0, 200, 0.3, 0.05)
    rows = []
    for idx, q in scores.items():
        for mi, metric in enumerate(METRICS):
            value = q * (1 + 0.3 * mi * rng.normal()) if metric != "cm-distance" else 1.0 / (q + 0.01)
            rows.append((run_id, idx, metric, None if rng.random() < 0.02 else value, 1e-5 * (mi + 1)))
    conn.executemany("INSERT INTO metric_values (run_id, idx, metric, value, seconds) VALUES (?, ?, ?, ?, ?)", rows)

    exp = experiment("scaling")
    for facets in (1000, 10000, 100000):
        for gen in ("inertia", "surface-random"):
            c = configuration(exp, "bunny", facets, gen, preprocessing=2e-6 * facets)
            run(c, 0, 50, 0.2, 0.05, seconds_per_candidate=1e-5 * np.log10(facets))

    exp = experiment("obstacles")
    for obj, facets in OBJECTS:
        for obstacle in (None, "box-near-cm"):
            c = configuration(exp, obj, facets, "inertia", obstacle=obstacle)
            for seed in range(3):
                run(c, seed, 100, 0.1 if obstacle is None else 0.03, 0.05)

    exp = experiment("refinement")
    for obj, facets in OBJECTS:
        c = configuration(exp, obj, facets, "inertia", refine="cobyla")
        run_id, scores = run(c, 0, 100, 0.2, 0.05)
        rows = [(run_id, idx, "cobyla", q, q * (1 + abs(rng.normal(0, 0.2))), int(rng.integers(10, 60)),
                 float(rng.uniform(0.001, 0.01))) for idx, q in list(scores.items())[:5]]
        conn.executemany("INSERT INTO refinements (run_id, idx, method, quality_before, quality_after, evaluations, seconds)"
                           " VALUES (?, ?, ?, ?, ?, ?, ?)", rows)
    conn.commit()
    conn.close()


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: synthetic_db.py SCHEMA.sql OUT.sqlite")
    make(sys.argv[1], sys.argv[2])
