#pragma once
// The MPI environment of an executable: MPI is initialised for the lifetime of the object.
#include <mpi.h>

namespace shard::parallel {

class MpiEnvironment {
public:
  MpiEnvironment(int& argc, char**& argv);
  ~MpiEnvironment(); // MPI_Finalize
  MpiEnvironment(const MpiEnvironment&) = delete;
  MpiEnvironment& operator=(const MpiEnvironment&) = delete;

  MPI_Comm world() const { return MPI_COMM_WORLD; }
  // Ends every rank of the job with `code` (for an error that not every rank may have seen).
  [[noreturn]] void abort(int code) const;
};

} // namespace shard::parallel
