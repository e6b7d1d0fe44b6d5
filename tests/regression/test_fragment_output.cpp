// Fragment output: a run that reports fragments writes <basename>_fragments.csv and .h5 at its
// end (and a table next to every dump with at_dumps), and puts the count in its summary; a run
// without damage and without [fragments] writes none. Two separate elastic steel boxes at rest
// are two fragments of known mass and centre. Run under mpirun with 1 and 2 ranks.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shard/app/simulation.hpp"
#include "shard/config/deck.hpp"
#include "shard/io/fragment_table.hpp"
#include "verification_support.hpp"

using namespace shard;
namespace fs = std::filesystem;

namespace {

constexpr double dx = 1.0e-3;      // m
constexpr double density = 7850.0; // kg/m^3
constexpr double box_mass = 64 * density * dx * dx * dx;
// The two boxes of 4 x 4 x 4 particles: [0, 4 dx] and [8 dx, 12 dx] along x, 5 spacings apart
// (no bond, no kernel overlap).
constexpr std::array<std::array<double, 3>, 2> box_centres{
    {{2 * dx, 2 * dx, 2 * dx}, {10 * dx, 2 * dx, 2 * dx}}};

std::string deck(const std::string& dir, const std::string& fragments_section) {
  return R"([run]
title = "fragment output: two steel boxes"
geometry = "3d"
end_time = 1.0e-5
max_steps = 5

[output]
dir = ")" +
         dir + R"("
every = 2.5e-8
)" + verification::two_steel_boxes +
         fragments_section;
}

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

// A fresh directory under the build directory, the same on every rank.
std::string shared_temp_dir() {
  char name[512] = {};
  if (rank() == 0) {
    const std::string pattern =
        (fs::path(SHARD_TEST_OUTPUT_DIR) / "shard-fragment-output-XXXXXX").string();
    std::strncpy(name, pattern.c_str(), sizeof name - 1);
    if (mkdtemp(name) == nullptr)
      name[0] = 0;
  }
  MPI_Bcast(name, sizeof name, MPI_CHAR, 0, MPI_COMM_WORLD);
  return name;
}

struct Result {
  std::string dir;
  config::Config cfg;
  app::RunSummary summary;
};

Result run(const std::string& fragments_section) {
  Result r;
  r.dir = shared_temp_dir();
  EXPECT_FALSE(r.dir.empty());
  r.cfg = config::parse_deck(deck(r.dir + "/out", fragments_section), "boxes.toml");
  app::RunOptions opt;
  opt.progress = false;
  opt.report = false;
  app::Simulation sim(r.cfg, MPI_COMM_WORLD, opt);
  r.summary = sim.run();
  return r;
}

std::vector<std::vector<double>> read_csv_rows(const fs::path& path, std::string& header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');)
      row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

// The rows and columns of a dataset, and its values as doubles.
struct Dataset {
  std::vector<hsize_t> dims;
  std::vector<double> values;
};

Dataset read_dataset(hid_t file, const char* name) {
  Dataset d;
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  if (set < 0)
    return d;
  const hid_t space = H5Dget_space(set);
  d.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, d.dims.data(), nullptr);
  d.values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data());
  H5Sclose(space);
  H5Dclose(set);
  return d;
}

std::string read_string_attribute(hid_t file, const char* name) {
  const hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  char* text = nullptr;
  H5Aread(attribute, type, &text);
  std::string value = text != nullptr ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(attribute);
  return value;
}

template <class T> T read_scalar_attribute(hid_t file, const char* name, hid_t memory_type) {
  T value{};
  const hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
  H5Aread(attribute, memory_type, &value);
  H5Aclose(attribute);
  return value;
}

std::vector<fs::path> fragment_files(const std::string& dir) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().filename().string().find("fragments") != std::string::npos)
      found.push_back(entry.path());
  return found;
}

} // namespace

TEST(FragmentOutput, TablesOfTwoBoxesAtTheEnd) {
  const Result r = run("\n[fragments]\nlink_factor = 1.0\n");
  EXPECT_EQ(r.summary.steps, 5);
  EXPECT_EQ(r.summary.fragments, 2);
  EXPECT_NEAR(r.summary.largest_fragment_mass, box_mass, 1e-12 * box_mass);
  EXPECT_EQ(r.summary.largest_fragment_particles, 64);
  const fs::path out = fs::path(r.dir) / "out";
  EXPECT_EQ(r.summary.fragment_table, (out / "boxes_fragments.csv").string());
  if (rank() == 0) {
    std::string header;
    const auto rows = read_csv_rows(out / "boxes_fragments.csv", header);
    EXPECT_EQ(header, "fragment,material,mass_kg,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,particles,"
                      "wx_rad_s,wy_rad_s,wz_rad_s");
    ASSERT_EQ(rows.size(), 2u);
    double worst_offset = 0.0;
    for (std::size_t k = 0; k < 2; ++k) {
      ASSERT_EQ(rows[k].size(), 13u);
      EXPECT_EQ(rows[k][0], static_cast<double>(k));
      EXPECT_EQ(rows[k][1], 0.0);
      EXPECT_NEAR(rows[k][2], box_mass, 1e-12 * box_mass);
      for (std::size_t d = 0; d < 3; ++d)
        worst_offset = std::max(worst_offset, std::abs(rows[k][3 + d] - box_centres[k][d]));
      EXPECT_EQ(rows[k][9], 64.0);
      for (std::size_t d = 0; d < 3; ++d) // boxes at rest do not spin
        EXPECT_NEAR(rows[k][10 + d], 0.0, 1e-9) << d;
    }
    std::printf("[measured] centres of mass of the two boxes after 5 steps: largest offset %.1e m "
                "from the box centres\n",
                worst_offset);
    EXPECT_LT(worst_offset, 1e-12 * dx); // at rest: round-off, measured 1.7e-18 m (2026-12)

    const fs::path h5 = out / "boxes_fragments.h5";
    ASSERT_TRUE(fs::exists(h5));
    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    for (const char* name : {"fragment", "material", "mass", "particles", "smallest_id"}) {
      const Dataset d = read_dataset(file, name);
      ASSERT_EQ(d.dims, std::vector<hsize_t>{2}) << name;
    }
    for (const char* name : {"centre_of_mass", "velocity", "angular_velocity"}) {
      const Dataset d = read_dataset(file, name);
      ASSERT_EQ(d.dims, (std::vector<hsize_t>{2, 3})) << name;
    }
    const Dataset mass = read_dataset(file, "mass");
    const Dataset centre = read_dataset(file, "centre_of_mass");
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(mass.values[k], rows[k][2]);
      for (std::size_t d = 0; d < 3; ++d)
        EXPECT_EQ(centre.values[3 * k + d], rows[k][3 + d]);
    }
    EXPECT_EQ(read_dataset(file, "smallest_id").values, (std::vector<double>{0.0, 64.0}));
    EXPECT_EQ(read_string_attribute(file, "deck"), r.cfg.deck_text);
    EXPECT_EQ(read_scalar_attribute<double>(file, "time", H5T_NATIVE_DOUBLE), r.summary.time);
    EXPECT_EQ(read_scalar_attribute<std::int64_t>(file, "step", H5T_NATIVE_INT64), 5);
    EXPECT_EQ(read_scalar_attribute<double>(file, "link_factor", H5T_NATIVE_DOUBLE), 1.0);
    EXPECT_EQ(read_scalar_attribute<double>(file, "damage_threshold", H5T_NATIVE_DOUBLE), 1.0);
    H5Fclose(file);
    // Without at_dumps only the two end-of-run tables.
    EXPECT_EQ(fragment_files(r.dir).size(), 2u);
    fs::remove_all(r.dir);
  }
}

TEST(FragmentOutput, TableAtEveryDump) {
  const Result r = run("\n[fragments]\nat_dumps = true\n");
  ASSERT_GE(r.summary.dumps, 3);
  if (rank() == 0) {
    const fs::path out = fs::path(r.dir) / "out";
    for (int k = 0; k < r.summary.dumps; ++k) {
      char stem[64];
      std::snprintf(stem, sizeof stem, "boxes_%04d", k);
      EXPECT_TRUE(fs::exists(out / (std::string(stem) + ".h5"))) << stem;
      std::string header;
      const auto rows = read_csv_rows(out / (std::string(stem) + "_fragments.csv"), header);
      EXPECT_EQ(rows.size(), 2u) << stem;
    }
    EXPECT_EQ(fragment_files(r.dir).size(), static_cast<std::size_t>(r.summary.dumps) + 2);
    fs::remove_all(r.dir);
  }
}

TEST(FragmentOutput, NoTablesWithoutDamageOrSection) {
  const Result r = run("");
  EXPECT_EQ(r.summary.fragments, -1);
  EXPECT_TRUE(r.summary.fragment_table.empty());
  if (rank() == 0) {
    EXPECT_TRUE(fs::exists(fs::path(r.dir) / "out" / "boxes_0000.h5"));
    EXPECT_TRUE(fragment_files(r.dir).empty());
    fs::remove_all(r.dir);
  }
}

TEST(FragmentOutput, EmptyTableAndFailedWrite) {
  const std::string dir = shared_temp_dir();
  ASSERT_FALSE(dir.empty());
  const std::string path = dir + "/empty_fragments.h5";
  io::write_fragment_hdf5(MPI_COMM_WORLD, path, {}, io::FragmentTableHeader{});
  if (rank() == 0) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_EQ(read_dataset(file, "mass").dims, std::vector<hsize_t>{0});
    EXPECT_EQ(read_dataset(file, "velocity").dims, (std::vector<hsize_t>{0, 3}));
    H5Fclose(file);
  }
  // Every rank learns of a failure on rank 0, and no temporary file is left behind.
  const std::string missing = dir + "/no-such-dir/boxes_fragments.csv";
  try {
    io::write_fragment_csv(MPI_COMM_WORLD, missing, {});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank() == 0) {
    EXPECT_EQ(fragment_files(dir).size(), 1u);
    fs::remove_all(dir);
  }
}
