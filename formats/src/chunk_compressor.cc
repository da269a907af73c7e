#include "chunk_compressor.h"

#include <libdeflate.h>

#include <new>
#include <stdexcept>

namespace flange::h5 {

ChunkCompressor::ChunkCompressor(int level) : compressor_(libdeflate_alloc_compressor(level)) {
  if (compressor_ == nullptr) throw std::bad_alloc();
}

ChunkCompressor::~ChunkCompressor() { libdeflate_free_compressor(compressor_); }

const std::vector<unsigned char>& ChunkCompressor::Compress(const void* data, std::size_t count,
                                                            std::size_t element_size) {
  const std::size_t bytes = count * element_size;
  const auto* in = static_cast<const unsigned char*>(data);
  // HDF5's shuffle: byte k of element i goes to k * count + i
  shuffled_.resize(bytes);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t k = 0; k < element_size; ++k) shuffled_[k * count + i] = in[i * element_size + k];
  out_.resize(libdeflate_zlib_compress_bound(compressor_, bytes));
  const std::size_t n = libdeflate_zlib_compress(compressor_, shuffled_.data(), bytes, out_.data(), out_.size());
  if (n == 0) throw std::logic_error("libdeflate: output larger than its own bound");
  out_.resize(n);
  return out_;
}

}  // namespace flange::h5
