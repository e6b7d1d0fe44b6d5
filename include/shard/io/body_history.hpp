#pragma once
// bodies.csv: the motion of each [[body]] (analysis/body_motion.hpp), one row per body per call
// (every step), for velocity-time and force-time histories of the projectile and the targets.
// Columns:
//   step,time,body,mass,x,y,z,vx,vy,vz,kinetic_energy,force_x,force_y,force_z
// (s, -, kg, m, m/s, J, N): body is the index of the [[body]] in the deck (0 for the first),
// x..z its centre of mass, vx..vz its centre-of-mass velocity, force the force of the other
// bodies on it. Numbers have 17 significant digits, so they read back exactly.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "shard/analysis/body_motion.hpp"
#include "shard/parallel/communicator.hpp"

namespace shard::io {

class BodyHistoryWriter {
public:
  static constexpr const char* header = "step,time,body,mass,x,y,z,vx,vy,vz,kinetic_energy,"
                                        "force_x,force_y,force_z";

  // Collective. Without append the file is created afresh. With append (a restart, whose rows
  // after the checkpoint are already cut off) the rows in it are kept and their contact times
  // read back into restored(), so that a continued run's contact times cover the whole run.
  // Throws std::runtime_error on every rank if rank 0 cannot open, read or write the file.
  BodyHistoryWriter(MPI_Comm comm, std::string path, std::size_t n_bodies, bool append);
  ~BodyHistoryWriter();
  BodyHistoryWriter(const BodyHistoryWriter&) = delete;
  BodyHistoryWriter& operator=(const BodyHistoryWriter&) = delete;

  // Collective: rank 0 appends the rows of `step` (at time t) and flushes them.
  void write(std::int64_t step, double t, const std::vector<analysis::BodyMotion>& bodies);

  // Every rank: the contact times of each body in the rows kept from an earlier run (none
  // touched for a fresh file).
  [[nodiscard]] const std::vector<analysis::BodyContact>& restored() const { return contacts_; }
  [[nodiscard]] const std::string& path() const { return path_; }

private:
  MPI_Comm comm_;
  int rank_ = 0;
  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<analysis::BodyContact> contacts_;
};

} // namespace shard::io
