#include "shard/io/hdf5_dump.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "durable_file.hpp"
#include "hdf5_support.hpp"

namespace shard::io {
namespace {

using detail::Handle;
using detail::hdf5_error_text;
using detail::hdf5_failure;
using detail::silence_hdf5;
using detail::vlen_utf8_type;

constexpr const char* format_name = "shard-dump";
constexpr std::int64_t format_version = 1;
constexpr const char* dimensionless = "1";

// --- Collective decisions -------------------------------------------------------------------

void broadcast_string(MPI_Comm comm, std::string& text, int root) {
  unsigned long long size = text.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, root, comm);
  text.resize(size);
  std::size_t offset = 0;
  while (offset < size) {
    const int chunk = static_cast<int>(std::min<std::size_t>(size - offset, INT_MAX));
    MPI_Bcast(text.data() + offset, chunk, MPI_CHAR, root, comm);
    offset += static_cast<std::size_t>(chunk);
  }
}

// Turns per-rank outcomes into one decision: if any rank failed, every rank throws the message
// of the lowest failing rank, so all ranks leave the collective code at the same point.
class Collective {
public:
  Collective(MPI_Comm comm, std::string path) : comm_(comm), path_(std::move(path)) {
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }

  [[nodiscard]] MPI_Comm comm() const { return comm_; }
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }

  void agree(bool ok, const std::string& message) const {
    const int mine = ok ? size_ : rank_;
    int first_failed = size_;
    MPI_Allreduce(&mine, &first_failed, 1, MPI_INT, MPI_MIN, comm_);
    if (first_failed == size_) {
      return;
    }
    std::string text;
    if (rank_ == first_failed) {
      text = size_ > 1 ? "rank " + std::to_string(rank_) + ": " + message : message;
    }
    broadcast_string(comm_, text, first_failed);
    throw std::runtime_error("cannot write dump " + path_ + ": " + text);
  }

  // For the result of an HDF5 call: fails if negative, with HDF5's own explanation appended.
  void check(std::int64_t status, const std::string& what) const {
    agree(status >= 0, status >= 0 ? std::string() : hdf5_failure(what));
  }

private:
  MPI_Comm comm_;
  std::string path_;
  int rank_ = 0;
  int size_ = 1;
};

// --- Redistribution into contiguous id blocks -----------------------------------------------

// Rank r owns ids [start(r), start(r) + count(r)) of the file: the rows it writes.
struct BlockLayout {
  std::int64_t n;
  int ranks;
  [[nodiscard]] std::int64_t start(int r) const {
    const std::int64_t base = n / ranks;
    const std::int64_t extra = n % ranks;
    return r * base + std::min<std::int64_t>(r, extra);
  }
  [[nodiscard]] std::int64_t count(int r) const { return start(r + 1) - start(r); }
  [[nodiscard]] int owner(std::int64_t id) const {
    const std::int64_t base = n / ranks;
    const std::int64_t extra = n % ranks;
    if (id < extra * (base + 1)) {
      return static_cast<int>(id / (base + 1));
    }
    return static_cast<int>(extra + (id - extra * (base + 1)) / base);
  }
};

// Moves every local row to the rank that writes it and into id order there.
class Redistribution {
public:
  Redistribution(const Collective& col, const BlockLayout& layout,
                 std::span<const std::int64_t> ids)
      : col_(col), ranks_(col.size()), send_counts_(ranks_, 0), recv_counts_(ranks_, 0) {
    for (const std::int64_t id : ids) {
      ++send_counts_[layout.owner(id)];
    }
    MPI_Alltoall(send_counts_.data(), 1, MPI_INT, recv_counts_.data(), 1, MPI_INT, col.comm());

    std::vector<int> next = displacements(send_counts_);
    send_order_.resize(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      send_order_[static_cast<std::size_t>(next[layout.owner(ids[i])]++)] = i;
    }

    std::int64_t received = 0;
    for (const int c : recv_counts_) {
      received += c;
    }
    const std::int64_t block_start = layout.start(col.rank());
    block_count_ = layout.count(col.rank());
    const std::string block_ids = "ids " + std::to_string(block_start) + ".." +
                                  std::to_string(block_start + block_count_ - 1);
    col.agree(received == block_count_, "global ids are not each present exactly once (" +
                                            std::to_string(received) + " rows arrived for the " +
                                            std::to_string(block_count_) + " " + block_ids + ")");

    std::vector<std::int64_t> sent(ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k) {
      sent[k] = ids[send_order_[k]];
    }
    std::vector<std::int64_t> arrived(static_cast<std::size_t>(block_count_));
    exchange(sent.data(), arrived.data(), 1, MPI_INT64_T);

    slot_.resize(arrived.size());
    std::vector<char> seen(arrived.size(), 0);
    bool unique = true;
    for (std::size_t k = 0; k < arrived.size(); ++k) {
      const auto slot = static_cast<std::size_t>(arrived[k] - block_start);
      unique = unique && seen[slot] == 0;
      seen[slot] = 1;
      slot_[k] = slot;
    }
    col.agree(unique,
              "global ids are not each present exactly once (duplicates among " + block_ids + ")");
  }

  [[nodiscard]] std::int64_t block_count() const { return block_count_; }

  // Rows of `components` values each, local order in, block (id) order out.
  template <typename T>
  std::vector<T> to_blocks(const T* local, int components, MPI_Datatype type) const {
    const auto width = static_cast<std::size_t>(components);
    std::vector<T> sent(send_order_.size() * width);
    for (std::size_t k = 0; k < send_order_.size(); ++k) {
      std::copy_n(local + send_order_[k] * width, width, sent.data() + k * width);
    }
    std::vector<T> arrived(slot_.size() * width);
    exchange(sent.data(), arrived.data(), components, type);
    std::vector<T> block(arrived.size());
    for (std::size_t k = 0; k < slot_.size(); ++k) {
      std::copy_n(arrived.data() + k * width, width, block.data() + slot_[k] * width);
    }
    return block;
  }

private:
  static std::vector<int> displacements(const std::vector<int>& counts) {
    std::vector<int> displs(counts.size(), 0);
    for (std::size_t r = 1; r < counts.size(); ++r) {
      displs[r] = displs[r - 1] + counts[r - 1];
    }
    return displs;
  }

  void exchange(const void* sent, void* arrived, int components, MPI_Datatype type) const {
    std::vector<int> send_counts(send_counts_);
    std::vector<int> recv_counts(recv_counts_);
    for (int r = 0; r < ranks_; ++r) {
      send_counts[r] *= components;
      recv_counts[r] *= components;
    }
    const std::vector<int> send_displs = displacements(send_counts);
    const std::vector<int> recv_displs = displacements(recv_counts);
    MPI_Alltoallv(sent, send_counts.data(), send_displs.data(), type, arrived, recv_counts.data(),
                  recv_displs.data(), type, col_.comm());
  }

  const Collective& col_;
  int ranks_;
  std::vector<int> send_counts_;
  std::vector<int> recv_counts_;
  std::vector<std::size_t> send_order_; // local rows, grouped by destination rank
  std::vector<std::size_t> slot_;       // arrived row k goes to block row slot_[k]
  std::int64_t block_count_ = 0;
};

// --- Argument checks ------------------------------------------------------------------------

void broadcast_header(MPI_Comm comm, DumpHeader& header) {
  MPI_Bcast(&header.time, 1, MPI_DOUBLE, 0, comm);
  MPI_Bcast(&header.step, 1, MPI_INT64_T, 0, comm);
  MPI_Bcast(&header.dimension, 1, MPI_INT, 0, comm);
  broadcast_string(comm, header.title, 0);
  broadcast_string(comm, header.deck_text, 0);
  broadcast_string(comm, header.code_version, 0);
  broadcast_string(comm, header.deck_path, 0);
  int entries = static_cast<int>(header.state.size());
  MPI_Bcast(&entries, 1, MPI_INT, 0, comm);
  auto it = header.state.begin();
  std::map<std::string, std::vector<double>> state;
  for (int k = 0; k < entries; ++k) {
    std::string name = it != header.state.end() ? it->first : std::string();
    std::vector<double> values = it != header.state.end() ? it->second : std::vector<double>();
    broadcast_string(comm, name, 0);
    std::uint64_t size = values.size();
    MPI_Bcast(&size, 1, MPI_UINT64_T, 0, comm);
    values.resize(size);
    MPI_Bcast(values.data(), static_cast<int>(size), MPI_DOUBLE, 0, comm);
    state[name] = std::move(values);
    if (it != header.state.end())
      ++it;
  }
  header.state = std::move(state);
}

std::string field_signature(const std::vector<FieldView>& fields,
                            const std::vector<IntFieldView>& int_fields) {
  std::string signature;
  const auto add = [&signature](const std::string& item) {
    signature += std::to_string(item.size()) + ":" + item + ";";
  };
  for (const FieldView& field : fields) {
    add(field.name);
    add(std::to_string(field.components));
    add(field.unit);
  }
  signature += "|";
  for (const IntFieldView& field : int_fields) {
    add(field.name);
  }
  return signature;
}

// The checks that come out the same on every rank once the field lists agree.
std::string field_list_problem(const DumpHeader& header, const std::vector<FieldView>& fields,
                               const std::vector<IntFieldView>& int_fields) {
  if (header.dimension < 1 || header.dimension > 3) {
    return "dimension must be 1, 2 or 3, not " + std::to_string(header.dimension);
  }
  std::set<std::string> names{"id", "coordinates"};
  const auto name_problem = [&names](const std::string& name) -> std::string {
    if (name.empty() || name.find('/') != std::string::npos || name == ".") {
      return "field name '" + name + "' is not a valid dataset name";
    }
    if (!names.insert(name).second) {
      return "field name '" + name + "' is used twice or is reserved";
    }
    return {};
  };
  bool have_x = false;
  for (const FieldView& field : fields) {
    if (std::string problem = name_problem(field.name); !problem.empty()) {
      return problem;
    }
    if (field.components < 1) {
      return "field '" + field.name + "' has " + std::to_string(field.components) + " components";
    }
    if (field.name == "x") {
      if (field.components != header.dimension) {
        return "field 'x' has " + std::to_string(field.components) +
               " components but the dimension is " + std::to_string(header.dimension);
      }
      have_x = true;
    }
  }
  for (const IntFieldView& field : int_fields) {
    if (std::string problem = name_problem(field.name); !problem.empty()) {
      return problem;
    }
  }
  return have_x ? std::string() : "there is no position field 'x'";
}

std::string local_problem(std::int64_t n_global, std::span<const std::int64_t> local_ids,
                          const std::vector<FieldView>& fields,
                          const std::vector<IntFieldView>& int_fields) {
  if (local_ids.empty()) {
    return {};
  }
  for (const FieldView& field : fields) {
    if (field.data == nullptr) {
      return "field '" + field.name + "' has no data";
    }
    if (local_ids.size() > static_cast<std::size_t>(INT_MAX / field.components)) {
      return "too many local particles for one exchange";
    }
  }
  for (const IntFieldView& field : int_fields) {
    if (field.data == nullptr) {
      return "field '" + field.name + "' has no data";
    }
  }
  for (const std::int64_t id : local_ids) {
    if (id < 0 || id >= n_global) {
      return "global id " + std::to_string(id) + " is outside 0.." + std::to_string(n_global - 1);
    }
  }
  return {};
}

// --- Writing --------------------------------------------------------------------------------

class DumpFile {
public:
  DumpFile(const Collective& col, const std::string& path) : col_(col) {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    col_.check(fapl.get(), "cannot create a file access property list");
    col_.check(H5Pset_fapl_mpio(fapl.get(), col_.comm(), MPI_INFO_NULL),
               "cannot select the MPI-IO driver");
    file_ = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    col_.check(file_.get(), "cannot create " + path);
    transfer_ = Handle(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
    col_.check(transfer_.get(), "cannot create a transfer property list");
    col_.check(H5Pset_dxpl_mpio(transfer_.get(), H5FD_MPIO_COLLECTIVE),
               "cannot select collective transfers");
    creation_ = Handle(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    col_.check(creation_.get(), "cannot create a dataset creation property list");
    // Every element gets written, so skip the fill pass parallel HDF5 would otherwise make.
    col_.check(H5Pset_fill_time(creation_.get(), H5D_FILL_TIME_NEVER), "cannot set fill time");
  }

  void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
    const Handle type = vlen_utf8_type();
    col_.check(type.get(), "cannot create a string type");
    const char* text = value.c_str();
    write_attribute(object, name, type.get(), &text);
  }

  void write_array_attribute(hid_t object, const std::string& name,
                             const std::vector<double>& values) {
    const hsize_t size = values.size();
    const Handle space(size == 0 ? H5Screate(H5S_NULL) : H5Screate_simple(1, &size, nullptr),
                       H5Sclose);
    col_.check(space.get(), "cannot create a dataspace for attribute '" + name + "'");
    const Handle attribute(
        H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    col_.check(attribute.get(), "cannot create attribute '" + name + "'");
    if (size > 0)
      col_.check(H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, values.data()),
                 "cannot write attribute '" + name + "'");
  }

  void write_attribute(hid_t object, const std::string& name, hid_t type, const void* value) {
    const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    col_.check(space.get(), "cannot create a scalar dataspace");
    const Handle attribute(
        H5Acreate2(object, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    col_.check(attribute.get(), "cannot create attribute '" + name + "'");
    col_.check(H5Awrite(attribute.get(), type, value), "cannot write attribute '" + name + "'");
  }

  // Writes rows [first, first + count) of an (n) or (n, components) dataset from `rows`.
  void write_dataset(const std::string& name, hid_t file_type, hid_t memory_type, std::int64_t n,
                     int components, std::int64_t first, std::int64_t count, const void* rows,
                     const std::string& unit) {
    const int rank = components == 1 ? 1 : 2;
    const hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(components)};
    const Handle file_space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    col_.check(file_space.get(), "cannot create the dataspace of '" + name + "'");
    Handle dataset(H5Dcreate2(file_.get(), name.c_str(), file_type, file_space.get(), H5P_DEFAULT,
                              creation_.get(), H5P_DEFAULT),
                   H5Dclose);
    col_.check(dataset.get(), "cannot create dataset '" + name + "'");
    write_string_attribute(dataset.get(), "unit", unit);
    // An empty dataset has no storage to write to.
    if (n > 0) {
      write_rows(name, dataset.get(), file_space.get(), memory_type, rank, components, first, count,
                 rows);
    }
    col_.agree(dataset.close(), hdf5_failure("cannot close dataset '" + name + "'"));
  }

  [[nodiscard]] hid_t file() const { return file_.get(); }

  void close() {
    transfer_.close();
    creation_.close();
    col_.agree(file_.close(), hdf5_failure("cannot close the file"));
  }

private:
  // The collective write; a rank without rows takes part with an empty selection.
  void write_rows(const std::string& name, hid_t dataset, hid_t file_space, hid_t memory_type,
                  int rank, int components, std::int64_t first, std::int64_t count,
                  const void* rows) {
    const hsize_t block[2] = {static_cast<hsize_t>(std::max<std::int64_t>(count, 1)),
                              static_cast<hsize_t>(components)};
    const Handle memory_space(H5Screate_simple(rank, block, nullptr), H5Sclose);
    col_.check(memory_space.get(), "cannot create the memory dataspace of '" + name + "'");
    // Exactly one agreement on every rank, whichever branch it takes.
    herr_t selected = 0;
    if (count > 0) {
      const hsize_t start[2] = {static_cast<hsize_t>(first), 0};
      const hsize_t extent[2] = {static_cast<hsize_t>(count), static_cast<hsize_t>(components)};
      selected = H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, extent, nullptr);
    } else {
      selected = std::min(H5Sselect_none(file_space), H5Sselect_none(memory_space.get()));
    }
    col_.check(selected, "cannot select rows of '" + name + "'");
    static const double nothing = 0.0;
    col_.check(H5Dwrite(dataset, memory_type, memory_space.get(), file_space, transfer_.get(),
                        count > 0 ? rows : &nothing),
               "cannot write dataset '" + name + "'");
  }

  const Collective& col_;
  Handle file_;
  Handle transfer_;
  Handle creation_;
};

void write_file(const Collective& col, const std::string& tmp_path, const DumpHeader& header,
                std::int64_t n_global, const BlockLayout& layout,
                const Redistribution& redistribution, const std::vector<FieldView>& fields,
                const std::vector<IntFieldView>& int_fields) {
  // A plain open on rank 0 first gives a clear, consistent error for a bad directory.
  std::string probe_error;
  if (col.rank() == 0) {
    std::FILE* probe = std::fopen(tmp_path.c_str(), "wb");
    if (probe == nullptr) {
      probe_error = std::strerror(errno);
    } else {
      std::fclose(probe);
    }
  }
  col.agree(probe_error.empty(), "cannot create " + tmp_path + ": " + probe_error);

  DumpFile file(col, tmp_path);
  const hid_t root = file.file();
  file.write_string_attribute(root, "format", format_name);
  file.write_attribute(root, "format_version", H5T_NATIVE_INT64, &format_version);
  file.write_attribute(root, "time", H5T_NATIVE_DOUBLE, &header.time);
  file.write_attribute(root, "step", H5T_NATIVE_INT64, &header.step);
  file.write_attribute(root, "dimension", H5T_NATIVE_INT, &header.dimension);
  file.write_attribute(root, "n_particles", H5T_NATIVE_INT64, &n_global);
  file.write_string_attribute(root, "title", header.title);
  file.write_string_attribute(root, "deck", header.deck_text);
  file.write_string_attribute(root, "code_version", header.code_version);
  if (!header.deck_path.empty()) {
    file.write_string_attribute(root, "deck_path", header.deck_path);
  }
  for (const auto& [name, values] : header.state) {
    file.write_array_attribute(root, "state." + name, values);
  }

  const std::int64_t first = layout.start(col.rank());
  const std::int64_t count = redistribution.block_count();
  std::vector<std::int64_t> ids(static_cast<std::size_t>(count));
  for (std::int64_t k = 0; k < count; ++k) {
    ids[static_cast<std::size_t>(k)] = first + k;
  }
  file.write_dataset("id", H5T_STD_I64LE, H5T_NATIVE_INT64, n_global, 1, first, count, ids.data(),
                     dimensionless);

  const auto x = std::find_if(fields.begin(), fields.end(),
                              [](const FieldView& field) { return field.name == "x"; });
  const std::vector<double> positions =
      redistribution.to_blocks(x->data, x->components, MPI_DOUBLE);
  std::vector<double> coordinates(static_cast<std::size_t>(count) * 3, 0.0);
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
    for (std::size_t c = 0; c < static_cast<std::size_t>(x->components); ++c) {
      coordinates[i * 3 + c] = positions[i * static_cast<std::size_t>(x->components) + c];
    }
  }
  file.write_dataset("coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n_global, 3, first, count,
                     coordinates.data(), x->unit);

  for (const FieldView& field : fields) {
    const std::vector<double> rows =
        redistribution.to_blocks(field.data, field.components, MPI_DOUBLE);
    file.write_dataset(field.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n_global, field.components,
                       first, count, rows.data(), field.unit);
  }
  for (const IntFieldView& field : int_fields) {
    const std::vector<std::int32_t> rows = redistribution.to_blocks(field.data, 1, MPI_INT32_T);
    file.write_dataset(field.name, H5T_STD_I32LE, H5T_NATIVE_INT32, n_global, 1, first, count,
                       rows.data(), dimensionless);
  }
  file.close();
}

// --- Reading --------------------------------------------------------------------------------

class DumpReader {
public:
  explicit DumpReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("cannot read dump " + path_ + ": " + what);
  }

  void check(std::int64_t status, const std::string& what) const {
    if (status < 0) {
      fail(hdf5_failure(what));
    }
  }

  DumpContents read() {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path_, error);
    if (!std::filesystem::exists(status)) {
      fail("no such file");
    }
    if (!std::filesystem::is_regular_file(status)) {
      fail("not a regular file");
    }
    file_size_ = std::filesystem::file_size(path_, error);
    if (error) {
      fail(error.message());
    }
    if (H5Fis_hdf5(path_.c_str()) <= 0) {
      hdf5_error_text();
      fail("not an HDF5 file");
    }
    const Handle fapl = detail::serial_file_access();
    check(fapl.get(), "cannot set up serial file access");
    const Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
    check(file.get(), "the HDF5 file cannot be opened (truncated or damaged?)");

    DumpContents contents;
    if (!has_attribute(file.get(), "format") ||
        read_string_attribute(file.get(), "format") != format_name) {
      fail("not a Shard dump (the root group has no format = \"" + std::string(format_name) +
           "\" attribute)");
    }
    if (const std::int64_t version = read_integer_attribute(file.get(), "format_version");
        version != format_version) {
      fail("format version " + std::to_string(version) + " is not supported (this build reads " +
           std::to_string(format_version) + ")");
    }
    DumpHeader& header = contents.header;
    header.time = read_double_attribute(file.get(), "time");
    header.step = read_integer_attribute(file.get(), "step");
    header.dimension = static_cast<int>(read_integer_attribute(file.get(), "dimension"));
    header.title = read_string_attribute(file.get(), "title");
    header.deck_text = read_string_attribute(file.get(), "deck");
    header.code_version = read_string_attribute(file.get(), "code_version");
    if (has_attribute(file.get(), "deck_path")) {
      header.deck_path = read_string_attribute(file.get(), "deck_path");
    }
    read_state(file.get(), header);
    if (header.dimension < 1 || header.dimension > 3) {
      fail("dimension attribute is " + std::to_string(header.dimension));
    }
    contents.n = read_integer_attribute(file.get(), "n_particles");
    if (contents.n < 0) {
      fail("n_particles attribute is negative");
    }

    for (const std::string& name : dataset_names(file.get())) {
      read_dataset(file.get(), name, contents);
    }
    if (!contents.units.contains("id")) {
      fail("dataset 'id' is missing");
    }
    for (const char* required : {"coordinates", "x"}) {
      if (!contents.fields.contains(required)) {
        fail(std::string("dataset '") + required + "' is missing");
      }
    }
    if (contents.components["coordinates"] != 3) {
      fail("dataset 'coordinates' does not have 3 columns");
    }
    if (contents.components["x"] != header.dimension) {
      fail("dataset 'x' does not have one column per dimension");
    }
    for (std::int64_t i = 0; i < contents.n; ++i) {
      if (contents.ids[static_cast<std::size_t>(i)] != i) {
        fail("dataset 'id' is not 0..n-1 in order (row " + std::to_string(i) + " holds " +
             std::to_string(contents.ids[static_cast<std::size_t>(i)]) + ")");
      }
    }
    return contents;
  }

private:
  static herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) {
    static_cast<std::vector<std::string>*>(names)->emplace_back(name);
    return 0;
  }

  std::vector<std::string> dataset_names(hid_t file) const {
    std::vector<std::string> names;
    check(H5Literate(file, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names),
          "cannot list the root group");
    std::vector<std::string> datasets;
    for (const std::string& name : names) {
      const Handle object(H5Oopen(file, name.c_str(), H5P_DEFAULT), H5Oclose);
      check(object.get(), "cannot open object '" + name + "'");
      if (H5Iget_type(object.get()) == H5I_DATASET) {
        datasets.push_back(name);
      }
    }
    return datasets;
  }

  static herr_t collect_attribute(hid_t, const char* name, const H5A_info_t*, void* names) {
    static_cast<std::vector<std::string>*>(names)->emplace_back(name);
    return 0;
  }

  // The "state.<name>" attributes: one-dimensional (or null) arrays of doubles.
  void read_state(hid_t file, DumpHeader& header) const {
    std::vector<std::string> names;
    hsize_t index = 0;
    check(H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_INC, &index, collect_attribute, &names),
          "cannot list the attributes");
    for (const std::string& name : names) {
      if (name.rfind("state.", 0) != 0)
        continue;
      const Handle attribute(H5Aopen(file, name.c_str(), H5P_DEFAULT), H5Aclose);
      check(attribute.get(), "cannot open attribute '" + name + "'");
      const Handle space(H5Aget_space(attribute.get()), H5Sclose);
      check(space.get(), "cannot read the shape of attribute '" + name + "'");
      const Handle type(H5Aget_type(attribute.get()), H5Tclose);
      check(type.get(), "cannot read the type of attribute '" + name + "'");
      std::vector<double> values;
      if (H5Sget_simple_extent_type(space.get()) != H5S_NULL) {
        if (H5Tget_class(type.get()) != H5T_FLOAT || H5Sget_simple_extent_ndims(space.get()) != 1)
          fail("attribute '" + name + "' is not an array of numbers");
        hsize_t size = 0;
        H5Sget_simple_extent_dims(space.get(), &size, nullptr);
        values.resize(size);
        check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, values.data()),
              "cannot read attribute '" + name + "'");
      }
      header.state[name.substr(6)] = std::move(values);
    }
  }

  bool has_attribute(hid_t object, const char* name) const {
    const htri_t exists = H5Aexists(object, name);
    check(exists, std::string("cannot look for attribute '") + name + "'");
    return exists > 0;
  }

  Handle open_scalar_attribute(hid_t object, const char* name, H5T_class_t wanted) const {
    if (!has_attribute(object, name)) {
      fail(std::string("attribute '") + name + "' is missing");
    }
    Handle attribute(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
    check(attribute.get(), std::string("cannot open attribute '") + name + "'");
    const Handle space(H5Aget_space(attribute.get()), H5Sclose);
    check(space.get(), std::string("cannot read the shape of attribute '") + name + "'");
    const Handle type(H5Aget_type(attribute.get()), H5Tclose);
    check(type.get(), std::string("cannot read the type of attribute '") + name + "'");
    if (H5Sget_simple_extent_npoints(space.get()) != 1 || H5Tget_class(type.get()) != wanted) {
      fail(std::string("attribute '") + name + "' has the wrong type or shape");
    }
    return attribute;
  }

  double read_double_attribute(hid_t object, const char* name) const {
    const Handle attribute = open_scalar_attribute(object, name, H5T_FLOAT);
    double value = 0.0;
    check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value),
          std::string("cannot read attribute '") + name + "'");
    return value;
  }

  std::int64_t read_integer_attribute(hid_t object, const char* name) const {
    const Handle attribute = open_scalar_attribute(object, name, H5T_INTEGER);
    std::int64_t value = 0;
    check(H5Aread(attribute.get(), H5T_NATIVE_INT64, &value),
          std::string("cannot read attribute '") + name + "'");
    return value;
  }

  std::string read_string_attribute(hid_t object, const char* name) const {
    const Handle attribute = open_scalar_attribute(object, name, H5T_STRING);
    const Handle type(H5Aget_type(attribute.get()), H5Tclose);
    check(type.get(), std::string("cannot read the type of attribute '") + name + "'");
    const htri_t variable = H5Tis_variable_str(type.get());
    check(variable, std::string("cannot inspect attribute '") + name + "'");
    if (variable > 0) {
      const Handle memory_type = vlen_utf8_type();
      check(memory_type.get(), "cannot create a string type");
      check(H5Tset_cset(memory_type.get(), H5Tget_cset(type.get())),
            std::string("cannot match the character set of attribute '") + name + "'");
      char* text = nullptr;
      check(H5Aread(attribute.get(), memory_type.get(), &text),
            std::string("cannot read attribute '") + name + "'");
      std::string value = text != nullptr ? text : "";
      H5free_memory(text);
      return value;
    }
    const std::size_t size = H5Tget_size(type.get());
    std::string value(size, '\0');
    check(H5Aread(attribute.get(), type.get(), value.data()),
          std::string("cannot read attribute '") + name + "'");
    value.resize(std::strlen(value.c_str()));
    return value;
  }

  void read_dataset(hid_t file, const std::string& name, DumpContents& contents) const {
    const Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
    check(dataset.get(), "cannot open dataset '" + name + "'");
    const Handle space(H5Dget_space(dataset.get()), H5Sclose);
    check(space.get(), "cannot read the shape of dataset '" + name + "'");
    const Handle type(H5Dget_type(dataset.get()), H5Tclose);
    check(type.get(), "cannot read the type of dataset '" + name + "'");

    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) {
      fail("dataset '" + name + "' is not a table of rows");
    }
    if (dims[0] != static_cast<hsize_t>(contents.n) || dims[1] < 1 || dims[1] > INT_MAX) {
      fail("dataset '" + name + "' has " + std::to_string(dims[0]) + " x " +
           std::to_string(dims[1]) + " values but the dump holds " + std::to_string(contents.n) +
           " particles");
    }
    const auto components = static_cast<int>(dims[1]);
    const H5T_class_t type_class = H5Tget_class(type.get());
    const std::size_t type_size = H5Tget_size(type.get());
    const bool is_id = name == "id";
    const bool is_double = type_class == H5T_FLOAT && !is_id;
    const bool is_int = type_class == H5T_INTEGER && H5Tget_sign(type.get()) == H5T_SGN_2 &&
                        type_size == (is_id ? 8U : 4U) && rank == 1;
    if ((!is_double && !is_int) || type_size == 0) {
      fail("dataset '" + name + "' has an unexpected type or shape");
    }
    // Dumps are uncompressed, so the data cannot be larger than the file.
    if (dims[0] > file_size_ / type_size / dims[1]) {
      fail("dataset '" + name + "' is larger than the file (truncated?)");
    }
    const std::size_t count = static_cast<std::size_t>(dims[0]) * dims[1];
    const std::string failure = "cannot read dataset '" + name + "' (truncated or damaged?)";
    if (is_double) {
      std::vector<double> values(count);
      check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
            failure);
      contents.fields[name] = std::move(values);
      contents.components[name] = components;
    } else if (is_id) {
      contents.ids.resize(count);
      check(H5Dread(dataset.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                    contents.ids.data()),
            failure);
    } else {
      std::vector<std::int32_t> values(count);
      check(H5Dread(dataset.get(), H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
            failure);
      contents.int_fields[name] = std::move(values);
    }
    contents.units[name] =
        has_attribute(dataset.get(), "unit") ? read_string_attribute(dataset.get(), "unit") : "";
  }

  std::string path_;
  std::uintmax_t file_size_ = 0;
};

} // namespace

void write_dump(MPI_Comm comm, const std::string& path, const DumpHeader& header,
                std::int64_t n_global, std::span<const std::int64_t> local_ids,
                const std::vector<FieldView>& fields, const std::vector<IntFieldView>& int_fields) {
  silence_hdf5();
  const Collective col(comm, path);

  DumpHeader shared = header;
  broadcast_header(comm, shared);
  std::int64_t root_n = n_global;
  MPI_Bcast(&root_n, 1, MPI_INT64_T, 0, comm);
  col.agree(root_n == n_global, "n_global is " + std::to_string(n_global) + " but rank 0 has " +
                                    std::to_string(root_n));
  col.agree(n_global >= 0, "n_global is negative");

  const std::string signature = field_signature(fields, int_fields);
  std::string root_signature = signature;
  broadcast_string(comm, root_signature, 0);
  col.agree(signature == root_signature, "the field list differs from rank 0's");
  const std::string list_problem = field_list_problem(shared, fields, int_fields);
  col.agree(list_problem.empty(), list_problem);

  const std::string problem = local_problem(n_global, local_ids, fields, int_fields);
  col.agree(problem.empty(), problem);
  const auto local_count = static_cast<std::int64_t>(local_ids.size());
  std::int64_t total = 0;
  MPI_Allreduce(&local_count, &total, 1, MPI_INT64_T, MPI_SUM, comm);
  col.agree(total == n_global, "the ranks hold " + std::to_string(total) +
                                   " particles in total but n_global is " +
                                   std::to_string(n_global));

  const BlockLayout layout{n_global, col.size()};
  int widest = 1;
  for (const FieldView& field : fields) {
    widest = std::max(widest, field.components);
  }
  col.agree(layout.count(col.rank()) <= INT_MAX / widest, "too many particles per rank");
  const Redistribution redistribution(col, layout, local_ids);

  const std::string tmp_path = path + ".tmp";
  try {
    write_file(col, tmp_path, shared, n_global, layout, redistribution, fields, int_fields);
  } catch (const std::runtime_error&) {
    if (col.rank() == 0) {
      std::error_code ignored;
      std::filesystem::remove(tmp_path, ignored);
    }
    throw;
  }

  // Every rank has closed the file once close() agreed; rank 0 makes it durable before it takes
  // the final name.
  const std::string rename_error =
      col.rank() == 0 ? detail::commit_file(tmp_path, path) : std::string();
  col.agree(rename_error.empty(), rename_error);
}

DumpContents read_dump(const std::string& path) {
  silence_hdf5();
  return DumpReader(path).read();
}

} // namespace shard::io
