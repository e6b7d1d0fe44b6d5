#pragma once
// The files of a free-surface probe (docs/output-format.md):
//  <basename>_probe_<name>.csv, one row per sample, columns
//    step,time,velocity,position,displacement,sound_speed
//  (s, m/s, m, m, m/s; displacement = position - the position of the first row), numbers with
//  17 significant digits so that they read back exactly; and
//  <basename>_probe_<name>_summary.txt, the pull-back analysis as "key = value" lines.
// Both are written by rank 0 of comm alone; on a failure every rank throws std::runtime_error
// with rank 0's message, which names the file.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "shard/analysis/free_surface_probe.hpp"
#include "shard/parallel/communicator.hpp"

namespace shard::io {

class ProbeWriter {
public:
  static constexpr const char* header = "step,time,velocity,position,displacement,sound_speed";

  // Collective. Without `resume_step` the file is created afresh. With it (a restart) the rows
  // of steps up to *resume_step are kept and the others dropped, with a partial last line that
  // a killed run left; the kept rows are returned by record() on every rank.
  ProbeWriter(MPI_Comm comm, std::string path, std::optional<std::int64_t> resume_step);
  ~ProbeWriter();
  ProbeWriter(const ProbeWriter&) = delete;
  ProbeWriter& operator=(const ProbeWriter&) = delete;

  // Collective: rank 0 appends the row of `sample` and flushes it to the operating system.
  void write(const analysis::ProbeSample& sample);

  // The rows kept from an earlier run (empty for a fresh file).
  [[nodiscard]] const std::vector<analysis::ProbeSample>& record() const { return kept_; }
  [[nodiscard]] const std::string& path() const { return path_; }

private:
  MPI_Comm comm_;
  int rank_ = 0;
  std::string path_;
  std::FILE* file_ = nullptr;
  std::optional<double> reference_position_; // of the first row
  std::vector<analysis::ProbeSample> kept_;
};

// Collective: rank 0 writes `report` as "key = value" lines (format in docs/output-format.md)
// under a temporary name and renames the complete file to `path`.
void write_probe_summary(MPI_Comm comm, const std::string& path,
                         const analysis::ProbeReport& report);

} // namespace shard::io
