#pragma once
// `c2f db merge OUT IN...` (docs/cluster.md): copies the runs of trial databases, with their
// trials and every row under them (transitions, skill events, localisations, samples, and the
// rows of any table whose foreign key names runs(id) or trials(id)), into OUT, renumbering ids.
//
// Sweeps. A run written by `c2f experiment --shard K/N` is shard K of the sweep identified by
// (runs.sweep_command, runs.shard_count): the experiment's command without --shard (and without
// --db, --jobs, --resume and the print options, which never change a trial) and N. A sweep's
// shards must also agree on what actually ran: runs.trees_hash (every tree after the port
// overrides), runs.scene_xml and runs.version (the c2f that ran it). In OUT a sweep's runs are
// ordered by K and its trials by trial_index, interleaving the shards, so the trials of a sweep
// merged whole are in the order of the unsharded run, and `c2f db summary` gives the unsharded
// run's numbers bit for bit. One merge gathers one sweep (plus any runs that are not shards,
// copied as they are); OUT may already hold other sweeps and runs, or other shards of this sweep.
//
// Atomic: OUT's new content is written to a temporary file beside OUT (OUT's own rows first, in
// their order; then the sweep; then the inputs' other runs), checked (integrity_check and
// foreign_key_check), and renamed over OUT. On any refusal or error OUT is untouched and the
// temporary file removed. Refused (DbError naming the file, nothing written):
//   - an input or OUT that is not a c2f database, has a newer (or older) schema, is unreadable;
//   - a file given twice, or an input that is OUT;
//   - shards of different sweeps among the inputs, or shards of the sweep that disagree on the
//     trees, the scene or the version (also against shards of the sweep already in OUT);
//   - the same shard of the sweep twice (in two inputs, twice in one, or already in OUT);
//   - an unfinished shard (status running or aborted: continue it with --resume first).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace c2f::db {

struct MergeReport {
  std::string out_path;
  std::int64_t runs_copied = 0;              ///< runs from the inputs
  std::int64_t trials_copied = 0;            ///< trials from the inputs
  std::int64_t runs_total = 0;               ///< runs in OUT afterwards
  std::int64_t trials_total = 0;             ///< trials in OUT afterwards
  std::optional<std::string> sweep_command;  ///< the inputs' sweep, if they held shards
  int shard_count = 0;
  std::vector<int> shards;  ///< the sweep's shards in OUT afterwards, ascending
};

/// Merges `inputs` into `out_path` (created if missing). Throws DbError on a refusal (see the
/// file comment) or a database error; OUT is then unchanged.
MergeReport merge_databases(const std::string& out_path, const std::vector<std::string>& inputs);

}  // namespace c2f::db
