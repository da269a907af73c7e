// The HDF5 writer (h5file.h): atomic files, datasets, streamed series in
// compressed chunks, attributes.
#include <cerrno>
#include <cstring>

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <system_error>

#include "chunk_compressor.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/finite_values.h"
#include "flange/formats/h5file.h"
#include "h5_common.h"

namespace flange::h5 {
namespace fs = std::filesystem;
using detail::Check;
using detail::CheckStatus;
using detail::QuietErrors;
using detail::WriteStringAttr;

namespace {

constexpr unsigned kChunkIndexK = 2;  // half the chunk B-tree's node rank (HDF5's default 32)
constexpr std::size_t kMetadataCacheBytes = std::size_t{1} << 20;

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
  errno = 0;
  file_ = Handle(H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT));
  const int create_errno = errno;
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
  if (!file_.valid()) {
    std::string why = WhyCannotCreate(tmp_);
    if (why.empty() && create_errno != 0) why = std::strerror(create_errno);
    throw InputError(target.string(), "", "cannot create HDF5 file" + (why.empty() ? std::string() : ": " + why));
  }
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
  RequireFinite(values.data(), values.size(), target_.string(), "dataset " + path, gaps_next_);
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
  if (gaps_next_) WriteStringAttr(set.get(), "missing", "NaN: not available", target_.string());
}

void Writer::WriteDatasetWithGaps(const std::string& path, const std::vector<double>& values, const std::string& units,
                                  const std::string& description) {
  gaps_next_ = true;
  try {
    WriteDataset(path, values, {values.size()}, units, description);
  } catch (...) {
    gaps_next_ = false;
    throw;
  }
  gaps_next_ = false;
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
  RequireFinite(values, n, target_.string(), "dataset " + path, false,
                series.single ? std::numeric_limits<float>::max() : std::numeric_limits<double>::max());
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
  RequireFinite(&value, 1, target_.string(), "attribute " + name + " of " + object);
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

}  // namespace flange::h5
