-- The results database of inertigrasp-bench (bench/harness/). After OMPL's
-- benchmark database: one row per experiment invocation (config name x
-- size), per configuration (one point of the config's cross product), per
-- run (configuration x seed), and per candidate the planner evaluated.
-- The plotting scripts and the paper read only this. Times in seconds
-- (steady_clock), lengths in metres, timestamps ISO 8601 UTC.
--
-- Contract with scripts/paper: columns may be added, never renamed or dropped.
-- Added beyond the contract: runs.host, runs.git_commit, runs.started_at,
-- runs.setup_seconds, runs.refine_evaluations, runs.generation_failure_reasons
-- (JSON object reason -> count), runs.cpu_seconds, runs.load_average,
-- configurations.subdivide, candidates.origin_*,
-- closure_decisions.status, refinements.improved/infeasible/stop_reason, and
-- UNIQUE(name, size) on experiments.
PRAGMA foreign_keys = ON;

CREATE TABLE IF NOT EXISTS experiments (id INTEGER PRIMARY KEY, name TEXT NOT NULL, size TEXT NOT NULL,
  config_json TEXT NOT NULL, host TEXT, cpu TEXT, cores INTEGER, compiler TEXT, build_type TEXT,
  git_commit TEXT, library_version TEXT, started_at TEXT, finished_at TEXT,
  UNIQUE(name, size));

CREATE TABLE IF NOT EXISTS configurations (id INTEGER PRIMARY KEY,
  experiment_id INTEGER NOT NULL REFERENCES experiments(id),
  key TEXT NOT NULL,            -- canonical JSON of the parameters below, UNIQUE per experiment
  object_name TEXT NOT NULL, object_file TEXT NOT NULL, longest_side REAL, decimate_to INTEGER,
  facets INTEGER,               -- after repair/decimation/subdivision
  gripper TEXT NOT NULL, generator TEXT NOT NULL, closure TEXT NOT NULL, metric TEXT NOT NULL,
  budget INTEGER NOT NULL, stop_after INTEGER, obstacle TEXT, refine TEXT, params_json TEXT NOT NULL,
  status TEXT NOT NULL,         -- 'ok' | 'skipped'
  skip_reason TEXT, preprocessing_seconds REAL,
  subdivide INTEGER,            -- subdivision steps after decimation, Loop or flat (params_json's "subdivision")
  UNIQUE(experiment_id, key));

CREATE TABLE IF NOT EXISTS runs (id INTEGER PRIMARY KEY,
  configuration_id INTEGER NOT NULL REFERENCES configurations(id),
  seed INTEGER NOT NULL, threads INTEGER NOT NULL, status TEXT NOT NULL, error TEXT,   -- 'ok' | 'error'
  total_seconds REAL, planning_seconds REAL, generate_seconds REAL, reachability_seconds REAL,
  collision_seconds REAL, closure_seconds REAL, quality_seconds REAL, refine_seconds REAL,
  candidates INTEGER, generation_failures INTEGER, rejected_reachability INTEGER, rejected_collision INTEGER,
  rejected_closure INTEGER, rejected_quality INTEGER, force_closure_grasps INTEGER,
  first_force_closure_candidate INTEGER, best_quality REAL, finished_at TEXT,
  host TEXT, git_commit TEXT, started_at TEXT, setup_seconds REAL, refine_evaluations INTEGER,
  generation_failure_reasons TEXT,
  cpu_seconds REAL,             -- process CPU time (all threads) of plan(), setup excluded
  load_average REAL,            -- the machine's 1-minute load average when the run started
  UNIQUE(configuration_id, seed));

-- Every candidate of a run, in the generator's order. origin_* regenerate it
-- (planner/grasp.hpp GraspOrigin); NULL when generation failed.
CREATE TABLE IF NOT EXISTS candidates (run_id INTEGER NOT NULL REFERENCES runs(id), idx INTEGER NOT NULL,
  stage TEXT NOT NULL,          -- 'generation' | 'reachability' | 'collision' | 'closure' | 'quality' | 'accepted'
  reason TEXT, score REAL,      -- ranking metric value when accepted
  origin_axis INTEGER, origin_tilt_x REAL, origin_tilt_y REAL, origin_roll REAL, origin_offset REAL,
  PRIMARY KEY (run_id, idx));

CREATE TABLE IF NOT EXISTS closure_decisions (run_id INTEGER NOT NULL REFERENCES runs(id), idx INTEGER NOT NULL,
  test TEXT NOT NULL,
  decision INTEGER,             -- 1 force closure, 0 not, NULL undecided
  seconds REAL NOT NULL,
  status TEXT,                  -- the test's ClosureStatus: Decided, NotApplicable, ...
  PRIMARY KEY (run_id, idx, test));

CREATE TABLE IF NOT EXISTS metric_values (run_id INTEGER NOT NULL REFERENCES runs(id), idx INTEGER NOT NULL,
  metric TEXT NOT NULL,
  value REAL,                   -- NULL when the metric could not decide
  seconds REAL NOT NULL,
  PRIMARY KEY (run_id, idx, metric));

CREATE TABLE IF NOT EXISTS refinements (run_id INTEGER NOT NULL REFERENCES runs(id), idx INTEGER NOT NULL,
  method TEXT NOT NULL,
  quality_before REAL, quality_after REAL, evaluations INTEGER, seconds REAL,
  improved INTEGER, infeasible INTEGER, stop_reason TEXT,
  PRIMARY KEY (run_id, idx));

-- `simulate.grasps` grasps of a run executed in MuJoCo (the config's
-- "simulate"; simulation/, docs/simulation.md): the best-ranked ones, or
-- with "select": "reached" the first candidates past collision, force
-- closure or not. The physical outcome of each, by candidate index. SI units.
CREATE TABLE IF NOT EXISTS physics (run_id INTEGER NOT NULL REFERENCES runs(id), idx INTEGER NOT NULL,
  success INTEGER NOT NULL,     -- 1 held through lift and shake, 0 not
  status TEXT NOT NULL,         -- 'completed' or why the trial could not run
  slip_translation REAL, slip_rotation REAL, grip_force REAL, shake_acceleration REAL, mass REAL,
  sim_seconds REAL, seconds REAL,
  PRIMARY KEY (run_id, idx));

-- The closure stress set (bench/closure_stress, docs/experiments.md): grasps
-- built on or near the force-closure boundary, not planned on an object,
-- each decided by every applicable test; lp-exact (exact rational LP) is
-- the referee. One row per (family, grasp, test).
CREATE TABLE IF NOT EXISTS stress_decisions (experiment_id INTEGER NOT NULL REFERENCES experiments(id),
  family TEXT NOT NULL, grasp INTEGER NOT NULL, contacts INTEGER NOT NULL, test TEXT NOT NULL,
  decision INTEGER,             -- 1 force closure, 0 not, NULL undecided
  known INTEGER,                -- the answer fixed by the construction (rank-deficient: 0), else NULL
  margin REAL,                  -- ClosureResult::margin: method-specific distance from the boundary
  seconds REAL NOT NULL,
  PRIMARY KEY (experiment_id, family, grasp, test));

CREATE INDEX IF NOT EXISTS candidates_stage ON candidates(run_id, stage);
