#include "durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace shard::io::detail {

std::string commit_file(const std::string& tmp_path, const std::string& path) {
  std::string problem;
  const int fd = ::open(tmp_path.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    problem = std::string("cannot flush ") + tmp_path + ": " + std::strerror(errno);
  }
  if (fd >= 0) {
    ::close(fd);
  }
  std::error_code error;
  if (problem.empty()) {
    std::filesystem::rename(tmp_path, path, error);
    if (error) {
      problem = "cannot rename " + tmp_path + ": " + error.message();
    }
  }
  if (!problem.empty()) {
    std::filesystem::remove(tmp_path, error);
  }
  return problem;
}

} // namespace shard::io::detail
