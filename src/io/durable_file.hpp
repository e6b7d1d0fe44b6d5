#pragma once
// Output files get their final name only when complete: they are written under a temporary name
// in the same directory, flushed to disk and renamed, so that a crash never leaves a partial file
// under the final name. Private to src/io.
#include <string>

namespace shard::io::detail {

// Flushes the complete file tmp_path to disk (fsync) and renames it to path. Returns an empty
// string on success; otherwise removes tmp_path and returns what went wrong, naming the file.
std::string commit_file(const std::string& tmp_path, const std::string& path);

} // namespace shard::io::detail
