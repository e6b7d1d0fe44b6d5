#include "shard/io/history.hpp"

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include "csv_log.hpp"
#include "shard/parallel/collective_error.hpp"
#include "shard/parallel/collectives.hpp"

namespace shard::io {
namespace {

constexpr int column_count = 12;
constexpr int total_energy_column = 10;

// Cuts the file after its last newline, dropping a row that a killed run left half-written.
std::string drop_partial_line(const std::string& path) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) {
    return error.message();
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return std::string("cannot read: ") + std::strerror(errno);
  }
  std::uintmax_t keep = size;
  std::vector<char> chunk(4096);
  while (keep > 0) {
    const std::uintmax_t length = std::min<std::uintmax_t>(keep, chunk.size());
    in.seekg(static_cast<std::streamoff>(keep - length));
    if (!in.read(chunk.data(), static_cast<std::streamsize>(length))) {
      return "cannot read the end of the file";
    }
    std::uintmax_t i = length;
    while (i > 0 && chunk[i - 1] != '\n') {
      --i;
    }
    if (i > 0) {
      keep = keep - length + i;
      break;
    }
    keep -= length;
  }
  in.close();
  if (keep != size) {
    std::filesystem::resize_file(path, keep, error);
    if (error) {
      return "cannot cut off the partial last line: " + error.message();
    }
  }
  return {};
}

// Checks the header of an existing history and reads the energy reference from its first row.
std::string read_existing(const std::string& path, std::optional<double>& reference,
                          bool& has_header) {
  std::ifstream in(path);
  if (!in) {
    return std::string("cannot read: ") + std::strerror(errno);
  }
  std::string line;
  has_header = static_cast<bool>(std::getline(in, line));
  if (!has_header) {
    return {};
  }
  if (line != HistoryWriter::header) {
    return "the first line is not the history header, so it cannot be appended to";
  }
  if (!std::getline(in, line)) {
    return {};
  }
  std::size_t begin = 0;
  for (int column = 0; column < total_energy_column; ++column) {
    begin = line.find(',', begin);
    if (begin == std::string::npos) {
      return "the first row has fewer than " + std::to_string(column_count) + " columns";
    }
    ++begin;
  }
  const char* start = line.c_str() + begin;
  char* end = nullptr;
  const double value = std::strtod(start, &end);
  if (end == start || *end != ',') {
    return "the first row's total_energy is not a number";
  }
  reference = value;
  return {};
}

} // namespace

HistoryWriter::HistoryWriter(MPI_Comm comm, std::string path, bool append)
    : comm_(comm), path_(std::move(path)) {
  rank_ = parallel::rank(comm_);
  std::string error;
  if (rank_ == 0) {
    bool has_header = false;
    std::error_code ignored;
    if (append && std::filesystem::exists(path_, ignored)) {
      error = drop_partial_line(path_);
      if (error.empty()) {
        error = read_existing(path_, reference_energy_, has_header);
      }
    }
    if (error.empty()) {
      error = detail::open_csv_log(path_, header, append, has_header, file_);
    }
  }
  parallel::throw_if_rank0_failed(comm_, error, "history file " + path_);
}

HistoryWriter::~HistoryWriter() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

void HistoryWriter::write(const HistoryRow& row) {
  std::string error;
  if (rank_ == 0) {
    const double total = row.kinetic_energy + row.internal_energy;
    if (!reference_energy_) {
      reference_energy_ = total;
    }
    const double reference = *reference_energy_;
    const double energy_error =
        reference != 0.0 ? (total - reference) / std::abs(reference) : total - reference;
    const int written = std::fprintf(
        file_,
        "%" PRId64 ",%.17g,%.17g,%" PRId64 ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
        row.step, row.time, row.dt, row.n_particles, row.mass, row.momentum[0], row.momentum[1],
        row.momentum[2], row.kinetic_energy, row.internal_energy, total, energy_error);
    if (written < 0 || std::fflush(file_) != 0) {
      error = std::string("cannot write a row: ") + std::strerror(errno);
    }
  }
  parallel::throw_if_rank0_failed(comm_, error, "history file " + path_);
}

} // namespace shard::io
