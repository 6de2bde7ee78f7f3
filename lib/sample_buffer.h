// A large, reusable, huge-page friendly buffer of float64 samples.
//
// Why not std::vector<double>: on these machines the first touch of fresh memory
// costs about 3 s/GB with 4 KiB pages and about 8x less with transparent huge
// pages. The buffer maps anonymous memory aligned to 2 MiB, asks for huge pages
// with madvise(MADV_HUGEPAGE), and is only re-mapped when it must grow, so one
// buffer per worker serves every channel of a recording.
#pragma once

#include <cstddef>
#include <span>

namespace sn {

class SampleBuffer {
 public:
  SampleBuffer() = default;
  explicit SampleBuffer(std::size_t size) { Resize(size); }
  ~SampleBuffer();
  SampleBuffer(const SampleBuffer&) = delete;
  SampleBuffer& operator=(const SampleBuffer&) = delete;
  SampleBuffer(SampleBuffer&& other) noexcept;
  SampleBuffer& operator=(SampleBuffer&& other) noexcept;

  /// Sets the logical size. Keeps the mapping (and its contents up to the old
  /// size) when the capacity suffices; otherwise maps a new, larger region.
  /// Throws std::bad_alloc when the memory cannot be had.
  void Resize(std::size_t size);

  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] std::size_t capacity() const { return capacity_; }
  [[nodiscard]] double* data() { return data_; }
  [[nodiscard]] const double* data() const { return data_; }
  [[nodiscard]] std::span<double> span() { return {data_, size_}; }
  [[nodiscard]] std::span<const double> span() const { return {data_, size_}; }
  double& operator[](std::size_t i) { return data_[i]; }
  const double& operator[](std::size_t i) const { return data_[i]; }

 private:
  void Release();
  double* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;  // in samples
  std::size_t mapped_bytes_ = 0;
};

}  // namespace sn
