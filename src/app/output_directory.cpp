#include "output_directory.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string_view>
#include <system_error>

#include "shard/app/simulation.hpp"
#include "shard/parallel/collectives.hpp"

namespace shard::app {

namespace fs = std::filesystem;

namespace {

bool digits(std::string_view s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

// s without `suffix` when it ends with it; `found` says whether it did.
std::string_view strip(std::string_view s, std::string_view suffix, bool& found) {
  found = s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
  return found ? s.substr(0, s.size() - suffix.size()) : s;
}

// The files of the earlier run in `dir`, by kind (regular files only); in a checkpoint directory
// of its own only the checkpoints and `latest`.
void collect(const fs::path& dir, const std::string& basename, bool checkpoints_only,
             std::vector<fs::path>& files, EarlierRun& found) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec))
      continue;
    const std::string name = entry.path().filename().string();
    const RunFile kind = classify_run_file(name, basename);
    if (checkpoints_only && kind != RunFile::checkpoint && name.substr(0, 6) != "latest")
      continue;
    switch (kind) {
    case RunFile::none:
      continue;
    case RunFile::dump:
      ++found.dumps;
      break;
    case RunFile::fragment_table:
      ++found.fragment_tables;
      break;
    case RunFile::checkpoint:
      ++found.checkpoints;
      break;
    case RunFile::record:
      if (name.substr(0, 6) == "latest") { // only when it names one of this run's checkpoints
        std::string named;
        std::getline(std::ifstream(entry.path()), named);
        if (classify_run_file(named, basename) != RunFile::checkpoint)
          continue;
      }
      ++found.records;
      break;
    }
    files.push_back(entry.path());
  }
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

} // namespace

RunFile classify_run_file(const std::string& filename, const std::string& basename) {
  bool tmp = false;
  const std::string_view name = strip(filename, ".tmp", tmp); // a write that did not finish
  if (name == basename + ".xdmf" || name == "history.csv" || name == "bodies.csv" ||
      name == "finished" || name == "latest")
    return RunFile::record;
  const std::string prefix = basename + "_";
  if (name.substr(0, prefix.size()) != prefix)
    return RunFile::none;
  const std::string_view rest = name.substr(prefix.size());
  bool h5 = false, csv = false, txt = false, fragments = false;
  const std::string_view stem_h5 = strip(rest, ".h5", h5);
  if (h5 && digits(stem_h5)) // <basename>_0003.h5
    return RunFile::dump;
  if (h5 && stem_h5.substr(0, 8) == "failure_" && digits(stem_h5.substr(8)))
    return RunFile::dump; // the state written when a run fails
  if (h5 && stem_h5.substr(0, 11) == "checkpoint_" && digits(stem_h5.substr(11)))
    return RunFile::checkpoint;
  const std::string_view stem_csv = strip(rest, ".csv", csv);
  if (csv && digits(strip(stem_csv, "_fragments", fragments)) && fragments)
    return RunFile::fragment_table; // the table beside dump 0003
  if (rest == "fragments.csv" || rest == "fragments.h5")
    return RunFile::fragment_table;
  strip(rest, ".txt", txt);
  if ((csv || txt) && rest.substr(0, 6) == "probe_")
    return RunFile::record; // a probe's record and summary
  return RunFile::none;
}

std::string EarlierRun::describe() const {
  std::vector<std::string> parts;
  if (dumps > 0)
    parts.push_back(plural(dumps, "dump", "dumps"));
  if (fragment_tables > 0)
    parts.push_back(plural(fragment_tables, "fragment table", "fragment tables"));
  if (checkpoints > 0)
    parts.push_back(plural(checkpoints, "checkpoint", "checkpoints"));
  if (records > 0)
    parts.push_back(plural(records, "other file", "other files"));
  std::string text;
  for (std::size_t k = 0; k < parts.size(); ++k)
    text += (k == 0 ? "" : k + 1 == parts.size() ? " and " : ", ") + parts[k];
  return text;
}

EarlierRun prepare_output_dir(const fs::path& dir, const fs::path& checkpoint_dir,
                              const std::string& basename, OutputMode mode,
                              const parallel::Domain& dom) {
  EarlierRun removed;
  std::string problem;
  if (dom.is_root()) {
    std::error_code ec;
    const bool earlier = fs::exists(dir / (basename + ".xdmf")) || fs::exists(dir / "history.csv");
    if (earlier && mode == OutputMode::fresh)
      problem =
          "output directory '" + dir.string() + "' holds an earlier run; use --force to replace it";
    if (problem.empty() && mode == OutputMode::force) {
      std::vector<fs::path> files;
      collect(dir, basename, false, files, removed);
      if (fs::weakly_canonical(checkpoint_dir, ec) != fs::weakly_canonical(dir, ec))
        collect(checkpoint_dir, basename, true, files, removed);
      for (const auto& f : files)
        if (!fs::remove(f, ec) && ec) {
          problem = "cannot remove '" + f.string() + "' of the earlier run: " + ec.message();
          break;
        }
    }
    if (problem.empty()) {
      fs::create_directories(dir, ec);
      if (ec)
        problem = "cannot create output directory '" + dir.string() + "': " + ec.message();
    }
  }
  // Rank 0 decides: every rank stops with its message (an input error, exit status 2).
  parallel::broadcast(dom.comm(), problem, 0);
  if (!problem.empty())
    throw InputError(problem);
  return removed;
}

} // namespace shard::app
