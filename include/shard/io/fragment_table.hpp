#pragma once
// Fragment tables on disk (docs/output-format.md): the CSV of analysis::write_fragments_csv and a
// small serial HDF5 file holding the same table with the state it was found in. Both writers are
// collective over comm but only its rank 0 touches the file, which it writes under a temporary
// name in the same directory, flushes and renames when complete, so that a crash never leaves a
// partial file under the final name. On a failure every rank throws std::runtime_error with
// rank 0's message, which names the file.
#include <cstdint>
#include <string>
#include <vector>

#include "shard/analysis/fragments.hpp"
#include "shard/parallel/communicator.hpp"

namespace shard::io {

// The state a table was found in: the root attributes of the HDF5 file.
struct FragmentTableHeader {
  double time = 0.0; // s
  std::int64_t step = 0;
  std::string deck_text;
  std::string deck_overrides; // --set overrides, one per line (attribute written when any)
  double link_factor = 1.0;   // the bond definition used (analysis::FragmentOptions)
  double damage_threshold = 1.0;
};

// The CSV table (format of analysis::write_fragments_csv); rank 0's table is written.
void write_fragment_csv(MPI_Comm comm, const std::string& path,
                        const std::vector<analysis::Fragment>& fragments);

// The HDF5 table, rank 0's table and header: one row per fragment in the datasets fragment
// (int64), material (int32), mass (kg), centre_of_mass (n x 3, m), velocity (n x 3, m/s),
// particles (int64) and smallest_id (int64), each with a "unit" attribute, and the root
// attributes time (s), step, deck, link_factor and damage_threshold. Written through the POSIX
// driver, not MPI-IO.
void write_fragment_hdf5(MPI_Comm comm, const std::string& path,
                         const std::vector<analysis::Fragment>& fragments,
                         const FragmentTableHeader& header);

} // namespace shard::io
