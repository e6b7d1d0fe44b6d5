#pragma once
// HDF5 plumbing shared by the writers and readers of src/io: error text, owned identifiers,
// string types and the serial file access. Private to src/io.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <utility>

namespace shard::io::detail {

// The particle dump's root attributes `format` and `format_version` (hdf5_dump.hpp).
constexpr const char* dump_format_name = "shard-dump";
constexpr std::int64_t dump_format_version = 1;

// Turns off HDF5's automatic printing of its error stack (the callers report errors).
void silence_hdf5();

// The most specific message on the HDF5 error stack, which is then cleared.
std::string hdf5_error_text();

// `what`, with HDF5's own explanation appended when it has one.
std::string hdf5_failure(const std::string& what);

// Owns one HDF5 identifier.
class Handle {
public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      close();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  ~Handle() { close(); }

  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }
  // Closes now; returns false if HDF5 reported an error (e.g. a failed flush).
  bool close() {
    if (id_ < 0) {
      return true;
    }
    const herr_t status = closer_(std::exchange(id_, H5I_INVALID_HID));
    return status >= 0;
  }

private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// A variable-length UTF-8 string type (invalid if HDF5 fails).
Handle vlen_utf8_type();

// A file access property list for one process on its own: the POSIX driver, strong close and,
// where HDF5 allows, no file locking (files get their final name only when complete, and cluster
// file systems often refuse a lock). Invalid if HDF5 fails.
Handle serial_file_access();

} // namespace shard::io::detail
