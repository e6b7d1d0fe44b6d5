#pragma once
// The output a Simulation writes (simulation_output.cpp): its files, writers and field list.
// Private to src/app.
#include <memory>
#include <string>
#include <vector>

#include "output_directory.hpp"
#include "shard/app/simulation.hpp"
#include "shard/io/body_history.hpp"
#include "shard/io/history.hpp"
#include "shard/io/probe_file.hpp"
#include "shard/io/xdmf.hpp"

namespace shard::app {

struct Simulation::Output {
  std::string dir, basename;
  std::unique_ptr<io::HistoryWriter> history;
  std::unique_ptr<io::BodyHistoryWriter> bodies;
  std::unique_ptr<io::XdmfSeries> xdmf;
  std::vector<std::unique_ptr<io::ProbeWriter>> probes; // in deck order
  std::vector<std::string> fields;
  int dumps = 0;
  EarlierRun replaced; // the earlier run's files --force removed (rank 0)
};

} // namespace shard::app
