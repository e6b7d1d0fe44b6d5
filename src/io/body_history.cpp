#include "shard/io/body_history.hpp"

#include <cerrno>
#include <cinttypes>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <utility>

#include "csv_log.hpp"
#include "shard/parallel/collective_error.hpp"
#include "shard/parallel/collectives.hpp"

namespace shard::io {
namespace {

constexpr int column_count = 14;

// Reads the rows of an existing file into the contact times; returns what went wrong, or "".
std::string read_contacts(const std::string& path, std::vector<analysis::BodyContact>& contacts,
                          bool& has_header) {
  std::ifstream in(path);
  if (!in)
    return std::string("cannot read: ") + std::strerror(errno);
  std::string line;
  has_header = static_cast<bool>(std::getline(in, line));
  if (!has_header)
    return {};
  if (line != BodyHistoryWriter::header)
    return "the first line is not the bodies header, so it cannot be appended to";
  std::vector<double> last(contacts.size(), 0.0);
  while (std::getline(in, line)) {
    double values[column_count];
    const char* p = line.c_str();
    for (int k = 0; k < column_count; ++k) {
      char* end = nullptr;
      values[k] = std::strtod(p, &end);
      if (end == p || (k + 1 < column_count ? *end != ',' : *end != '\0'))
        return "a row is not a bodies row: '" + line.substr(0, 80) + "'";
      p = end + 1;
    }
    const auto body = static_cast<std::size_t>(values[2]);
    if (values[2] < 0.0 || body >= contacts.size())
      return "a row names body " + std::to_string(values[2]) + " of " +
             std::to_string(contacts.size());
    const double t = values[1];
    contacts[body].observe(last[body], t, {values[11], values[12], values[13]});
    last[body] = t;
  }
  return {};
}

} // namespace

BodyHistoryWriter::BodyHistoryWriter(MPI_Comm comm, std::string path, std::size_t n_bodies,
                                     bool append)
    : comm_(comm), path_(std::move(path)), contacts_(n_bodies) {
  rank_ = parallel::rank(comm_);
  std::string error;
  if (rank_ == 0) {
    bool has_header = false;
    if (append)
      error = read_contacts(path_, contacts_, has_header);
    if (error.empty())
      error = detail::open_csv_log(path_, header, append, has_header, file_);
  }
  parallel::throw_if_rank0_failed(comm_, error, "bodies file " + path_);
  // The contact times read back reach every rank.
  std::vector<double> packed(4 * n_bodies);
  for (std::size_t b = 0; b < n_bodies; ++b) {
    const auto& c = contacts_[b];
    packed[4 * b] = c.touched ? 1.0 : 0.0;
    packed[4 * b + 1] = c.first;
    packed[4 * b + 2] = c.last;
    packed[4 * b + 3] = c.duration;
  }
  parallel::broadcast(comm_, packed);
  for (std::size_t b = 0; b < n_bodies; ++b)
    contacts_[b] = {packed[4 * b] != 0.0, packed[4 * b + 1], packed[4 * b + 2], packed[4 * b + 3]};
}

BodyHistoryWriter::~BodyHistoryWriter() {
  if (file_ != nullptr)
    std::fclose(file_);
}

void BodyHistoryWriter::write(std::int64_t step, double t,
                              const std::vector<analysis::BodyMotion>& bodies) {
  std::string error;
  if (rank_ == 0) {
    for (std::size_t b = 0; b < bodies.size() && error.empty(); ++b) {
      const auto& m = bodies[b];
      if (std::fprintf(file_,
                       "%" PRId64 ",%.17g,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                       "%.17g,%.17g,%.17g\n",
                       step, t, b, m.mass, m.centre[0], m.centre[1], m.centre[2], m.velocity[0],
                       m.velocity[1], m.velocity[2], m.kinetic_energy, m.interface_force[0],
                       m.interface_force[1], m.interface_force[2]) < 0)
        error = std::string("cannot write a row: ") + std::strerror(errno);
    }
    if (error.empty() && std::fflush(file_) != 0)
      error = std::string("cannot write a row: ") + std::strerror(errno);
  }
  parallel::throw_if_rank0_failed(comm_, error, "bodies file " + path_);
}

} // namespace shard::io
