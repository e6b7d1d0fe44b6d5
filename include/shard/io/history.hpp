#pragma once
// history.csv: one line of global conserved quantities per call, for plotting and for checking
// conservation. Columns:
//   step,time,dt,n_particles,mass,momentum_x,momentum_y,momentum_z,kinetic_energy,
//   internal_energy,total_energy,energy_error
// total_energy = kinetic_energy + internal_energy; energy_error = (total - E0) / |E0| with E0
// the total_energy of the file's first row (the plain difference total - E0 when E0 is zero).
// Numbers are printed with 17 significant digits, so they read back exactly.
#include <array>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "shard/parallel/communicator.hpp"

namespace shard::io {

// Global (already reduced) values; only rank 0's are used.
struct HistoryRow {
  std::int64_t step = 0;
  double time = 0.0; // s
  double dt = 0.0;   // s
  std::int64_t n_particles = 0;
  double mass = 0.0;                // kg
  std::array<double, 3> momentum{}; // kg m/s
  double kinetic_energy = 0.0;      // J
  double internal_energy = 0.0;     // J
};

class HistoryWriter {
public:
  static constexpr const char* header =
      "step,time,dt,n_particles,mass,momentum_x,momentum_y,momentum_z,kinetic_energy,"
      "internal_energy,total_energy,energy_error";

  // Collective. Without append the file is created afresh; with append the rows already in it
  // are kept (a trailing partial line from a killed run is cut off) and its first row stays the
  // energy reference. Only rank 0 touches the file. Throws std::runtime_error on every rank if
  // rank 0 cannot open it or, when appending, if it is not a history file.
  HistoryWriter(MPI_Comm comm, std::string path, bool append);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  // Collective: rank 0 appends one row and flushes it to the operating system. Throws
  // std::runtime_error on every rank if the write fails.
  void write(const HistoryRow& row);

  [[nodiscard]] const std::string& path() const { return path_; }

private:
  MPI_Comm comm_;
  int rank_ = 0;
  std::string path_;
  std::FILE* file_ = nullptr;
  std::optional<double> reference_energy_;
};

} // namespace shard::io
