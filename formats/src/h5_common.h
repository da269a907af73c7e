// Helpers shared by the HDF5 writer and reader (formats/src/h5_writer.cc,
// h5_reader.cc): checked calls that throw InputError naming the file, and
// string attributes. Internal to formats.
#pragma once
#include <hdf5.h>

#include <string>

#include "flange/formats/h5file.h"

namespace flange::h5::detail {

// Silences HDF5's own stack printing; errors are reported by us. Once per
// thread: a thread-safe HDF5 keeps the setting per thread (a scan runs
// cases on a thread of its own).
void QuietErrors();

// An id that must be valid (else InputError naming the file and what).
Handle Check(hid_t id, const std::string& file, const std::string& what);
void CheckStatus(herr_t status, const std::string& file, const std::string& what);

void WriteStringAttr(hid_t obj, const std::string& name, const std::string& value, const std::string& file);
// An attribute must hold one value: reading an array into one would
// overrun the buffer.
void RequireScalar(hid_t attr, const std::string& name, const std::string& file, const std::string& where);
std::string ReadStringAttr(hid_t obj, const std::string& name, const std::string& file, const std::string& where);

}  // namespace flange::h5::detail
