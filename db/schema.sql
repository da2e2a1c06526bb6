-- c2f trial database (docs/design.md §9).
--
-- This file is the whole migration history: each block starting with a line
-- `-- @migration N` upgrades a database from user_version N-1 to N. The blocks are
-- embedded into the c2f_db library at build time and run in order, each inside the
-- same transaction as the `PRAGMA user_version = N` that records it. Never edit a
-- released block; append a new one.
--
-- Units: lengths in millimetres (_mm), angles in degrees (_deg), times in seconds (_s).
-- Planar poses are (x_mm, y_mm, theta_deg) in the table (world) frame; end-effector poses
-- of the 4-DoF arm are (x_mm, y_mm, z_mm, r_deg). Errors are signed, final minus target
-- (estimate minus truth for localisations); theta errors are wrapped modulo the object's
-- rotational symmetry and NULL where orientation is not defined (cylinders, spheres).
-- Statuses of node transitions are the engine's names: IDLE RUNNING SUCCESS FAILURE SKIPPED.

-- @migration 1
CREATE TABLE runs (
  id          INTEGER PRIMARY KEY,
  command     TEXT    NOT NULL,            -- the command line, e.g. "c2f experiment fine"
  tree_file   TEXT,
  tree_xml    TEXT,
  scene_file  TEXT,
  scene_xml   TEXT,
  backend     TEXT    NOT NULL,            -- sim | mg400 | none
  seed        INTEGER,
  version     TEXT    NOT NULL,            -- c2f version that wrote the run
  started_at  TEXT    NOT NULL,            -- ISO 8601 UTC
  finished_at TEXT,                        -- NULL while running or after a crash
  status      TEXT    NOT NULL DEFAULT 'running'
              CHECK (status IN ('running', 'finished', 'failed', 'aborted'))
);

CREATE TABLE trials (
  id                INTEGER PRIMARY KEY,
  run_id            INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  trial_index       INTEGER NOT NULL,      -- 0-based position in the run's protocol
  method            TEXT    NOT NULL,      -- coarse | single | multi | task | ...
  object            TEXT    NOT NULL,      -- catalogue name, e.g. cuboid
  position_index    INTEGER,               -- which initial position of the protocol
  orientation_index INTEGER,               -- which initial orientation of the protocol
  seed              INTEGER,
  object_outline    TEXT,                  -- JSON [[x_mm, y_mm], ...] in the object frame
  initial_x_mm REAL, initial_y_mm REAL, initial_theta_deg REAL,
  target_x_mm  REAL, target_y_mm  REAL, target_theta_deg  REAL,
  final_x_mm   REAL, final_y_mm   REAL, final_theta_deg   REAL,
  error_x_mm   REAL, error_y_mm   REAL, error_theta_deg   REAL,
  status      TEXT NOT NULL CHECK (status IN ('success', 'failure', 'fault', 'aborted')),
  reason      TEXT NOT NULL DEFAULT '',
  sim_time_s  REAL,
  wall_time_s REAL,
  ticks       INTEGER NOT NULL DEFAULT 0,
  pushes      INTEGER NOT NULL DEFAULT 0,
  UNIQUE (run_id, trial_index)
);
CREATE INDEX trials_by_object_method ON trials(object, method);
CREATE INDEX trials_by_status ON trials(status);

-- Clustered by (trial_id, seq): appends are sequential and a trial's rows are contiguous.
CREATE TABLE transitions (
  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  seq      INTEGER NOT NULL,
  time_s   REAL    NOT NULL,
  uid      INTEGER NOT NULL,
  path     TEXT    NOT NULL,
  type     TEXT    NOT NULL,
  previous TEXT    NOT NULL,
  current  TEXT    NOT NULL,
  PRIMARY KEY (trial_id, seq)
) WITHOUT ROWID;

CREATE TABLE skill_events (
  trial_id     INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  seq          INTEGER NOT NULL,
  path         TEXT    NOT NULL,           -- the node's full path
  skill        TEXT    NOT NULL,           -- the node type, e.g. PushStage1
  stage        INTEGER,                    -- 1, 2, 3 for the pushing stages, else NULL
  start_time_s REAL    NOT NULL,
  end_time_s   REAL,                       -- NULL if the trial ended while it ran
  result       TEXT    NOT NULL CHECK (result IN ('success', 'failure', 'halted', 'fault', 'running')),
  details      TEXT    NOT NULL DEFAULT '', -- reason or JSON details
  PRIMARY KEY (trial_id, seq)
) WITHOUT ROWID;

CREATE TABLE localisations (
  trial_id       INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  seq            INTEGER NOT NULL,
  time_s         REAL    NOT NULL,
  kind           TEXT    NOT NULL CHECK (kind IN ('coarse', 'relocalise')),
  est_x_mm REAL NOT NULL, est_y_mm REAL NOT NULL, est_theta_deg REAL,
  true_x_mm REAL, true_y_mm REAL, true_theta_deg REAL,  -- NULL when no ground truth
  error_theta_deg REAL,                    -- est - true modulo symmetry; NULL if undefined
  PRIMARY KEY (trial_id, seq)
) WITHOUT ROWID;

CREATE TABLE samples (
  trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  seq      INTEGER NOT NULL,
  time_s   REAL    NOT NULL,
  ee_x_mm REAL NOT NULL, ee_y_mm REAL NOT NULL, ee_z_mm REAL NOT NULL, ee_r_deg REAL NOT NULL,
  object_x_mm REAL, object_y_mm REAL, object_theta_deg REAL,
  stage    INTEGER NOT NULL DEFAULT 0,     -- 0 none, 1..3 pushing stage
  contact_depth_mm  REAL,                  -- NULL without contact
  contact_angle_deg REAL,
  PRIMARY KEY (trial_id, seq)
) WITHOUT ROWID;

-- @migration 2
-- Views for the paper's tables. Per-trial absolute errors; aggregate with the c2f CLI
-- (`c2f db summary`) or in SQL (mean; sample variance = (Σx² − (Σx)²/n)/(n − 1)).
CREATE INDEX localisations_by_kind ON localisations(kind);

-- Table II: coarse localisation, one row per coarse estimate with a ground truth.
CREATE VIEW table2 AS
SELECT t.run_id, t.id AS trial_id, t.object,
       ABS(l.est_x_mm - l.true_x_mm) AS abs_error_x_mm,
       ABS(l.est_y_mm - l.true_y_mm) AS abs_error_y_mm,
       ABS(l.error_theta_deg)        AS abs_error_theta_deg
FROM localisations AS l JOIN trials AS t ON t.id = l.trial_id
WHERE l.kind = 'coarse' AND l.true_x_mm IS NOT NULL AND l.true_y_mm IS NOT NULL;

-- Table III: fine phase, one row per finished single- or multi-stage trial. Faults and
-- aborted trials are left out (no final pose to judge); failures count with their error.
CREATE VIEW table3 AS
SELECT t.run_id, t.id AS trial_id, t.object, t.method, t.status,
       ABS(t.error_x_mm)      AS abs_error_x_mm,
       ABS(t.error_y_mm)      AS abs_error_y_mm,
       ABS(t.error_theta_deg) AS abs_error_theta_deg
FROM trials AS t
WHERE t.method IN ('single', 'multi') AND t.status IN ('success', 'failure')
  AND t.error_x_mm IS NOT NULL AND t.error_y_mm IS NOT NULL;

-- Aggregates per run, object (and method): n, mean and sample variance.
CREATE VIEW table2_by_run AS
SELECT run_id, object, COUNT(*) AS n,
       AVG(abs_error_x_mm) AS mean_x_mm,
       (SUM(abs_error_x_mm * abs_error_x_mm) - SUM(abs_error_x_mm) * SUM(abs_error_x_mm) / COUNT(*))
         / NULLIF(COUNT(*) - 1, 0) AS var_x_mm2,
       AVG(abs_error_y_mm) AS mean_y_mm,
       (SUM(abs_error_y_mm * abs_error_y_mm) - SUM(abs_error_y_mm) * SUM(abs_error_y_mm) / COUNT(*))
         / NULLIF(COUNT(*) - 1, 0) AS var_y_mm2,
       AVG(abs_error_theta_deg) AS mean_theta_deg
FROM table2 GROUP BY run_id, object;

CREATE VIEW table3_by_run AS
SELECT run_id, object, method, COUNT(*) AS n,
       AVG(abs_error_x_mm) AS mean_x_mm,
       (SUM(abs_error_x_mm * abs_error_x_mm) - SUM(abs_error_x_mm) * SUM(abs_error_x_mm) / COUNT(*))
         / NULLIF(COUNT(*) - 1, 0) AS var_x_mm2,
       AVG(abs_error_y_mm) AS mean_y_mm,
       (SUM(abs_error_y_mm * abs_error_y_mm) - SUM(abs_error_y_mm) * SUM(abs_error_y_mm) / COUNT(*))
         / NULLIF(COUNT(*) - 1, 0) AS var_y_mm2,
       AVG(abs_error_theta_deg) AS mean_theta_deg
FROM table3 GROUP BY run_id, object, method;

-- @migration 3
-- Sharded sweeps (`c2f experiment ... --shard K/N`, `c2f db merge`; docs/cluster.md). A sweep
-- is identified by sweep_command and shard_count; its shards must agree on trees_hash,
-- scene_xml and version. NULL in runs not written by `c2f experiment`.
ALTER TABLE runs ADD COLUMN shard_index INTEGER;  -- K of --shard K/N (1-based); NULL: not sharded
ALTER TABLE runs ADD COLUMN shard_count INTEGER;  -- N; NULL: not sharded
ALTER TABLE runs ADD COLUMN sweep_command TEXT;   -- the command without --shard (runs.command has it)
ALTER TABLE runs ADD COLUMN trees_hash TEXT;      -- FNV-1a of every tree the run's methods ran

-- @migration 4
-- Per-object results (issue 14): a task that moves several objects (box_packing.xml) has one
-- trials row (object 'task', its first object's pose and errors, as before) and here one row per
-- object of the scene, in the scene's <Object> order, with its own pose, target and errors:
--   SELECT name, error_x_mm, error_y_mm, error_theta_deg, inside_box FROM trial_objects WHERE trial_id = 7;
CREATE TABLE trial_objects (
  trial_id     INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  object_index INTEGER NOT NULL,           -- 0-based, the scene's <Object> order
  name         TEXT    NOT NULL,           -- the scene's instance name
  type         TEXT    NOT NULL,           -- catalogue name
  object_outline TEXT,                     -- JSON [[x_mm, y_mm], ...] in the object frame
  initial_x_mm REAL, initial_y_mm REAL, initial_theta_deg REAL,
  target_x_mm  REAL, target_y_mm  REAL, target_theta_deg  REAL,  -- NULL: no target for it
  final_x_mm   REAL, final_y_mm   REAL, final_theta_deg   REAL,
  error_x_mm   REAL, error_y_mm   REAL, error_theta_deg   REAL,
  inside_box   INTEGER,                    -- 1 inside a box of the scene, 0 not, NULL no box
  moved_by     TEXT,                       -- the subtree (node path) whose pushes moved it most; NULL: not pushed
  PRIMARY KEY (trial_id, object_index)
) WITHOUT ROWID;
-- Which trial_objects row a sample's object pose belongs to (NULL: single-object trials before 3).
ALTER TABLE samples ADD COLUMN object_index INTEGER;

-- @migration 5
-- The simulator's realism profile in force for the run (sim/realism.hpp): 'ideal' or
-- 'realistic'; NULL for runs logged before it was recorded and for the real robot.
ALTER TABLE runs ADD COLUMN realism TEXT;

-- @migration 6
-- Table III's rows include the vision-only baseline (method 'vision', trees/vision_only.xml;
-- issue 19) beside single- and multi-stage. table3_by_run reads this view by name.
DROP VIEW IF EXISTS table3;
CREATE VIEW table3 AS
SELECT t.run_id, t.id AS trial_id, t.object, t.method, t.status,
       ABS(t.error_x_mm)      AS abs_error_x_mm,
       ABS(t.error_y_mm)      AS abs_error_y_mm,
       ABS(t.error_theta_deg) AS abs_error_theta_deg
FROM trials AS t
WHERE t.method IN ('single', 'multi', 'vision') AND t.status IN ('success', 'failure')
  AND t.error_x_mm IS NOT NULL AND t.error_y_mm IS NOT NULL;
