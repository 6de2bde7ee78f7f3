// Reusable real-to-complex FFT plans (FFTW3 behind a pimpl: fftw3.h is included
// only by lib/fft_plan.cc).
//
// A plan for size n is made once per process (the planner is not thread safe,
// so creation, destruction and wisdom I/O hold one global mutex) and then
// executed on any number of buffers from any number of threads with FFTW's
// new-array execute interface. Buffers from AlignedBuffer have the alignment
// the plan was made with; other buffers work too, through a copy.
//
// References: M. Frigo, S. G. Johnson, "The design and implementation of
// FFTW3", Proc. IEEE 93(2), 2005; FFTW 3.3 manual, sections 4.6 ("New-array
// Execute Functions") and 5 ("Multi-threaded FFTW": thread safety).
#pragma once

#include <complex>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <span>
#include <string>
#include <type_traits>

#include "lib/error.h"

namespace sn {

/// How hard the FFTW planner searches. kMeasure times candidate algorithms
/// (about 0.1-1 s for n = 2^16 on first use; near free with imported wisdom) and
/// gives a plan some 10-30 % faster than kEstimate's heuristic choice.
enum class FftRigor { kEstimate, kMeasure };

/// Owning, zero-initialised array aligned to 64 bytes (a cache line; more than
/// the 16/32 bytes FFTW's SIMD codelets need), so every AlignedBuffer has the
/// alignment a RealFftPlan was created with.
template <typename T>
class AlignedBuffer {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  static constexpr std::size_t kAlignment = 64;
  AlignedBuffer() = default;
  explicit AlignedBuffer(std::size_t size) : size_(size) {
    if (size == 0) return;
    const std::size_t bytes = (size * sizeof(T) + kAlignment - 1) / kAlignment * kAlignment;
    void* p = std::aligned_alloc(kAlignment, bytes);
    if (p == nullptr) throw std::bad_alloc();
    data_.reset(static_cast<T*>(p));
    for (std::size_t i = 0; i < size; ++i) data_.get()[i] = T{};
  }
  [[nodiscard]] T* data() { return data_.get(); }
  [[nodiscard]] const T* data() const { return data_.get(); }
  [[nodiscard]] std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return data_.get()[i]; }
  const T& operator[](std::size_t i) const { return data_.get()[i]; }
  [[nodiscard]] std::span<T> span() { return {data_.get(), size_}; }
  [[nodiscard]] std::span<const T> span() const { return {data_.get(), size_}; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> data_;
  std::size_t size_ = 0;
};

/// Forward real-to-complex DFT of size n: X_k = sum_{j<n} x_j exp(-2 pi i j k / n),
/// k = 0 .. n/2 (unnormalised, FFTW's sign convention). Immutable after
/// creation; Forward() may be called concurrently from several threads.
class RealFftPlan {
 public:
  /// The process-wide cached plan for (n, rigor), created on first request.
  /// Fails (input error) for n < 2, or (numerical error) if FFTW cannot plan.
  /// Thread safe.
  static Expected<std::shared_ptr<const RealFftPlan>> Get(long long n, FftRigor rigor = FftRigor::kEstimate);

  ~RealFftPlan();
  RealFftPlan(const RealFftPlan&) = delete;
  RealFftPlan& operator=(const RealFftPlan&) = delete;

  [[nodiscard]] long long size() const { return n_; }
  /// n/2 + 1 complex outputs.
  [[nodiscard]] long long output_size() const { return n_ / 2 + 1; }

  /// out = DFT(in). Requires in.size() == size() and out.size() == output_size()
  /// (checked by assert only: this is the inner loop). `in` is not modified.
  /// Buffers whose alignment differs from the plan's go through an internal copy.
  void Forward(std::span<const double> in, std::span<std::complex<double>> out) const;

 private:
  struct Impl;
  RealFftPlan(long long n, std::unique_ptr<Impl> impl);
  long long n_ = 0;
  std::unique_ptr<Impl> impl_;
};

/// Adds the FFTW wisdom stored in `path` (made by ExportFftWisdom) to the
/// planner, so that kMeasure plans of known sizes are created without timing
/// runs. Fails (input error) when the file cannot be read or parsed. Call before
/// the first RealFftPlan::Get for the benefit to apply. Thread safe.
Status ImportFftWisdom(const std::string& path);

/// Writes the planner's accumulated wisdom to `path` (replaced atomically via a
/// temporary file). Fails (input error) when the file cannot be written.
Status ExportFftWisdom(const std::string& path);

}  // namespace sn
