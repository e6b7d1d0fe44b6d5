#include "shard/io/fragment_table.hpp"

#include <hdf5.h>

#include <array>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "durable_file.hpp"
#include "hdf5_support.hpp"
#include "shard/parallel/collective_error.hpp"
#include "shard/parallel/collectives.hpp"

namespace shard::io {
namespace {

using detail::Handle;

// Rank 0 of comm runs write(tmp_path) and gives the complete file its final name, or removes the
// temporary file on a failure, which then makes every rank throw std::runtime_error.
template <class Write> void write_atomically(MPI_Comm comm, const std::string& path, Write write) {
  const int rank = parallel::rank(comm);
  std::string problem;
  if (rank == 0) {
    const std::string tmp_path = path + ".tmp";
    try {
      write(tmp_path);
      problem = detail::commit_file(tmp_path, path);
      if (!problem.empty()) {
        problem = "cannot write fragment table " + path + ": " + problem;
      }
    } catch (const std::runtime_error& e) {
      problem = e.what();
      std::error_code ignored;
      std::filesystem::remove(tmp_path, ignored);
    }
  }
  parallel::throw_if_rank0_failed(comm, problem, "");
}

// One serial HDF5 file being written.
class TableFile {
public:
  explicit TableFile(const std::string& path) : path_(path) {
    detail::silence_hdf5();
    const Handle fapl = detail::serial_file_access();
    check(fapl.get(), "cannot set up serial file access");
    file_ = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    check(file_.get(), "cannot create the file");
  }

  void attribute(const char* name, hid_t file_type, hid_t memory_type, const void* value) {
    write_attribute(file_.get(), name, file_type, memory_type, value);
  }

  void string_attribute(const char* name, const std::string& value) {
    write_string(file_.get(), name, value);
  }

  // An (n) dataset, or (n, components) when components > 1, from row-major values.
  void dataset(const char* name, hid_t file_type, hid_t memory_type, std::size_t n, int components,
               const void* values, const char* unit) {
    const int rank = components == 1 ? 1 : 2;
    const std::array<hsize_t, 2> dims{n, static_cast<hsize_t>(components)};
    const Handle space(H5Screate_simple(rank, dims.data(), nullptr), H5Sclose);
    check(space.get(), std::string("cannot create the dataspace of '") + name + "'");
    Handle set(H5Dcreate2(file_.get(), name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               H5Dclose);
    check(set.get(), std::string("cannot create dataset '") + name + "'");
    // An empty dataset has no storage to write to.
    if (n > 0) {
      check(H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values),
            std::string("cannot write dataset '") + name + "'");
    }
    write_string(set.get(), "unit", unit);
    check(set.close() ? 0 : -1, std::string("cannot close dataset '") + name + "'");
  }

  void close() { check(file_.close() ? 0 : -1, "cannot close the file"); }

private:
  void check(std::int64_t status, const std::string& what) const {
    if (status < 0) {
      throw std::runtime_error("cannot write fragment table " + path_ + ": " +
                               detail::hdf5_failure(what));
    }
  }

  void write_attribute(hid_t object, const char* name, hid_t file_type, hid_t memory_type,
                       const void* value) {
    const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    check(space.get(), "cannot create a scalar dataspace");
    const Handle attribute(
        H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    check(attribute.get(), std::string("cannot create attribute '") + name + "'");
    check(H5Awrite(attribute.get(), memory_type, value),
          std::string("cannot write attribute '") + name + "'");
  }

  void write_string(hid_t object, const char* name, const std::string& value) {
    const Handle type = detail::vlen_utf8_type();
    check(type.get(), "cannot create a string type");
    const char* text = value.c_str();
    write_attribute(object, name, type.get(), type.get(), &text);
  }

  std::string path_;
  Handle file_;
};

// One scalar member of every fragment, in table order.
template <class T, class Member>
std::vector<T> column(const std::vector<analysis::Fragment>& fragments, Member member) {
  std::vector<T> values;
  values.reserve(fragments.size());
  for (const analysis::Fragment& f : fragments) {
    values.push_back(f.*member);
  }
  return values;
}

// One three-component member of every fragment, row-major.
std::vector<double> rows_of_three(const std::vector<analysis::Fragment>& fragments,
                                  std::array<double, 3> analysis::Fragment::*member) {
  std::vector<double> values;
  values.reserve(3 * fragments.size());
  for (const analysis::Fragment& f : fragments) {
    values.insert(values.end(), (f.*member).begin(), (f.*member).end());
  }
  return values;
}

} // namespace

void write_fragment_csv(MPI_Comm comm, const std::string& path,
                        const std::vector<analysis::Fragment>& fragments) {
  write_atomically(comm, path, [&fragments](const std::string& tmp_path) {
    analysis::write_fragments_csv(tmp_path, fragments);
  });
}

void write_fragment_hdf5(MPI_Comm comm, const std::string& path,
                         const std::vector<analysis::Fragment>& fragments,
                         const FragmentTableHeader& header) {
  write_atomically(comm, path, [&](const std::string& tmp_path) {
    using analysis::Fragment;
    const std::size_t n = fragments.size();
    const auto ids = column<std::int64_t>(fragments, &Fragment::id);
    const auto materials = column<std::int32_t>(fragments, &Fragment::material);
    const auto masses = column<double>(fragments, &Fragment::mass);
    const auto centres = rows_of_three(fragments, &Fragment::centre_of_mass);
    const auto velocities = rows_of_three(fragments, &Fragment::velocity);
    const auto spins = rows_of_three(fragments, &Fragment::angular_velocity);
    const auto particles = column<std::int64_t>(fragments, &Fragment::particles);
    const auto smallest = column<std::int64_t>(fragments, &Fragment::smallest_id);
    TableFile file(tmp_path);
    file.attribute("time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &header.time);
    file.attribute("step", H5T_STD_I64LE, H5T_NATIVE_INT64, &header.step);
    file.string_attribute("deck", header.deck_text);
    if (!header.deck_overrides.empty())
      file.string_attribute("deck_overrides", header.deck_overrides);
    file.attribute("link_factor", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &header.link_factor);
    file.attribute("damage_threshold", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &header.damage_threshold);
    file.dataset("fragment", H5T_STD_I64LE, H5T_NATIVE_INT64, n, 1, ids.data(), "1");
    file.dataset("material", H5T_STD_I32LE, H5T_NATIVE_INT32, n, 1, materials.data(), "1");
    file.dataset("mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 1, masses.data(), "kg");
    file.dataset("centre_of_mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 3, centres.data(), "m");
    file.dataset("velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 3, velocities.data(), "m/s");
    file.dataset("angular_velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 3, spins.data(),
                 "rad/s");
    file.dataset("particles", H5T_STD_I64LE, H5T_NATIVE_INT64, n, 1, particles.data(), "1");
    file.dataset("smallest_id", H5T_STD_I64LE, H5T_NATIVE_INT64, n, 1, smallest.data(), "1");
    file.close();
  });
}

} // namespace shard::io
