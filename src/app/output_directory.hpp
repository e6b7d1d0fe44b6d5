#pragma once
// The output directory of a run. A run does not write into a directory that holds an earlier run
// unless the user says so (--force); then it first removes the files the earlier run of the same
// basename wrote (dumps, index, histories, fragment tables, probe records, markers and its
// checkpoints), so that no glob of the directory mixes two runs. A restart continues its own
// run's files. Private to src/app.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "shard/parallel/domain.hpp"

namespace shard::app {

// What a file of a run's output directory is, from its name (`basename` the run's).
enum class RunFile { none, dump, fragment_table, checkpoint, record };
RunFile classify_run_file(const std::string& filename, const std::string& basename);

// The files an earlier run left, by kind.
struct EarlierRun {
  std::size_t dumps = 0, fragment_tables = 0, checkpoints = 0, records = 0;
  std::size_t total() const { return dumps + fragment_tables + checkpoints + records; }
  // "6 dumps, 2 fragment tables, 1 checkpoint and 4 other files", or "" when none.
  std::string describe() const;
};

enum class OutputMode { fresh, force, resume };

// Collective: rank 0 checks the directory and creates it; with `force` it first removes the
// earlier run's files from it and from the checkpoint directory. On a problem every rank throws
// InputError with rank 0's message. Returns (on rank 0) what was removed.
EarlierRun prepare_output_dir(const std::filesystem::path& dir,
                              const std::filesystem::path& checkpoint_dir,
                              const std::string& basename, OutputMode mode,
                              const parallel::Domain& dom);

} // namespace shard::app
