#include "flange/formats/h5file.h"

#include <cstring>

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <system_error>

#include "chunk_compressor.h"
#include "flange/formats/error.h"

namespace flange::h5 {
namespace fs = std::filesystem;

namespace {

// Silences HDF5's own stack printing; errors are reported by us. Once per
// thread: a thread-safe HDF5 keeps the setting per thread (a scan runs
// cases on a thread of its own).
void QuietErrors() {
  thread_local const bool quiet = H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0;
  (void)quiet;
}

constexpr unsigned kChunkIndexK = 2;  // half the chunk B-tree's node rank (HDF5's default 32)
constexpr std::size_t kMetadataCacheBytes = std::size_t{1} << 20;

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

// An attribute must hold one value: reading an array into one would
// overrun the buffer.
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

// Rounds x to `bits` mantissa bits, half to even (BitRound; Klöwer, Razinger,
// Dominguez, Düben, Palmer 2021, Nature Computational Science 1, 713-724).
double RoundMantissa(double x, int bits) {
  if (!std::isfinite(x) || bits >= 52 || bits < 1) return x;
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  const int shift = 52 - bits;
  const std::uint64_t half = std::uint64_t{1} << (shift - 1), mask = ~((std::uint64_t{1} << shift) - 1);
  u = (u + half - 1 + ((u >> shift) & 1)) & mask;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

}  // namespace

int MantissaBits(int digits) {
  return digits <= 0 ? 52 : std::min(52, static_cast<int>(std::ceil(digits * std::log2(10.0))));
}

int MantissaBitsFor(double rtol) {
  if (!(rtol > 0.0)) return 52;
  return std::clamp(static_cast<int>(std::ceil(std::log2(10.0 / rtol))) - 1, 1, 52);
}

Handle::~Handle() { CloseId(id_); }

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    CloseId(id_);
    id_ = o.id_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

Writer::Writer(const fs::path& target, const std::string& format_kind, int version) : target_(target) {
  fs::path dir = target.parent_path();
  if (!dir.empty() && !fs::is_directory(dir)) {
    throw InputError(target.string(), "", "output directory does not exist");
  }
  tmp_ = target;
  tmp_ += ".part-" + std::to_string(::getpid());
  // the oldest file format (any HDF5 reads it, and a file whose writer was
  // killed opens without h5clear), with small chunk-index nodes: a time
  // series of a few chunks then costs a few hundred bytes of index, not 2 KB
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_obj_track_times(fcpl.get(), 0);  // nor on the root group: the same content gives the same bytes
  H5Pset_istore_k(fcpl.get(), kChunkIndexK);
  QuietErrors();
  file_ = Handle(H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT));
  // a small metadata cache: a long run's chunk indexes would otherwise keep
  // growing resident memory (by 17 MB over a 10-minute run at HDF5's 2 MB
  // default, 7 MB at 1 MB, most of it in the first few minutes)
  H5AC_cache_config_t cache;
  cache.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  if (file_.valid() && H5Fget_mdc_config(file_.get(), &cache) >= 0) {
    cache.set_initial_size = true;
    cache.initial_size = kMetadataCacheBytes;
    cache.min_size = kMetadataCacheBytes / 2;
    cache.max_size = kMetadataCacheBytes;
    H5Fset_mdc_config(file_.get(), &cache);
  }
  if (!file_.valid()) throw InputError(target.string(), "", "cannot create HDF5 file");
  SetAttribute("/", "flange_format", format_kind);
  SetAttribute("/", "flange_format_version", static_cast<long long>(version));
}

Writer::~Writer() {
  if (!committed_) {
    open_series_.clear();
    file_ = Handle();
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void Writer::EnsureGroups(const std::string& path) {
  std::size_t pos = 1;
  while ((pos = path.find('/', pos)) != std::string::npos) {
    const std::string group = path.substr(0, pos);
    // (a group once there stays: the writer removes none)
    if (groups_.count(group) == 0) {
      if (H5Lexists(file_.get(), group.c_str(), H5P_DEFAULT) <= 0) {
        // no modification times in the file: the same content gives the same bytes
        Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
        H5Pset_obj_track_times(gcpl.get(), 0);
        Check(H5Gcreate2(file_.get(), group.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), target_.string(),
              "group " + group);
      }
      groups_.insert(group);
    }
    ++pos;
  }
}

void Writer::WriteDataset(const std::string& path, const std::vector<double>& values,
                          const std::vector<std::size_t>& shape, const std::string& units,
                          const std::string& description) {
  std::size_t count = 1;
  std::vector<hsize_t> dims;
  for (std::size_t d : shape) {
    count *= d;
    dims.push_back(d);
  }
  if (count != values.size()) {
    throw std::logic_error("h5::Writer: dataset " + path + " shape does not match " + std::to_string(values.size()) +
                           " values");
  }
  EnsureGroups(path);
  const std::string what = "dataset " + path;
  Handle space = Check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), target_.string(), what);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(dcpl.get(), 0);  // reproducible bytes
  Handle set =
      Check(H5Dcreate2(file_.get(), path.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            target_.string(), what);
  if (!values.empty()) {
    CheckStatus(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), target_.string(),
                what);
  }
  WriteStringAttr(set.get(), "units", units, target_.string());
  WriteStringAttr(set.get(), "description", description, target_.string());
}

void Writer::Append(const std::string& path, const double* values, std::size_t n, const std::string& units,
                    const std::string& description, bool precise) {
  if (!series_.selection.KeepsAll()) offered_.insert(path);
  if (!series_.selection.Keeps(path)) return;
  const std::string what = "dataset " + path;
  auto it = open_series_.find(path);
  if (it == open_series_.end()) {
    EnsureGroups(path);
    if (!series_space_.valid()) {
      // one dataspace and property lists for every series of the options
      const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = std::max<std::size_t>(series_.chunk, 1);
      series_space_ = Check(H5Screate_simple(1, &zero, &unlimited), target_.string(), what);
      series_dcpl_ = Handle(H5Pcreate(H5P_DATASET_CREATE));
      H5Pset_obj_track_times(series_dcpl_.get(), 0);
      CheckStatus(H5Pset_chunk(series_dcpl_.get(), 1, &chunk), target_.string(), what);
      if (series_.deflate > 0) {
        CheckStatus(H5Pset_shuffle(series_dcpl_.get()), target_.string(), what);
        CheckStatus(H5Pset_deflate(series_dcpl_.get(), static_cast<unsigned>(std::min(series_.deflate, 9))),
                    target_.string(), what);
      }
      // no chunk cache: whole chunks are appended and go straight to the
      // file, so that memory stays flat however long the series grows
      series_dapl_ = Handle(H5Pcreate(H5P_DATASET_ACCESS));
      CheckStatus(H5Pset_chunk_cache(series_dapl_.get(), 0, 0, 1.0), target_.string(), what);
    }
    Series created;
    created.single = series_.float32 && !precise;
    created.rounded = series_.mantissa_bits < 52 && !precise;
    const hid_t set = H5Dcreate2(file_.get(), path.c_str(), created.single ? H5T_IEEE_F32LE : H5T_IEEE_F64LE,
                                 series_space_.get(), H5P_DEFAULT, series_dcpl_.get(), series_dapl_.get());
    if (set < 0 && H5Lexists(file_.get(), path.c_str(), H5P_DEFAULT) > 0)
      throw std::logic_error("h5::Writer: " + what + " exists and is not a series");
    created.set = Check(set, target_.string(), what);
    WriteStringAttr(created.set.get(), "units", units, target_.string());
    WriteStringAttr(created.set.get(), "description", description, target_.string());
    it = open_series_.emplace(path, std::move(created)).first;
  }
  Series& series = it->second;
  if (n == 0) return;
  // rounded and narrowed here rather than by HDF5's conversion, which is slower
  const void* data = values;
  hid_t memory_type = H5T_NATIVE_DOUBLE;
  if (series.rounded) {
    scratch_.assign(values, values + n);
    for (double& v : scratch_) v = RoundMantissa(v, series_.mantissa_bits);
    data = scratch_.data();
  }
  if (series.single) {
    const double* from = series.rounded ? scratch_.data() : values;
    scratch_single_.resize(n);
    // beyond float's range a value becomes an infinity (as IEEE narrowing
    // does; the cast alone would be undefined there)
    constexpr double kLargest = std::numeric_limits<float>::max();
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const double v = from[i];
      scratch_single_[i] = v > kLargest ? kInfinity : v < -kLargest ? -kInfinity : static_cast<float>(v);
    }
    data = scratch_single_.data();
    memory_type = H5T_NATIVE_FLOAT;
  }
  const hsize_t old = series.size, size = old + n, count = n;
  CheckStatus(H5Dset_extent(series.set.get(), &size), target_.string(), what);
  const std::size_t chunk = std::max<std::size_t>(series_.chunk, 1);
  // (the bytes as they are in memory: the file's types are little-endian)
  if (series_.deflate > 0 && old % chunk == 0 && n <= chunk && std::endian::native == std::endian::little) {
    WriteWholeChunk(series, old, data, n, series.single ? sizeof(float) : sizeof(double), what);
    series.size = size;
    return;
  }
  Handle file_space = Check(H5Dget_space(series.set.get()), target_.string(), what);
  CheckStatus(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &old, nullptr, &count, nullptr), target_.string(),
              what);
  Handle memory = Check(H5Screate_simple(1, &count, nullptr), target_.string(), what);
  CheckStatus(H5Dwrite(series.set.get(), memory_type, memory.get(), file_space.get(), H5P_DEFAULT, data),
              target_.string(), what);
  series.size = size;
}

void Writer::WriteWholeChunk(Series& series, hsize_t offset, const void* data, std::size_t n, std::size_t element_size,
                             const std::string& what) {
  const std::size_t chunk = std::max<std::size_t>(series_.chunk, 1);
  if (n < chunk) {
    // a chunk is stored whole: the values past the series' end are zeros
    padded_.assign(chunk * element_size, 0);
    std::memcpy(padded_.data(), data, n * element_size);
    data = padded_.data();
  }
  if (!compressor_) compressor_ = std::make_unique<ChunkCompressor>(std::min(series_.deflate, 9));
  const std::vector<unsigned char>& bytes = compressor_->Compress(data, chunk, element_size);
  // filter mask 0: every filter of the pipeline (shuffle, deflate) applied
  CheckStatus(H5Dwrite_chunk(series.set.get(), H5P_DEFAULT, 0, &offset, bytes.size(), bytes.data()), target_.string(),
              what);
}

void Writer::SetSeriesOptions(SeriesOptions options) {
  series_ = std::move(options);
  series_space_ = Handle();  // made again for the new options
  series_dcpl_ = Handle();
  series_dapl_ = Handle();
  if (!series_.selection.KeepsAll()) SetAttribute("/", "series_selection", series_.selection.Describe());
}

std::vector<std::string> Writer::UnmatchedPatterns() const {
  return series_.selection.Unmatched(std::vector<std::string>(offered_.begin(), offered_.end()));
}

void Writer::Flush() { CheckStatus(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), target_.string(), "flush"); }

void Writer::WriteStrings(const std::string& path, const std::vector<std::string>& values,
                          const std::string& description) {
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size() + 1);
  std::vector<char> buffer(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::copy(values[i].begin(), values[i].end(), &buffer[i * width]);
  EnsureGroups(path);
  const std::string what = "dataset " + path;
  const hsize_t n = values.size();
  Handle space = Check(H5Screate_simple(1, &n, nullptr), target_.string(), what);
  Handle type = Check(H5Tcopy(H5T_C_S1), target_.string(), what);
  CheckStatus(H5Tset_size(type.get(), width), target_.string(), what);
  CheckStatus(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), target_.string(), what);
  CheckStatus(H5Tset_cset(type.get(), H5T_CSET_UTF8), target_.string(), what);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(dcpl.get(), 0);
  Handle set =
      Check(H5Dcreate2(file_.get(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            target_.string(), what);
  if (!values.empty())
    CheckStatus(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()), target_.string(), what);
  WriteStringAttr(set.get(), "units", "1", target_.string());
  WriteStringAttr(set.get(), "description", description, target_.string());
}

Handle Writer::OpenObject(const std::string& object) {
  if (object != "/" && H5Lexists(file_.get(), object.c_str(), H5P_DEFAULT) <= 0) EnsureGroups(object + "/");
  return Check(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), target_.string(), object);
}

void Writer::SetAttribute(const std::string& object, const std::string& name, const std::string& value) {
  Handle obj = OpenObject(object);
  WriteStringAttr(obj.get(), name, value, target_.string());
}

void Writer::SetAttribute(const std::string& object, const std::string& name, double value) {
  Handle obj = OpenObject(object);
  Handle space = Check(H5Screate(H5S_SCALAR), target_.string(), name);
  if (H5Aexists(obj.get(), name.c_str()) > 0) H5Adelete(obj.get(), name.c_str());
  Handle attr = Check(H5Acreate2(obj.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      target_.string(), name);
  CheckStatus(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), target_.string(), name);
}

void Writer::SetAttribute(const std::string& object, const std::string& name, long long value) {
  Handle obj = OpenObject(object);
  Handle space = Check(H5Screate(H5S_SCALAR), target_.string(), name);
  if (H5Aexists(obj.get(), name.c_str()) > 0) H5Adelete(obj.get(), name.c_str());
  Handle attr = Check(H5Acreate2(obj.get(), name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      target_.string(), name);
  CheckStatus(H5Awrite(attr.get(), H5T_NATIVE_LLONG, &value), target_.string(), name);
}

void Writer::Commit() {
  CheckStatus(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), target_.string(), "flush");
  open_series_.clear();  // the file closes only once its datasets are closed
  file_ = Handle();
  std::error_code ec;
  fs::rename(tmp_, target_, ec);
  if (ec) {
    fs::remove(tmp_, ec);
    throw InputError(target_.string(), "", "cannot rename output into place");
  }
  committed_ = true;
}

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

Reader::Reader(const fs::path& file, const std::string& expected_kind, int max_version) : file_name_(file.string()) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file_name_, "", "no such file");
  QuietErrors();
  if (H5Fis_hdf5(file.c_str()) <= 0) {
    throw InputError(file_name_, "", "not an HDF5 file (expected a flange " + expected_kind + " file)");
  }
  file_ = Handle(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file_.valid()) throw InputError(file_name_, "", "cannot open HDF5 file");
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
