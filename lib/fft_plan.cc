// FFTW plans: the only file of the project that includes fftw3.h.
#include "lib/fft_plan.h"

#include <fftw3.h>
#include <unistd.h>

#include <cassert>
#include <cstdio>
#include <map>
#include <mutex>
#include <utility>

namespace sn {
namespace {

// FFTW's planner, plan destruction and wisdom functions share global state and
// are not thread safe (FFTW manual section 5.4); fftw_execute* are.
std::mutex& PlannerMutex() {
  static std::mutex mutex;
  return mutex;
}

unsigned RigorFlags(FftRigor rigor) { return rigor == FftRigor::kMeasure ? FFTW_MEASURE : FFTW_ESTIMATE; }

}  // namespace

struct RealFftPlan::Impl {
  fftw_plan plan = nullptr;
  int in_alignment = 0;  // fftw_alignment_of the planning arrays
  int out_alignment = 0;
};

RealFftPlan::RealFftPlan(long long n, std::unique_ptr<Impl> impl) : n_(n), impl_(std::move(impl)) {}

RealFftPlan::~RealFftPlan() {
  if (impl_ && impl_->plan != nullptr) {
    const std::lock_guard<std::mutex> lock(PlannerMutex());
    fftw_destroy_plan(impl_->plan);
  }
}

Expected<std::shared_ptr<const RealFftPlan>> RealFftPlan::Get(long long n, FftRigor rigor) {
  if (n < 2) {
    return InputError("FFT size " + std::to_string(n) + " is too small; required >= 2");
  }
  if (n > static_cast<long long>(1) << 30) {
    return InputError("FFT size " + std::to_string(n) + " is too large; required <= 2^30");
  }
  const std::lock_guard<std::mutex> lock(PlannerMutex());
  static std::map<std::pair<long long, FftRigor>, std::shared_ptr<const RealFftPlan>> cache;
  const auto key = std::make_pair(n, rigor);
  if (auto it = cache.find(key); it != cache.end()) return it->second;

  // Plan on scratch arrays with AlignedBuffer's alignment (kMeasure overwrites
  // them while timing); later executions use the caller's arrays.
  AlignedBuffer<double> in(static_cast<std::size_t>(n));
  AlignedBuffer<std::complex<double>> out(static_cast<std::size_t>(n / 2 + 1));
  auto* out_c = reinterpret_cast<fftw_complex*>(out.data());
  auto impl = std::make_unique<Impl>();
  impl->plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in.data(), out_c, RigorFlags(rigor));
  if (impl->plan == nullptr) {
    return NumericalError("FFTW could not create a real-to-complex plan of size " + std::to_string(n));
  }
  impl->in_alignment = fftw_alignment_of(in.data());
  impl->out_alignment = fftw_alignment_of(reinterpret_cast<double*>(out.data()));
  std::shared_ptr<const RealFftPlan> plan(new RealFftPlan(n, std::move(impl)));
  cache.emplace(key, plan);
  return plan;
}

void RealFftPlan::Forward(std::span<const double> in, std::span<std::complex<double>> out) const {
  assert(static_cast<long long>(in.size()) == n_);
  assert(static_cast<long long>(out.size()) == output_size());
  // r2c out-of-place plans preserve their input by default (FFTW manual 4.3.2),
  // so the const_cast only adapts FFTW's non-const signature.
  double* in_p = const_cast<double*>(in.data());
  auto* out_p = reinterpret_cast<double*>(out.data());
  if (fftw_alignment_of(in_p) == impl_->in_alignment && fftw_alignment_of(out_p) == impl_->out_alignment) {
    fftw_execute_dft_r2c(impl_->plan, in_p, reinterpret_cast<fftw_complex*>(out_p));
    return;
  }
  AlignedBuffer<double> in_copy(in.size());
  AlignedBuffer<std::complex<double>> out_copy(out.size());
  for (std::size_t i = 0; i < in.size(); ++i) in_copy[i] = in[i];
  fftw_execute_dft_r2c(impl_->plan, in_copy.data(), reinterpret_cast<fftw_complex*>(out_copy.data()));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = out_copy[i];
}

Status ImportFftWisdom(const std::string& path) {
  const std::lock_guard<std::mutex> lock(PlannerMutex());
  if (fftw_import_wisdom_from_filename(path.c_str()) == 0) {
    return InputError("FFT wisdom file " + path + " cannot be read or is not FFTW wisdom");
  }
  return {};
}

Status ExportFftWisdom(const std::string& path) {
  const std::lock_guard<std::mutex> lock(PlannerMutex());
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long long>(getpid()));
  if (fftw_export_wisdom_to_filename(tmp.c_str()) == 0) {
    std::remove(tmp.c_str());
    return InputError("FFT wisdom file " + tmp + " cannot be written");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return InputError("FFT wisdom file " + path + " cannot be replaced");
  }
  return {};
}

}  // namespace sn
