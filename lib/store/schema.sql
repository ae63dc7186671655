-- The motion database, schema version 5 (PRAGMA user_version = 5).
-- This file is the schema of a new database; lib/store/migrations.cc takes older files
-- forward one version at a time. docs/database.md describes every column.

-- Key/value facts about the whole database:
--   descriptor_params  DescriptorParamsId() of every stored descriptor ("fd1-m128-k16-pos")
--   descriptor_m, descriptor_k, descriptor_both_signs   the same, as numbers
--   identity           16 hex digits naming the content (see docs/database.md)
--   created_at         ISO 8601 UTC time the database was created
CREATE TABLE meta (
  key   TEXT PRIMARY KEY NOT NULL,
  value TEXT NOT NULL
) WITHOUT ROWID;

CREATE TABLE motions (
  id           INTEGER PRIMARY KEY,
  uuid         TEXT NOT NULL UNIQUE,          -- 8-4-4-4-12 lower-case hex
  name         TEXT NOT NULL,                 -- "a01_s01_e01"
  action       TEXT NOT NULL,                 -- action label, "high arm wave"
  source       TEXT NOT NULL,                 -- where it was enrolled from
  fps          REAL NOT NULL,                 -- frames per second of the recording
  frame_count  INTEGER NOT NULL,              -- rows in frames for this motion
  revision     INTEGER NOT NULL DEFAULT 1,    -- +1 on every re-enrollment
  created_at   TEXT NOT NULL,                 -- ISO 8601 UTC
  content_hash TEXT NOT NULL                  -- SHA-256 (hex) of the frames, see docs
);

CREATE TABLE frames (
  motion_id       INTEGER NOT NULL REFERENCES motions(id) ON DELETE CASCADE,
  frame_index     INTEGER NOT NULL,           -- frame number in the recording
  descriptor      BLOB NOT NULL,              -- K x uint16 little-endian, UQ1.15
  skeleton        BLOB NOT NULL,              -- 15 joints x 6 float32 LE: x y z mm, u v px, confidence
  pixel_count     INTEGER NOT NULL,           -- person statistics (lib/segment PersonStats)
  min_u INTEGER NOT NULL, min_v INTEGER NOT NULL, max_u INTEGER NOT NULL, max_v INTEGER NOT NULL,
  centroid_u      REAL NOT NULL,              -- pixels
  centroid_v      REAL NOT NULL,
  median_depth_mm INTEGER NOT NULL,
  centroid_x_mm   REAL NOT NULL,
  centroid_y_mm   REAL NOT NULL,
  centroid_z_mm   REAL NOT NULL,
  live_skeleton   BLOB,                       -- NULL or as skeleton: the live skeleton (joint_model's, else morphological)
  projection      BLOB,                       -- NULL or 32 x uint16 LE, UQ1.15: side then top projection descriptors
  PRIMARY KEY (motion_id, frame_index)
) WITHOUT ROWID;

-- The learned joint estimator (lib/forest's "DCFOREST" bytes), at most one row: when
-- present, every frame's live_skeleton was made by it and the daemon's live skeleton
-- is its estimate; absent, both are the morphological skeleton.
CREATE TABLE joint_model (
  id     INTEGER PRIMARY KEY CHECK (id = 1),
  format TEXT NOT NULL,                       -- "DCFOREST 2 inference 3": bytes' version, estimator's
  sha256 TEXT NOT NULL,                       -- SHA-256 (hex) of bytes
  bytes  BLOB NOT NULL
);

PRAGMA user_version = 5;
