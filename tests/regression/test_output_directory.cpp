// --force replaces an earlier run: before the new run writes, the files the earlier run of the
// same basename wrote (dumps, the index, histories, fragment tables, checkpoints, the finished
// marker) are removed, so that no glob of the directory mixes two runs; files that are not the
// run's stay. Without --force the run is refused. Two elastic steel boxes at rest, a few steps.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "shard/app/simulation.hpp"
#include "shard/config/deck.hpp"
#include "verification_support.hpp"

using namespace shard;
namespace fs = std::filesystem;

namespace {

std::string deck(const std::string& dir, int steps) {
  return R"([run]
title = "output directory: two steel boxes"
geometry = "3d"
end_time = 1.0e-5
max_steps = )" +
         std::to_string(steps) + R"(

[output]
dir = ")" +
         dir + R"("
basename = "boxes"
every = 1.0e-9

[checkpoint]
every_steps = 1
keep = 10

[fragments]
at_dumps = true
)" + verification::two_steel_boxes;
}

std::string run(const std::string& dir, int steps, bool force) {
  app::RunOptions opt; // with the header and summary, captured
  opt.force = force;
  testing::internal::CaptureStdout();
  try {
    app::Simulation(config::parse_deck(deck(dir, steps), "boxes.toml"), MPI_COMM_WORLD, opt).run();
  } catch (...) {
    testing::internal::GetCapturedStdout();
    throw;
  }
  return testing::internal::GetCapturedStdout();
}

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file())
      names.insert(e.path().filename().string());
  return names;
}

} // namespace

TEST(OutputDirectory, ForceReplacesTheEarlierRunAndKeepsOtherFiles) {
  std::string pattern =
      (fs::path(SHARD_TEST_OUTPUT_DIR) / "shard-output-directory-XXXXXX").string();
  char* name = pattern.data();
  ASSERT_NE(mkdtemp(name), nullptr);
  const fs::path dir = fs::path(name) / "out";
  run(dir.string(), 5, false);
  const std::set<std::string> first = files_in(dir);
  ASSERT_TRUE(first.count("boxes_0005.h5") && first.count("boxes_0005_fragments.csv"));
  ASSERT_TRUE(files_in(dir / "checkpoints").count("boxes_checkpoint_00000004.h5"));
  // Files that are not the run's: the user's, another basename's, a derived file.
  for (const char* other : {"notes.txt", "other_0003.h5", "boxes_0003_revolved.h5"})
    std::ofstream(dir / other) << "kept\n";

  EXPECT_THROW(run(dir.string(), 2, false), app::InputError);

  const std::string out = run(dir.string(), 2, true);
  // 6 dumps and their 6 tables, the final tables (csv, h5), the checkpoints of steps 1 to 4 (none
  // at the last step), and the index, the two histories, the marker and `latest`.
  EXPECT_NE(out.find("--force: removed the earlier run's 6 dumps, 8 fragment tables, "
                     "4 checkpoints and 5 other files from '" +
                     dir.string() + "'"),
            std::string::npos)
      << out;
  const std::set<std::string> second = files_in(dir);
  for (const char* gone : {"boxes_0003.h5", "boxes_0004.h5", "boxes_0005.h5",
                           "boxes_0003_fragments.csv", "boxes_0005_fragments.csv"})
    EXPECT_EQ(second.count(gone), 0u) << gone;
  for (const char* made :
       {"boxes_0000.h5", "boxes_0002.h5", "boxes_0002_fragments.csv", "boxes.xdmf", "history.csv",
        "bodies.csv", "finished", "boxes_fragments.csv", "boxes_fragments.h5"})
    EXPECT_EQ(second.count(made), 1u) << made;
  for (const char* other : {"notes.txt", "other_0003.h5", "boxes_0003_revolved.h5"})
    EXPECT_EQ(second.count(other), 1u) << other;
  const std::set<std::string> checkpoints = files_in(dir / "checkpoints");
  EXPECT_EQ(checkpoints.count("boxes_checkpoint_00000004.h5"), 0u);
  EXPECT_EQ(checkpoints.count("boxes_checkpoint_00000002.h5"), 0u);
  EXPECT_EQ(checkpoints.count("boxes_checkpoint_00000001.h5"), 1u);
  std::string latest;
  std::getline(std::ifstream(dir / "checkpoints" / "latest"), latest);
  EXPECT_EQ(latest, "boxes_checkpoint_00000001.h5");
  fs::remove_all(name);
}
