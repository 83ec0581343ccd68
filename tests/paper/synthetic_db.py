"""A SYNTHETIC results database for testing the plot scripts (test fixture
only: its numbers are random and must never be presented as results).

It is created from the harness's schema file (bench/harness/schema.sql) and
holds one experiment under each canonical config name the plots read by
default (table1, closure_compare, metric_compare, generator_compare,
ablations, scaling, obstacles, refinement), so every plot's full code path runs even
when the tiny config exercises only part of them.

    synthetic_db.py SCHEMA.sql OUT.sqlite [mixed|clear|none]

The optional last argument picks the generator comparison's world
(generator_world): how the inertia generator relates to the baselines.
"""

import json
import os
import sqlite3
import sys

import numpy as np

GENERATORS = ["inertia", "borst-random", "surface-random"]
OBJECTS = [("horse", 600), ("cube", 12)]
CLOSURES = ["li-geometric", "lp-margin", "hull-qhull"]
METRICS = ["epsilon-l1/fast", "epsilon-linf", "gm-isotropy", "cm-distance"]
# The generator comparison needs enough objects for its paired test across
# objects to be able to reject (two-sided exact p >= 2 / 2^n), and a spread
# of difficulty so that some runs find no force-closure grasp (censored).
GENERATOR_OBJECTS = OBJECTS + [("mug", 800), ("drill", 900), ("banana", 300), ("pitcher", 700), ("hammer", 400),
                               ("scissors", 500), ("soup_can", 200), ("cracker_box", 100)]
DIFFICULTY = [1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.1, 0.03]  # scales P(force closure), per object
ANALYSIS = {"alpha": 0.05, "small_budget": 10, "bootstrap_resamples": 500, "interval_level": 0.95}
GENERATOR_EFFECTS = ("mixed", "clear", "none")
EXPERIMENTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench", "experiments")


def config_analysis(name):
    """The "analysis" object of bench/experiments/NAME.json, so that the
    fixture's thresholds are the committed configs'."""
    with open(os.path.join(EXPERIMENTS, name + ".json"), encoding="utf-8") as f:
        return {"analysis": json.load(f)["analysis"]}
# The ablation experiment's option sets (bench/experiments/ablations.json):
# (P(force closure) factor, quality scale, random over seeds). The shuffled
# order is clearly worse on every object, so that one of its tests rejects;
# the others are close to the full method.
ABLATION_WORLD = {"full": (1.0, 0.05, False), "bounding-box": (0.95, 0.05, False),
                  "random-directions": (0.9, 0.048, True), "shuffled": (0.2, 0.02, True),
                  "finer-grid": (1.0, 0.05, False), "jitter": (1.0, 0.05, True)}


def generator_world(effect, object_index, generator):
    """(P(a candidate is force closure), quality scale, candidates) of a
    generator on an object of the generator comparison:
    - "clear": the inertia generator is far better on every object;
    - "none": every generator draws from the same distribution;
    - "mixed" (default): the inertia generator slightly better, and on the
      last object its finite sequence runs out after 120 candidates without
      a force-closure grasp (a censored run short of the budget)."""
    f = DIFFICULTY[object_index]
    baseline = (0.1 * f, 0.03, 200)
    if effect == "none":
        return baseline
    if effect == "clear":
        return (0.5, 0.1, 200) if generator == "inertia" else baseline
    if generator == "inertia" and object_index == len(DIFFICULTY) - 1:
        return (0.0, 0.05, 120)
    gi = GENERATORS.index(generator)
    return ((0.15 - 0.04 * gi) * f, 0.05 - 0.01 * gi, 200)


def make(schema_path, out_path, generator_effect="mixed"):
    if generator_effect not in GENERATOR_EFFECTS:
        raise ValueError(f"generator_effect {generator_effect} (accepted: {', '.join(GENERATOR_EFFECTS)})")
    rng = np.random.default_rng(7)
    conn = sqlite3.connect(out_path)
    with open(schema_path, encoding="utf-8") as f:
        conn.executescript(f.read())

    def experiment(name, config=None):
        cur = conn.execute(
            "INSERT INTO experiments (name, size, config_json, host, cpu, cores, compiler, build_type, git_commit,"
            " library_version, started_at, finished_at) VALUES (?, 'synthetic', ?, 'fixture', 'fixture', 2,"
            " 'none', 'none', 'none', 'none', '', '')", (name, json.dumps(config or {})))
        return cur.lastrowid

    def configuration(exp, obj, facets, generator, closure="li-geometric", metric="epsilon-l1/fast", budget=200,
                      obstacle=None, refine=None, decimate_to=None, status="ok", preprocessing=None,
                      obstacle_spec=None, options_name=None):
        params = dict(object=obj, facets=facets, generator=generator, closure=closure, metric=metric, budget=budget,
                      obstacle=obstacle_spec or obstacle, refine=refine, decimate_to=decimate_to)
        if options_name is not None:  # a named generator_options set, as the harness keys it
            params["generator_options_name"] = options_name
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

    def run(config, seed, budget, p_fc, quality_scale, seconds_per_candidate=1e-4, candidates=None, replay=None):
        """One run of `candidates` (default: budget) candidates, each force
        closure with probability p_fc; replay=(scores, stages) of an earlier
        run repeats it (a deterministic generator's seeds)."""
        candidates = budget if candidates is None else candidates
        scores, stages = replay if replay is not None else draw_candidates(candidates, p_fc, quality_scale)
        first = min(scores) if scores else None
        total = candidates * seconds_per_candidate
        # CPU time below the wall clock, as on a shared machine (quality_cpu reads it).
        cur = conn.execute(
            "INSERT INTO runs (configuration_id, seed, threads, status, total_seconds, planning_seconds,"
            " generate_seconds, candidates, force_closure_grasps, first_force_closure_candidate, best_quality,"
            " finished_at, cpu_seconds, load_average) VALUES (?, ?, 1, 'ok', ?, ?, ?, ?, ?, ?, ?, '', ?, 0.5)",
            (config, seed, total * 1.1, total, total * 0.6, candidates, len(scores), first,
             max(scores.values()) if scores else None, total * 0.9))
        run_id = cur.lastrowid
        conn.executemany("INSERT INTO candidates (run_id, idx, stage, reason, score) VALUES (?, ?, ?, ?, ?)",
                         [(run_id, *s) for s in stages])
        return run_id, scores

    def draw_candidates(candidates, p_fc, quality_scale):
        scores = {}
        stages = []
        for idx in range(candidates):
            if rng.random() < p_fc:
                scores[idx] = float(rng.gamma(2.0, quality_scale))
                stages.append((idx, "accepted", None, scores[idx]))
            else:
                stage = str(rng.choice(["generation", "collision", "closure"]))
                stages.append((idx, stage, "synthetic" if stage == "generation" else None, None))
        return scores, stages

    exp = experiment("table1", config_analysis("table1"))
    for obj, facets in OBJECTS:
        for decimate in (None, facets):
            c = configuration(exp, obj, facets * (1 if decimate else 50), "inertia", decimate_to=decimate)
            run(c, 0, 300, 0.1, 0.05)
    configuration(exp, "doll", 0, "inertia", status="skipped")

    exp = experiment("generator_compare", {"analysis": ANALYSIS})
    for oi, (obj, facets) in enumerate(GENERATOR_OBJECTS):
        for gen in GENERATORS:
            c = configuration(exp, obj, facets, gen)
            p_fc, scale, candidates = generator_world(generator_effect, oi, gen)
            # The inertia generator is deterministic: its seeds repeat one run.
            replay = draw_candidates(candidates, p_fc, scale) if gen == "inertia" else None
            for seed in range(4):
                run_id, scores = run(c, seed, 200, p_fc, scale, seconds_per_candidate=1e-4 if gen == "inertia" else 5e-5,
                                     candidates=candidates, replay=replay)
                if scores:  # the best grasp executed in simulation (the config's "simulate": {"grasps": 1})
                    best = max(scores, key=scores.get)
                    conn.execute("INSERT INTO physics (run_id, idx, success, status) VALUES (?, ?, ?, 'completed')",
                                 (run_id, best, int(rng.random() < (0.7 if gen == "inertia" else 0.5))))

    exp = experiment("ablations", {"analysis": ANALYSIS})
    for oi, (obj, facets) in enumerate(GENERATOR_OBJECTS):
        for variant, (factor, scale, random) in ABLATION_WORLD.items():
            c = configuration(exp, obj, facets, "inertia", options_name=variant)
            p_fc = 0.15 * DIFFICULTY[oi] * factor
            replay = None if random else draw_candidates(200, p_fc, scale)
            for seed in range(4):
                run(c, seed, 200, p_fc, scale, replay=replay)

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

    exp = experiment("metric_compare", config_analysis("metric_compare"))
    c = configuration(exp, "horse", 600, "borst-random")
    run_id, scores = run(c, 0, 200, 0.3, 0.05)
    rows = []
    for idx, q in scores.items():
        for mi, metric in enumerate(METRICS):
            value = q * (1 + 0.3 * mi * rng.normal()) if metric != "cm-distance" else 1.0 / (q + 0.01)
            rows.append((run_id, idx, metric, None if rng.random() < 0.02 else value, 1e-5 * (mi + 1)))
    conn.executemany("INSERT INTO metric_values (run_id, idx, metric, value, seconds) VALUES (?, ?, ?, ?, ?)", rows)

    exp = experiment("scaling", config_analysis("scaling"))
    for facets in (1000, 10000, 100000):
        for gen in ("inertia", "surface-random"):
            c = configuration(exp, "bunny", facets, gen, preprocessing=2e-6 * facets)
            run(c, 0, 50, 0.2, 0.05, seconds_per_candidate=1e-5 * np.log10(facets))

    exp = experiment("obstacles", config_analysis("obstacles"))
    for obj, facets in OBJECTS:
        for obstacle in (None, "box-near-cm", "random-boxes"):
            # The harness's params_json holds the obstacle spec as an object.
            spec = dict(name=obstacle, kind="random-box", size=[0.04, 0.04, 0.04], distance=0.005, count=3) \
                if obstacle == "random-boxes" else None
            c = configuration(exp, obj, facets, "inertia", obstacle=obstacle, obstacle_spec=spec)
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
    if len(sys.argv) not in (3, 4):
        sys.exit(f"usage: synthetic_db.py SCHEMA.sql OUT.sqlite [{'|'.join(GENERATOR_EFFECTS)}]")
    make(*sys.argv[1:])
