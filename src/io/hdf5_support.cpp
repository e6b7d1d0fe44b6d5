#include "hdf5_support.hpp"

namespace shard::io::detail {
namespace {

herr_t keep_innermost(unsigned depth, const H5E_error2_t* error, void* out) {
  if (depth == 0 && error->desc != nullptr) {
    *static_cast<std::string*>(out) = error->desc;
  }
  return 0;
}

} // namespace

void silence_hdf5() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

std::string hdf5_error_text() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &text);
  H5Eclear2(H5E_DEFAULT);
  return text;
}

std::string hdf5_failure(const std::string& what) {
  const std::string detail = hdf5_error_text();
  return detail.empty() ? what : what + " (HDF5: " + detail + ")";
}

Handle vlen_utf8_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (type.valid()) {
    H5Tset_size(type.get(), H5T_VARIABLE);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
  }
  return type;
}

Handle serial_file_access() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  bool ok = fapl.valid() && H5Pset_fapl_sec2(fapl.get()) >= 0 &&
            H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG) >= 0;
#if H5_VERSION_GE(1, 10, 7)
  ok = ok && H5Pset_file_locking(fapl.get(), false, true) >= 0;
#endif
  return ok ? std::move(fapl) : Handle();
}

} // namespace shard::io::detail
