#include "shard/io/probe_file.hpp"

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "csv_log.hpp"
#include "durable_file.hpp"
#include "shard/parallel/collective_error.hpp"
#include "shard/parallel/collectives.hpp"

namespace shard::io {
namespace {

// Parses one complete row; false for a malformed one.
bool parse_row(const std::string& line, analysis::ProbeSample& s) {
  const char* p = line.c_str();
  char* end = nullptr;
  s.step = std::strtoll(p, &end, 10);
  if (end == p || *end != ',')
    return false;
  double values[5];
  for (std::size_t k = 0; k < 5; ++k) {
    if (*end != ',')
      return false;
    p = end + 1;
    values[k] = std::strtod(p, &end);
    if (end == p)
      return false;
  }
  s.time = values[0];
  s.velocity = values[1];
  s.position = values[2];
  s.sound_speed = values[4];
  return *end == '\0';
}

// Keeps the header and the complete rows of steps <= step (a partial last line, without its
// newline, is dropped); returns what went wrong, or "".
std::string keep_through(const std::string& path, std::int64_t step,
                         std::vector<analysis::ProbeSample>& kept) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return std::string("cannot read: ") + std::strerror(errno);
  std::stringstream buffer;
  buffer << in.rdbuf();
  in.close();
  const std::string text = buffer.str();
  std::string out;
  std::size_t begin = 0;
  bool header = true;
  while (begin < text.size()) {
    const std::size_t eol = text.find('\n', begin);
    if (eol == std::string::npos)
      break; // a partial line
    const std::string line = text.substr(begin, eol - begin);
    begin = eol + 1;
    if (header) {
      if (line != ProbeWriter::header)
        return "the first line is not the probe header, so it cannot be continued";
      out += line + "\n";
      header = false;
      continue;
    }
    analysis::ProbeSample s;
    if (!parse_row(line, s))
      return "a row is not a probe row: '" + line.substr(0, 80) + "'";
    if (s.step > step)
      break; // written after the checkpoint by the run that is continued
    kept.push_back(s);
    out += line + "\n";
  }
  if (header)
    out = std::string(ProbeWriter::header) + "\n";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    o << out;
    if (!o)
      return "cannot write " + tmp;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec)
    return "cannot replace the file: " + ec.message();
  return {};
}

} // namespace

ProbeWriter::ProbeWriter(MPI_Comm comm, std::string path, std::optional<std::int64_t> resume_step)
    : comm_(comm), path_(std::move(path)) {
  rank_ = parallel::rank(comm_);
  std::string error;
  bool append = false;
  if (rank_ == 0) {
    std::error_code ignored;
    if (resume_step && std::filesystem::exists(path_, ignored)) {
      error = keep_through(path_, *resume_step, kept_);
      append = true;
    }
    if (error.empty())
      error = detail::open_csv_log(path_, header, append, append, file_);
  }
  parallel::throw_if_rank0_failed(comm_, error, "probe file " + path_);
  // The kept rows reach every rank, which all analyse the same record.
  std::uint64_t n = kept_.size();
  parallel::broadcast(comm_, n);
  kept_.resize(n);
  std::vector<double> values(5 * n);
  if (rank_ == 0)
    for (std::size_t k = 0; k < n; ++k) {
      const auto& s = kept_[k];
      values[5 * k] = static_cast<double>(s.step);
      values[5 * k + 1] = s.time;
      values[5 * k + 2] = s.velocity;
      values[5 * k + 3] = s.position;
      values[5 * k + 4] = s.sound_speed;
    }
  parallel::broadcast(comm_, values);
  for (std::size_t k = 0; k < n; ++k) {
    auto& s = kept_[k];
    s.step = static_cast<std::int64_t>(values[5 * k]);
    s.time = values[5 * k + 1];
    s.velocity = values[5 * k + 2];
    s.position = values[5 * k + 3];
    s.sound_speed = values[5 * k + 4];
  }
  if (!kept_.empty())
    reference_position_ = kept_.front().position;
}

ProbeWriter::~ProbeWriter() {
  if (file_ != nullptr)
    std::fclose(file_);
}

void ProbeWriter::write(const analysis::ProbeSample& s) {
  if (!reference_position_)
    reference_position_ = s.position;
  std::string error;
  if (rank_ == 0) {
    const int written =
        std::fprintf(file_, "%" PRId64 ",%.17g,%.17g,%.17g,%.17g,%.17g\n", s.step, s.time,
                     s.velocity, s.position, s.position - *reference_position_, s.sound_speed);
    if (written < 0 || std::fflush(file_) != 0)
      error = std::string("cannot write a row: ") + std::strerror(errno);
  }
  parallel::throw_if_rank0_failed(comm_, error, "probe file " + path_);
}

void write_probe_summary(MPI_Comm comm, const std::string& path, const analysis::ProbeReport& r) {
  std::string error;
  if (parallel::rank(comm) == 0) {
    const std::string tmp = path + ".tmp";
    const auto& p = r.pullback;
    const double nan = std::nan("");
    const char* status = !r.analysed       ? "not-analysed"
                         : !p.has_peak     ? "no-peak"
                         : !p.has_pullback ? "no-pullback"
                                           : "pullback";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (f == nullptr) {
      error = "cannot open " + tmp + ": " + std::strerror(errno);
    } else {
      int ok = std::fprintf(
          f,
          "# Shard free-surface probe: the pull-back of the velocity record "
          "(docs/output-format.md)\n"
          "probe = %s\n"
          "samples = %" PRId64 "\n"
          "status = %s\n"
          "threshold = %.17g\n"
          "peak_time = %.17g\n"
          "peak_velocity = %.17g\n"
          "pullback_time = %.17g\n"
          "pullback_velocity = %.17g\n"
          "pullback = %.17g\n"
          "density = %.17g\n"
          "sound_speed = %.17g\n"
          "sound_speed_from = %s\n"
          "spall_strength = %.17g\n",
          r.name.c_str(), r.samples, status, r.threshold, p.has_peak ? p.peak_time : nan,
          p.has_peak ? p.peak_velocity : nan, p.has_pullback ? p.pullback_time : nan,
          p.has_pullback ? p.pullback_velocity : nan, p.has_pullback ? p.pullback : nan, r.density,
          r.sound_speed, r.eos_sound_speed ? "eos" : "particles",
          p.has_pullback ? r.spall_strength : nan);
      ok = std::fclose(f) == 0 && ok > 0;
      if (!ok)
        error = "cannot write " + tmp + ": " + std::strerror(errno);
      else
        error = detail::commit_file(tmp, path);
    }
  }
  parallel::throw_if_rank0_failed(comm, error, "probe summary " + path);
}

} // namespace shard::io
