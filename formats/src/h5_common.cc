#include "h5_common.h"

#include "flange/formats/error.h"

namespace flange::h5 {

namespace {

void CloseId(hid_t id) {
  if (id < 0) return;
  switch (H5Iget_type(id)) {
    case H5I_FILE:
      H5Fclose(id);
      break;
    case H5I_GROUP:
      H5Gclose(id);
      break;
    case H5I_DATASET:
      H5Dclose(id);
      break;
    case H5I_DATASPACE:
      H5Sclose(id);
      break;
    case H5I_DATATYPE:
      H5Tclose(id);
      break;
    case H5I_ATTR:
      H5Aclose(id);
      break;
    case H5I_GENPROP_LST:
      H5Pclose(id);
      break;
    default:
      break;
  }
}

}  // namespace

Handle::~Handle() { CloseId(id_); }

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    CloseId(id_);
    id_ = o.id_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

namespace detail {

void QuietErrors() {
  thread_local const bool quiet = H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0;
  (void)quiet;
}

Handle Check(hid_t id, const std::string& file, const std::string& what) {
  if (id < 0) throw InputError(file, what, "HDF5 operation failed");
  return Handle(id);
}

void CheckStatus(herr_t status, const std::string& file, const std::string& what) {
  if (status < 0) throw InputError(file, what, "HDF5 operation failed");
}

void WriteStringAttr(hid_t obj, const std::string& name, const std::string& value, const std::string& file) {
  Handle type = Check(H5Tcopy(H5T_C_S1), file, "attribute " + name);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  Handle space = Check(H5Screate(H5S_SCALAR), file, "attribute " + name);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle attr = Check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), file,
                      "attribute " + name);
  const std::string buf = value.empty() ? std::string(1, '\0') : value;
  CheckStatus(H5Awrite(attr.get(), type.get(), buf.c_str()), file, "attribute " + name);
}

void RequireScalar(hid_t attr, const std::string& name, const std::string& file, const std::string& where) {
  Handle space = Check(H5Aget_space(attr), file, where);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw InputError(file, where,
                     "attribute '" + name + "' must hold one value, holds " +
                         std::to_string(H5Sget_simple_extent_npoints(space.get())));
}

std::string ReadStringAttr(hid_t obj, const std::string& name, const std::string& file, const std::string& where) {
  if (H5Aexists(obj, name.c_str()) <= 0) {
    throw InputError(file, where, "missing attribute '" + name + "'");
  }
  Handle attr = Check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), file, where);
  RequireScalar(attr.get(), name, file, where);
  Handle type = Check(H5Aget_type(attr.get()), file, where);
  if (H5Tget_class(type.get()) != H5T_STRING) {
    throw InputError(file, where, "attribute '" + name + "' is not a string");
  }
  // the file's character set (h5py writes UTF-8) and padding (NULLPAD
  // strings fill all n bytes) carry over to the memory type
  const H5T_cset_t cset = H5Tget_cset(type.get());
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle mem = Check(H5Tcopy(H5T_C_S1), file, where);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), cset);
    char* ptr = nullptr;
    CheckStatus(H5Aread(attr.get(), mem.get(), &ptr), file, where);
    std::string s = ptr ? ptr : "";
    H5free_memory(ptr);
    return s;
  }
  const std::size_t n = H5Tget_size(type.get());
  std::string s(n, '\0');
  Handle mem = Check(H5Tcopy(H5T_C_S1), file, where);
  H5Tset_size(mem.get(), n);
  H5Tset_cset(mem.get(), cset);
  H5Tset_strpad(mem.get(), H5T_STR_NULLPAD);
  CheckStatus(H5Aread(attr.get(), mem.get(), s.data()), file, where);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

}  // namespace detail

}  // namespace flange::h5
