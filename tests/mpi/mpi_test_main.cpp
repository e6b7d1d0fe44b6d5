// GoogleTest main for tests that run under mpirun: initialises MPI, lets rank 0 print the usual
// report and the other ranks only their failures, and fails on every rank if any rank failed.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <system_error>

#include "mpi_test_support.hpp"

namespace {

std::filesystem::path scratch;

class FailurePrinter : public testing::EmptyTestEventListener {
public:
  explicit FailurePrinter(int rank) : rank_(rank) {}

  void OnTestPartResult(const testing::TestPartResult& result) override {
    if (result.failed()) {
      std::fprintf(stderr, "[rank %d] %s:%d: Failure\n%s\n", rank_,
                   result.file_name() != nullptr ? result.file_name() : "?", result.line_number(),
                   result.message());
    }
  }

private:
  int rank_;
};

// Rank 0 makes the directory; every rank learns its name.
std::filesystem::path make_scratch_dir() {
  std::string name;
  if (shard::test::world_rank() == 0) {
    std::string pattern = (std::filesystem::temp_directory_path() / "shard-mpi-test-XXXXXX");
    if (mkdtemp(pattern.data()) != nullptr) {
      name = pattern;
    }
  }
  int size = static_cast<int>(name.size());
  MPI_Bcast(&size, 1, MPI_INT, 0, MPI_COMM_WORLD);
  name.resize(static_cast<std::size_t>(size));
  MPI_Bcast(name.data(), size, MPI_CHAR, 0, MPI_COMM_WORLD);
  return name;
}

} // namespace

const std::filesystem::path& shard::test::scratch_dir() {
  return scratch;
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  testing::InitGoogleTest(&argc, argv);
  const int rank = shard::test::world_rank();
  if (rank != 0) {
    testing::TestEventListeners& listeners = testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new FailurePrinter(rank));
  }
  scratch = make_scratch_dir();
  if (scratch.empty()) {
    std::fprintf(stderr, "cannot create a scratch directory\n");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }

  const int local = RUN_ALL_TESTS();
  int global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0) {
    if (global == 0) {
      std::error_code ignored;
      std::filesystem::remove_all(scratch, ignored);
    } else {
      std::fprintf(stderr, "test files kept in %s\n", scratch.c_str());
    }
  }
  MPI_Finalize();
  return global;
}
