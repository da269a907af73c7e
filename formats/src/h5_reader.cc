// The HDF5 reader (h5file.h): strict checks of the kind, version, shapes,
// finiteness and attributes of a file flange reads.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <system_error>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "h5_common.h"

namespace flange::h5 {
namespace fs = std::filesystem;
using detail::Check;
using detail::CheckStatus;
using detail::QuietErrors;
using detail::ReadStringAttr;
using detail::RequireScalar;

std::string PeekFormatKind(const fs::path& file) {
  QuietErrors();
  if (H5Fis_hdf5(file.c_str()) <= 0) return {};
  Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid() || H5Aexists(f.get(), "flange_format") <= 0) return {};
  try {
    return ReadStringAttr(f.get(), "flange_format", file.string(), "/");
  } catch (const InputError&) {
    return {};
  }
}

namespace {

// The first link that is not a hard link (soft, external, user-defined):
// flange writes none, and a crafted file must not make flange read another
// file or another object under a dataset's name.
struct OtherLink {
  std::string path;
  H5L_type_t type = H5L_TYPE_HARD;
};
herr_t FindOtherLink(hid_t, const char* name, const H5L_info_t* info, void* out) {
  if (info->type == H5L_TYPE_HARD) return 0;
  *static_cast<OtherLink*>(out) = {std::string("/") + name, info->type};
  return 1;  // stop
}

}  // namespace

Reader::Reader(const fs::path& file, const std::string& expected_kind, int max_version) : file_name_(file.string()) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file_name_, "", "no such file");
  QuietErrors();
  if (H5Fis_hdf5(file.c_str()) <= 0) {
    throw InputError(file_name_, "", "not an HDF5 file (expected a flange " + expected_kind + " file)");
  }
  file_ = Handle(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file_.valid()) throw InputError(file_name_, "", "cannot open HDF5 file");
  OtherLink link;
  if (H5Lvisit(file_.get(), H5_INDEX_NAME, H5_ITER_NATIVE, FindOtherLink, &link) > 0) {
    throw InputError(file_name_, link.path,
                     std::string("is ") +
                         (link.type == H5L_TYPE_SOFT       ? "a soft link"
                          : link.type == H5L_TYPE_EXTERNAL ? "an external link (to another file)"
                                                           : "a user-defined link") +
                         " (flange writes only datasets and groups; a file with links is not one it wrote)");
  }
  if (H5Aexists(file_.get(), "flange_format") <= 0) {
    throw InputError(file_name_, "/", "no flange_format attribute (not a flange file; expected " + expected_kind + ")");
  }
  const std::string kind = ReadStringAttr(file_.get(), "flange_format", file_name_, "/");
  if (kind != expected_kind) {
    throw InputError(file_name_, "/", "is a '" + kind + "' file (expected '" + expected_kind + "')");
  }
  version_ = static_cast<int>(ReadNumberAttribute("/", "flange_format_version"));
  if (H5Aexists(file_.get(), "series_selection") > 0)
    selection_ = ReadStringAttr(file_.get(), "series_selection", file_name_, "/");
  if (version_ > max_version) {
    throw InputError(file_name_, "/",
                     "format version " + std::to_string(version_) +
                         " is newer than this flange reads (<= " + std::to_string(max_version) + ")");
  }
}

bool Reader::HasObject(const std::string& path) const { return H5Lexists(file_.get(), path.c_str(), H5P_DEFAULT) > 0; }

namespace {

herr_t CollectDataset(hid_t group, const char* name, const H5L_info_t*, void* out) {
  H5O_info_t info;
  if (H5Oget_info_by_name(group, name, &info, H5P_DEFAULT) >= 0 && info.type == H5O_TYPE_DATASET)
    static_cast<std::vector<std::string>*>(out)->push_back(std::string("/") + name);
  return 0;
}

}  // namespace

std::vector<std::string> Reader::DatasetPaths() const {
  std::vector<std::string> out;
  CheckStatus(H5Lvisit(file_.get(), H5_INDEX_NAME, H5_ITER_INC, CollectDataset, &out), file_name_, "listing datasets");
  return out;
}

Dataset Reader::ReadDataset(const std::string& path) const {
  const std::string what = "dataset " + path;
  if (!HasObject(path) && !selection_.empty())
    throw NotRecordedError(file_name_, what, "not recorded (the file keeps only its selection: " + selection_ + ")");
  if (!HasObject(path)) throw InputError(file_name_, what, "missing");
  Handle set = Check(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), file_name_, what);
  Handle space = Check(H5Dget_space(set.get()), file_name_, what);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) throw InputError(file_name_, what, "unreadable shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  Dataset d;
  std::size_t count = 1;
  for (hsize_t v : dims) {
    d.shape.push_back(static_cast<std::size_t>(v));
    count *= static_cast<std::size_t>(v);
  }
  Handle type = Check(H5Dget_type(set.get()), file_name_, what);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) {
    throw InputError(file_name_, what, "is not numeric (expected floating point values)");
  }
  if (count > (std::size_t{1} << 31))
    throw InputError(file_name_, what, "holds " + std::to_string(count) + " values, more than flange reads");
  d.values.resize(count);
  if (count > 0) {
    CheckStatus(H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data()), file_name_,
                what);
  }
  d.units = ReadStringAttr(set.get(), "units", file_name_, what);
  d.description = ReadStringAttr(set.get(), "description", file_name_, what);
  return d;
}

std::vector<double> Reader::ReadVector(const std::string& path, std::size_t min_size, std::size_t size) const {
  const std::string what = "dataset " + path;
  Dataset d = ReadDataset(path);
  if (d.shape.size() != 1)
    throw InputError(file_name_, what, "expected a 1-D dataset, got rank " + std::to_string(d.shape.size()));
  if (size != kAnySize && d.values.size() != size)
    throw InputError(file_name_, what,
                     "expected " + std::to_string(size) + " values, got " + std::to_string(d.values.size()));
  if (d.values.size() < min_size)
    throw InputError(
        file_name_, what,
        "expected at least " + std::to_string(min_size) + " values, got " + std::to_string(d.values.size()));
  for (std::size_t i = 0; i < d.values.size(); ++i)
    if (!std::isfinite(d.values[i]))
      throw InputError(file_name_, what, "value " + std::to_string(i + 1) + " is not finite");
  return std::move(d.values);
}

std::vector<double> Reader::ReadSeries(const std::string& path, std::size_t steps) const {
  Dataset d = ReadDataset(path);
  if (d.shape.size() != 1 || d.values.size() != steps)
    throw InputError(file_name_, "dataset " + path,
                     "expected one value per output time (" + std::to_string(steps) + "), got " +
                         (d.shape.size() != 1 ? "rank " + std::to_string(d.shape.size())
                                              : std::to_string(d.values.size()) + " values"));
  return std::move(d.values);
}

bool Reader::HasAttribute(const std::string& object, const std::string& name) const {
  Handle obj = Check(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), file_name_, object);
  return H5Aexists(obj.get(), name.c_str()) > 0;
}

std::vector<std::string> Reader::ReadStrings(const std::string& path, std::size_t size) const {
  if (!HasObject(path)) throw InputError(file_name_, path, "missing dataset");
  Handle set = Check(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), file_name_, path);
  Handle type = Check(H5Dget_type(set.get()), file_name_, path);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0)
    throw InputError(file_name_, path, "expected a dataset of fixed-length strings");
  Handle space = Check(H5Dget_space(set.get()), file_name_, path);
  if (H5Sget_simple_extent_ndims(space.get()) != 1) throw InputError(file_name_, path, "expected one dimension");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  if (size != kAnySize && n != size)
    throw InputError(file_name_, path, "expected " + std::to_string(size) + " entries, got " + std::to_string(n));
  const std::size_t width = H5Tget_size(type.get());
  if (width == 0 || width > (std::size_t{1} << 20)) throw InputError(file_name_, path, "string width out of range");
  Handle memory = Check(H5Tcopy(H5T_C_S1), file_name_, path);
  CheckStatus(H5Tset_size(memory.get(), width), file_name_, path);
  CheckStatus(H5Tset_strpad(memory.get(), H5T_STR_NULLTERM), file_name_, path);
  CheckStatus(H5Tset_cset(memory.get(), H5Tget_cset(type.get())), file_name_, path);
  std::vector<char> buffer(width * static_cast<std::size_t>(n) + 1, '\0');
  if (n > 0)
    CheckStatus(H5Dread(set.get(), memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()), file_name_, path);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) {
    const char* p = &buffer[i * width];
    out.emplace_back(p, strnlen(p, width));
  }
  return out;
}

std::string Reader::ReadStringAttribute(const std::string& object, const std::string& name) const {
  Handle obj = Check(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), file_name_, object);
  return ReadStringAttr(obj.get(), name, file_name_, object);
}

double Reader::ReadNumberAttribute(const std::string& object, const std::string& name) const {
  Handle obj = Check(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), file_name_, object);
  if (H5Aexists(obj.get(), name.c_str()) <= 0) {
    throw InputError(file_name_, object, "missing attribute '" + name + "'");
  }
  Handle attr = Check(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), file_name_, object);
  RequireScalar(attr.get(), name, file_name_, object);
  Handle type = Check(H5Aget_type(attr.get()), file_name_, object);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) {
    throw InputError(file_name_, object, "attribute '" + name + "' is not a number");
  }
  double v = 0.0;
  CheckStatus(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), file_name_, object);
  if (!std::isfinite(v)) throw InputError(file_name_, object, "attribute '" + name + "' is not finite");
  return v;
}

}  // namespace flange::h5
