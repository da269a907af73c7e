// Malformed variants of a real flange HDF5 file, for the readers' fuzz
// tests: every dataset deleted, cut to half, given a NaN, made 2-D or made
// a string; every attribute deleted, made an array of three, made NaN, or
// given the other type (string <-> number). Each variant is a fresh copy.
// FuzzH5File hands every variant of a file to a reader and expects a read
// or one InputError line naming the file, nothing else.
#pragma once
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "input_outcomes.h"

namespace flange::testing {

struct H5Object {
  std::string path;       // dataset path, or the object holding the attribute
  std::string attribute;  // empty for a dataset
};

inline herr_t CollectObjects(hid_t obj, const char* name, const H5O_info_t* info, void* out) {
  auto* list = static_cast<std::vector<H5Object>*>(out);
  const std::string path = std::string(name) == "." ? "/" : "/" + std::string(name);
  if (info->type == H5O_TYPE_DATASET) list->push_back({path, ""});
  const hid_t o = H5Oopen(obj, name, H5P_DEFAULT);
  const int n = H5Aget_num_attrs(o);
  for (int i = 0; i < n; ++i) {
    char buf[256];
    const hid_t a = H5Aopen_idx(o, static_cast<unsigned>(i));
    H5Aget_name(a, sizeof buf, buf);
    H5Aclose(a);
    const std::string attr = buf;
    // the format tag itself is checked by every reader's first line
    if (attr != "units" && attr != "description" && attr != "flange_format" && attr != "flange_format_version")
      list->push_back({path, attr});
  }
  H5Oclose(o);
  return 0;
}

inline std::vector<H5Object> ListObjects(const std::filesystem::path& file) {
  std::vector<H5Object> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5Ovisit(f, H5_INDEX_NAME, H5_ITER_INC, CollectObjects, &out);
  H5Fclose(f);
  return out;
}

inline std::vector<double> ReadAll(hid_t set) {
  const hid_t space = H5Dget_space(set);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (!v.empty()) H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  return v;
}

inline void WriteDoubles(hid_t loc, const std::string& path, const std::vector<double>& v,
                         const std::vector<hsize_t>& dims) {
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t set = H5Dcreate2(loc, path.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (!v.empty()) H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  const hid_t st = H5Tcopy(H5T_C_S1);
  H5Tset_size(st, 2);
  const hid_t ss = H5Screate(H5S_SCALAR);
  for (const char* a : {"units", "description"}) {
    const hid_t at = H5Acreate2(set, a, st, ss, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(at, st, "x");
    H5Aclose(at);
  }
  H5Sclose(ss);
  H5Tclose(st);
  H5Dclose(set);
  H5Sclose(space);
}

// Writes `v` over the values of an existing dataset of that size (flange's
// writers refuse what readers must refuse: this makes such a file).
inline void OverwriteDataset(const std::filesystem::path& file, const std::string& path, const std::vector<double>& v) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t set = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(set);
  H5Fclose(f);
}

// The mutation kinds, each applied to a fresh copy by Mutate.
enum class H5Mutation { kDelete, kHalf, kNaN, kTwoD, kArray, kString };

inline const char* MutationName(H5Mutation m) {
  const char* names[] = {"deleted", "half", "nan", "2-D", "array", "string/number swapped"};
  return names[static_cast<int>(m)];
}

// Copies `from` to `to` and applies m to object o; false when m does not
// apply to it (e.g. 2-D of an attribute).
inline bool Mutate(const std::filesystem::path& from, const std::filesystem::path& to, const H5Object& o,
                   H5Mutation m) {
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
  const hid_t f = H5Fopen(to.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  bool done = true;
  if (o.attribute.empty()) {
    const hid_t set = H5Dopen2(f, o.path.c_str(), H5P_DEFAULT);
    const hid_t type = H5Dget_type(set);
    const bool numeric = H5Tget_class(type) == H5T_FLOAT || H5Tget_class(type) == H5T_INTEGER;
    H5Tclose(type);
    std::vector<double> v = numeric ? ReadAll(set) : std::vector<double>{};
    H5Dclose(set);
    if (m == H5Mutation::kArray || !numeric) {
      done = m == H5Mutation::kDelete;
      if (done) H5Ldelete(f, o.path.c_str(), H5P_DEFAULT);
    } else {
      H5Ldelete(f, o.path.c_str(), H5P_DEFAULT);
      if (m == H5Mutation::kHalf) v.resize(v.size() / 2);
      if (m == H5Mutation::kNaN && !v.empty()) v[v.size() / 2] = NAN;
      if (m == H5Mutation::kHalf || m == H5Mutation::kNaN) WriteDoubles(f, o.path, v, {v.size()});
      if (m == H5Mutation::kTwoD) WriteDoubles(f, o.path, v, {v.size(), 1});
      if (m == H5Mutation::kString) {
        const hid_t st = H5Tcopy(H5T_C_S1);
        H5Tset_size(st, 4);
        const hid_t sp = H5Screate(H5S_SCALAR);
        const hid_t s2 = H5Dcreate2(f, o.path.c_str(), st, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Dwrite(s2, st, H5S_ALL, H5S_ALL, H5P_DEFAULT, "abc");
        H5Dclose(s2);
        H5Sclose(sp);
        H5Tclose(st);
      }
    }
  } else {
    const hid_t obj = H5Oopen(f, o.path.c_str(), H5P_DEFAULT);
    const hid_t a = H5Aopen(obj, o.attribute.c_str(), H5P_DEFAULT);
    const hid_t type = H5Aget_type(a);
    const bool is_string = H5Tget_class(type) == H5T_STRING;
    H5Tclose(type);
    H5Aclose(a);
    H5Adelete(obj, o.attribute.c_str());
    auto numbers = [&](const std::vector<double>& v) {
      const hsize_t n = v.size();
      const hid_t sp = v.size() == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
      const hid_t at = H5Acreate2(obj, o.attribute.c_str(), H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
      H5Awrite(at, H5T_NATIVE_DOUBLE, v.data());
      H5Aclose(at);
      H5Sclose(sp);
    };
    switch (m) {
      case H5Mutation::kDelete:
        break;
      case H5Mutation::kArray:
        numbers({1.0, 2.0, 3.0});
        break;
      case H5Mutation::kNaN:
        numbers({NAN});
        break;
      case H5Mutation::kString:
        if (is_string) {
          numbers({7.0});
        } else {
          const hid_t st = H5Tcopy(H5T_C_S1);
          H5Tset_size(st, 4);
          const hid_t sp = H5Screate(H5S_SCALAR);
          const hid_t at = H5Acreate2(obj, o.attribute.c_str(), st, sp, H5P_DEFAULT, H5P_DEFAULT);
          H5Awrite(at, st, "abc");
          H5Aclose(at);
          H5Sclose(sp);
          H5Tclose(st);
        }
        break;
      default:
        done = false;
    }
    H5Oclose(obj);
  }
  H5Fclose(f);
  return done;
}

// Mutates every `stride`-th object of `original` (of those whose path
// begins with one of `under`, when given) every way into a variant beside it
// and hands each to use(variant): a variant is read, or refused with an
// InputError of one line that names the variant's path; any other exception
// fails the test (a crash ends it).
template <class F>
InputOutcomes FuzzH5File(const std::filesystem::path& original, F use, std::size_t stride = 1,
                         const std::vector<std::string>& under = {}) {
  InputOutcomes o;
  const std::filesystem::path variant = original.parent_path() / ("variant_" + original.filename().string());
  std::vector<H5Object> objects = ListObjects(original);
  if (!under.empty())
    std::erase_if(objects, [&](const H5Object& obj) {
      for (const std::string& u : under)
        if (obj.path.rfind(u, 0) == 0) return false;
      return true;
    });
  for (std::size_t i = 0; i < objects.size(); i += stride) {
    const H5Object& obj = objects[i];
    for (auto m : {H5Mutation::kDelete, H5Mutation::kHalf, H5Mutation::kNaN, H5Mutation::kTwoD, H5Mutation::kArray,
                   H5Mutation::kString}) {
      if (!Mutate(original, variant, obj, m)) continue;
      const std::string what = original.filename().string() + " " + obj.path +
                               (obj.attribute.empty() ? "" : " @" + obj.attribute) + " " + MutationName(m);
      ExpectReadOrRefused(what, variant.string(), &o, [&] { use(variant); });
    }
  }
  std::filesystem::remove(variant);
  return o;
}

}  // namespace flange::testing
