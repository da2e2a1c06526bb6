#include "db/merge.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "db/database.hpp"

namespace c2f::db {
namespace {

namespace fs = std::filesystem;

/// A run of a source database, with what the sweep checks compare.
struct SourceRun {
  std::size_t source = 0;
  std::int64_t id = 0;
  std::string command, status, scene_xml, version, trees_hash, sweep_command;
  std::optional<int> shard_index, shard_count;
  std::int64_t new_id = 0;
};

struct Source {
  std::string path;
  std::unique_ptr<Database> database;
  std::vector<SourceRun> runs;
  std::map<std::string, std::unique_ptr<Statement>> selects;  ///< by table
};

/// How the rows of one table are copied: `key` is the column that names the parent (runs or
/// trials), renumbered; `columns` are copied as they are (an INTEGER PRIMARY KEY is left out:
/// it is renumbered by SQLite).
struct TableCopy {
  std::string table, key;
  std::vector<std::string> columns;
};

std::string scene_digest(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return fmt::format("{:016x}", h);
}

std::string shard_text(const SourceRun& r) { return fmt::format("{}/{}", *r.shard_index, *r.shard_count); }

std::vector<std::string> table_columns(Database& database, const std::string& table, std::vector<std::string> skip) {
  Statement info = database.prepare(fmt::format("SELECT name, type, pk FROM pragma_table_info('{}')", table));
  std::vector<std::string> columns;
  std::vector<std::string> pk_integer;
  int pk_count = 0;
  while (info.step()) {
    const std::string name = info.column_text(0);
    if (info.column_int(2) > 0) {
      ++pk_count;
      if (info.column_text(1) == "INTEGER") pk_integer.push_back(name);
    }
    columns.push_back(name);
  }
  if (pk_count == 1 && pk_integer.size() == 1) skip.push_back(pk_integer.front());  // a rowid alias
  std::erase_if(columns, [&](const std::string& c) { return std::find(skip.begin(), skip.end(), c) != skip.end(); });
  return columns;
}

/// The tables whose foreign key names `parent`(id), except `except`, with their key column.
std::vector<TableCopy> children_of(Database& database, const std::string& parent, const std::string& except) {
  std::vector<TableCopy> children;
  Statement tables = database.prepare(
      "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name");
  while (tables.step()) {
    const std::string table = tables.column_text(0);
    if (table == except || table == parent) continue;
    Statement keys =
        database.prepare(fmt::format("SELECT \"from\" FROM pragma_foreign_key_list('{}') WHERE \"table\" = "
                                     "'{}'",
                                     table, parent));
    if (keys.step()) {
      const std::string key = keys.column_text(0);
      children.push_back({table, key, table_columns(database, table, {key})});
    }
  }
  return children;
}

class Copier {
 public:
  explicit Copier(Database& out) : out_(out) {
    runs_ = {"runs", "", table_columns(out, "runs", {"id"})};
    trials_ = {"trials", "run_id", table_columns(out, "trials", {"id", "run_id"})};
    run_children_ = children_of(out, "runs", "trials");
    trial_children_ = children_of(out, "trials", "");
  }

  /// Refuses a source whose tables do not have this build's columns.
  void check_columns(Source& source) {
    for (const TableCopy* t : {&runs_, &trials_}) {
      if (table_columns(*source.database, t->table, {"id", "run_id"}) != t->columns) {
        throw DbError(fmt::format("{}: the {} table's columns differ from this build's schema", source.path, t->table));
      }
    }
  }

  std::int64_t copy_run(Source& source, std::int64_t run_id) {
    const std::int64_t id = copy_one(source, runs_, "id", run_id, std::nullopt);
    for (const TableCopy& child : run_children_) copy_many(source, child, run_id, id);
    return id;
  }

  std::int64_t copy_trial(Source& source, std::int64_t trial_id, std::int64_t new_run_id) {
    const std::int64_t id = copy_one(source, trials_, "id", trial_id, new_run_id);
    for (const TableCopy& child : trial_children_) copy_many(source, child, trial_id, id);
    return id;
  }

 private:
  Statement& select(Source& source, const TableCopy& t, const std::string& where) {
    const std::string key = t.table + "/" + where;
    auto& slot = source.selects[key];
    if (!slot) {
      slot = std::make_unique<Statement>(source.database->prepare(
          fmt::format("SELECT {} FROM {} WHERE {} = ?1", fmt::join(t.columns, ", "), t.table, where)));
    }
    return *slot;
  }

  Statement& insert(const TableCopy& t) {
    auto& slot = inserts_[t.table];
    if (!slot) {
      std::vector<std::string> names = t.columns;
      if (!t.key.empty()) names.insert(names.begin(), t.key);
      std::vector<std::string> params;
      for (std::size_t i = 1; i <= names.size(); ++i) params.push_back(fmt::format("?{}", i));
      slot = std::make_unique<Statement>(out_.prepare(
          fmt::format("INSERT INTO {} ({}) VALUES ({})", t.table, fmt::join(names, ", "), fmt::join(params, ", "))));
    }
    return *slot;
  }

  /// Copies the rows of `t` whose `where` column is `old_key`, with t.key set to `new_key`.
  /// Returns the last inserted rowid.
  std::int64_t copy_rows(Source& source, const TableCopy& t, const std::string& where, std::int64_t old_key,
                         std::optional<std::int64_t> new_key) {
    Statement& from = select(source, t, where);
    Statement& to = insert(t);
    from.reset();
    from.bind(1, old_key);
    std::int64_t last = 0;
    while (from.step()) {
      int param = 1;
      if (new_key) to.bind(param++, *new_key);
      for (int c = 0; c < static_cast<int>(t.columns.size()); ++c) {
        sqlite3_bind_value(to.raw(), param++, sqlite3_column_value(from.raw(), c));
      }
      to.run();
      last = sqlite3_last_insert_rowid(out_.handle());
    }
    from.reset();
    return last;
  }

  std::int64_t copy_one(Source& source, const TableCopy& t, const std::string& where, std::int64_t old_id,
                        std::optional<std::int64_t> new_key) {
    const std::int64_t id = copy_rows(source, t, where, old_id, new_key);
    if (id == 0) throw DbError(fmt::format("{}: no {} row {} (changed while merging?)", source.path, t.table, old_id));
    return id;
  }

  void copy_many(Source& source, const TableCopy& t, std::int64_t old_key, std::int64_t new_key) {
    copy_rows(source, t, t.key, old_key, new_key);
  }

  Database& out_;
  TableCopy runs_, trials_;
  std::vector<TableCopy> run_children_, trial_children_;
  std::map<std::string, std::unique_ptr<Statement>> inserts_;
};

std::vector<SourceRun> read_runs(Source& source, std::size_t index) {
  Statement select = source.database->prepare(
      "SELECT id, command, status, COALESCE(scene_xml, ''), version, COALESCE(trees_hash, ''), "
      "COALESCE(sweep_command, ''), shard_index, shard_count FROM runs ORDER BY id");
  std::vector<SourceRun> runs;
  while (select.step()) {
    SourceRun r;
    r.source = index;
    r.id = select.column_int(0);
    r.command = select.column_text(1);
    r.status = select.column_text(2);
    r.scene_xml = select.column_text(3);
    r.version = select.column_text(4);
    r.trees_hash = select.column_text(5);
    r.sweep_command = select.column_text(6);
    if (!select.is_null(7) && !select.is_null(8)) {
      r.shard_index = static_cast<int>(select.column_int(7));
      r.shard_count = static_cast<int>(select.column_int(8));
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

/// The first field in which `b` is not of `a`'s sweep, or "" when it is.
std::string sweep_difference(const SourceRun& a, const SourceRun& b) {
  if (a.sweep_command != b.sweep_command) {
    return fmt::format("the command differs (`{}` vs `{}`)", a.sweep_command, b.sweep_command);
  }
  if (a.shard_count != b.shard_count)
    return fmt::format("the shard count differs ({} vs {})", *a.shard_count, *b.shard_count);
  if (a.trees_hash != b.trees_hash) return fmt::format("the trees differ (hash {} vs {})", a.trees_hash, b.trees_hash);
  if (a.scene_xml != b.scene_xml) {
    return fmt::format("the scene differs (hash {} vs {})", scene_digest(a.scene_xml), scene_digest(b.scene_xml));
  }
  if (a.version != b.version) return fmt::format("the c2f version differs ({} vs {})", a.version, b.version);
  return {};
}

/// Removes the temporary file (and its WAL and shared memory) unless released.
struct TemporaryFile {
  std::string path;
  ~TemporaryFile() {
    if (path.empty()) return;
    std::error_code ignored;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix, ignored);
  }
};

}  // namespace

MergeReport merge_databases(const std::string& out_path, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw DbError("db merge: no input database");
  std::error_code error;
  const bool out_exists = fs::exists(out_path, error);
  std::vector<Source> sources;  // OUT first when it exists
  const fs::path out_canonical = fs::weakly_canonical(out_path, error);
  std::set<fs::path> seen;
  const auto add_source = [&](const std::string& path, bool is_out) {
    const fs::path canonical = fs::weakly_canonical(path, error);
    if (!is_out && canonical == out_canonical) throw DbError(fmt::format("{}: an input is OUT itself", path));
    if (!seen.insert(canonical).second) throw DbError(fmt::format("{}: given twice", path));
    Source source;
    source.path = path;
    source.database = std::make_unique<Database>(Database::open(path, OpenMode::kReadOnly));
    source.runs = read_runs(source, sources.size());
    sources.push_back(std::move(source));
  };
  if (out_exists) add_source(out_path, true);
  for (const std::string& path : inputs) add_source(path, false);
  const std::size_t first_input = out_exists ? 1 : 0;

  // The inputs' shards: one sweep, finished, each shard once.
  const SourceRun* reference = nullptr;
  std::map<int, const SourceRun*> shard_of;
  std::vector<const SourceRun*> sweep;
  for (std::size_t s = first_input; s < sources.size(); ++s) {
    for (const SourceRun& r : sources[s].runs) {
      if (!r.shard_index) continue;
      if (reference == nullptr) reference = &r;
      if (const std::string why = sweep_difference(*reference, r); !why.empty()) {
        throw DbError(fmt::format("{}: shard {} (run {}) is not of the sweep of shard {} in {}: {}", sources[s].path,
                                  shard_text(r), r.id, shard_text(*reference), sources[reference->source].path, why));
      }
      if (r.status != "finished") {
        throw DbError(
            fmt::format("{}: shard {} (run {}) is unfinished (status {}); continue it with `{} --resume` "
                        "before merging",
                        sources[s].path, shard_text(r), r.id, r.status, r.command));
      }
      sweep.push_back(&r);
    }
  }
  std::vector<const SourceRun*> out_runs;  // OUT's runs not of the sweep
  if (out_exists) {
    for (const SourceRun& r : sources[0].runs) {
      const bool of_sweep = reference != nullptr && r.shard_index && r.sweep_command == reference->sweep_command &&
                            r.shard_count == reference->shard_count;
      if (!of_sweep) {
        out_runs.push_back(&r);
        continue;
      }
      if (const std::string why = sweep_difference(*reference, r); !why.empty()) {
        throw DbError(fmt::format("{}: shard {} (run {}) of this sweep, already in OUT, disagrees with {}: {}",
                                  out_path, shard_text(r), r.id, sources[reference->source].path, why));
      }
      sweep.push_back(&r);
    }
  }
  for (const SourceRun* r : sweep) {
    const auto [it, inserted] = shard_of.emplace(*r->shard_index, r);
    if (!inserted) {
      throw DbError(fmt::format("shard {} of `{}` is in {} (run {}) and again in {} (run {})", shard_text(*r),
                                r->sweep_command, sources[it->second->source].path, it->second->id,
                                sources[r->source].path, r->id));
    }
  }
  if (out_exists && fs::exists(out_path + "-wal", error) && fs::file_size(out_path + "-wal", error) > 0) {
    throw DbError(
        fmt::format("{}: has a write-ahead log with frames (open in another process, or not closed cleanly: "
                    "`c2f db migrate --db {}` checkpoints it); not replacing it",
                    out_path, out_path));
  }

  TemporaryFile tmp{fmt::format("{}.merge-{}.tmp", out_path, ::getpid())};
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(tmp.path + suffix, error);
  MergeReport report;
  report.out_path = out_path;
  {
    Database out = Database::open(tmp.path, OpenMode::kReadWrite);
    Copier copier(out);
    for (Source& source : sources) copier.check_columns(source);
    Transaction transaction(out);
    const auto trials_of = [&](Source& source, std::int64_t run_id) {
      std::vector<std::pair<std::int64_t, std::int64_t>> trials;  // (trial_index, id)
      Statement select = source.database->prepare("SELECT trial_index, id FROM trials WHERE run_id = ?1 ORDER BY id");
      select.bind(1, run_id);
      while (select.step()) trials.emplace_back(select.column_int(0), select.column_int(1));
      return trials;
    };
    // 1. OUT's own runs (not of the sweep) and their trials, in their order.
    if (out_exists) {
      std::map<std::int64_t, std::int64_t> run_ids;
      for (const SourceRun* r : out_runs) run_ids[r->id] = copier.copy_run(sources[0], r->id);
      Statement trials = sources[0].database->prepare("SELECT id, run_id FROM trials ORDER BY id");
      while (trials.step()) {
        const auto it = run_ids.find(trials.column_int(1));
        if (it != run_ids.end()) copier.copy_trial(sources[0], trials.column_int(0), it->second);
      }
    }
    // 2. The sweep: runs by shard, trials by trial_index across the shards.
    struct SweepTrial {
      std::int64_t index, id, new_run;
      std::size_t source;
    };
    std::vector<SweepTrial> sweep_trials;
    for (const auto& [k, r] : shard_of) {
      const std::int64_t new_run = copier.copy_run(sources[r->source], r->id);
      if (r->source >= first_input) ++report.runs_copied;
      for (const auto& [index, id] : trials_of(sources[r->source], r->id)) {
        sweep_trials.push_back({index, id, new_run, r->source});
      }
    }
    std::stable_sort(sweep_trials.begin(), sweep_trials.end(),
                     [](const SweepTrial& a, const SweepTrial& b) { return a.index < b.index; });
    for (std::size_t i = 0; i < sweep_trials.size(); ++i) {
      const SweepTrial& t = sweep_trials[i];
      if (i > 0 && sweep_trials[i - 1].index == t.index) {
        throw DbError(fmt::format("{} and {}: trial index {} is in two shards of `{}`",
                                  sources[sweep_trials[i - 1].source].path, sources[t.source].path, t.index,
                                  reference->sweep_command));
      }
      copier.copy_trial(sources[t.source], t.id, t.new_run);
      if (t.source >= first_input) ++report.trials_copied;
    }
    // 3. The inputs' runs that are not shards, each with its trials.
    for (std::size_t s = first_input; s < sources.size(); ++s) {
      for (const SourceRun& r : sources[s].runs) {
        if (r.shard_index) continue;
        const std::int64_t new_run = copier.copy_run(sources[s], r.id);
        ++report.runs_copied;
        for (const auto& [index, id] : trials_of(sources[s], r.id)) {
          copier.copy_trial(sources[s], id, new_run);
          ++report.trials_copied;
        }
      }
    }
    transaction.commit();
    const std::string integrity = out.integrity_check();
    if (integrity != "ok")
      throw DbError(fmt::format("{}: integrity check of the merged file failed: {}", tmp.path, integrity));
    if (!out.query_text("PRAGMA foreign_key_check").empty()) {
      throw DbError(fmt::format("{}: foreign key check of the merged file failed", tmp.path));
    }
    report.runs_total = std::stoll(out.query_text("SELECT count(*) FROM runs"));
    report.trials_total = std::stoll(out.query_text("SELECT count(*) FROM trials"));
  }  // closed: the WAL is checkpointed into the file and removed
  if (reference != nullptr) {
    report.sweep_command = reference->sweep_command;
    report.shard_count = *reference->shard_count;
    for (const auto& [k, r] : shard_of) report.shards.push_back(k);
  }
  reference = nullptr;
  shard_of.clear();
  sweep.clear();
  out_runs.clear();
  sources.clear();  // the readers are closed before OUT is replaced
  if (fs::exists(tmp.path + "-wal", error) && fs::file_size(tmp.path + "-wal", error) > 0) {
    throw DbError(fmt::format("{}: the merged file's write-ahead log was not checkpointed", tmp.path));
  }
  fs::rename(tmp.path, out_path, error);
  if (error) throw DbError(fmt::format("{}: cannot replace it with the merged file: {}", out_path, error.message()));
  tmp.path.clear();
  return report;
}

}  // namespace c2f::db
