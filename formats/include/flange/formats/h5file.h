// Thin RAII layer over the HDF5 C API with flange's file contract:
// - root attributes `flange_format` (kind, e.g. "contact-table") and
//   `flange_format_version` (integer);
// - `units` and `description` string attributes on every dataset;
// - writers produce the file beside the target and rename it on Commit(),
//   so an interrupted run never leaves a half-written file;
// - readers refuse other kinds and newer versions with a clear message.
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

namespace flange::h5 {

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle();
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_{H5I_INVALID_HID};
};

// A dataset read back: row-major values and their shape.
struct Dataset {
  std::vector<double> values;      // row-major, product(shape) entries
  std::vector<std::size_t> shape;  // e.g. {n} or {rows, cols}
  std::string units;
  std::string description;
};

class Writer {
 public:
  // Starts a new file that will become `target` on Commit().
  Writer(const std::filesystem::path& target, const std::string& format_kind, int version);
  ~Writer();  // without Commit() the temporary file is removed
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // path like "/y" or "/left/y"; intermediate groups are created.
  void WriteDataset(const std::string& path, const std::vector<double>& values, const std::vector<std::size_t>& shape,
                    const std::string& units, const std::string& description);
  void WriteDataset(const std::string& path, const std::vector<double>& values, const std::string& units,
                    const std::string& description) {
    WriteDataset(path, values, {values.size()}, units, description);
  }
  // A 1-D dataset of strings (fixed length, null-terminated, UTF-8), with a
  // description (units "1"): for many names, where one attribute would pass
  // HDF5's 64 KiB limit.
  void WriteStrings(const std::string& path, const std::vector<std::string>& values, const std::string& description);
  // String / number attribute on an object ("/" for the root).
  void SetAttribute(const std::string& object, const std::string& name, const std::string& value);
  void SetAttribute(const std::string& object, const std::string& name, double value);
  void SetAttribute(const std::string& object, const std::string& name, long long value);

  // Flushes, closes and renames the file into place.
  void Commit();

 private:
  void EnsureGroups(const std::string& path);
  std::filesystem::path target_;
  std::filesystem::path tmp_;
  Handle file_;
  bool committed_{false};
};

class Reader {
 public:
  // Opens `file`; throws InputError unless its root `flange_format` equals
  // `expected_kind` and `flange_format_version` <= max_version.
  Reader(const std::filesystem::path& file, const std::string& expected_kind, int max_version);

  int version() const { return version_; }
  bool HasObject(const std::string& path) const;
  // Every dataset's path ("/a/b"), in name order.
  std::vector<std::string> DatasetPaths() const;
  bool HasAttribute(const std::string& object, const std::string& name) const;
  Dataset ReadDataset(const std::string& path) const;
  // A 1-D dataset of finite values with at least min_size of them (and
  // exactly `size` unless that is kAnySize); InputError naming it otherwise.
  static constexpr std::size_t kAnySize = static_cast<std::size_t>(-1);
  std::vector<double> ReadVector(const std::string& path, std::size_t min_size = 0, std::size_t size = kAnySize) const;
  // A 1-D dataset of strings (WriteStrings) with exactly `size` entries
  // unless kAnySize; InputError naming it otherwise.
  std::vector<std::string> ReadStrings(const std::string& path, std::size_t size = kAnySize) const;
  std::string ReadStringAttribute(const std::string& object, const std::string& name) const;
  double ReadNumberAttribute(const std::string& object, const std::string& name) const;

 private:
  std::string file_name_;
  Handle file_;
  int version_{0};
};

// Format kind of an HDF5 file without validating it (empty if none).
std::string PeekFormatKind(const std::filesystem::path& file);

}  // namespace flange::h5
