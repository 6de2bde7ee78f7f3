#include "lib/fft_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace sn {
namespace {

// Direct O(n^2) DFT in long double, the reference for the plan.
std::vector<std::complex<double>> DirectDft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<std::complex<double>> out(n / 2 + 1);
  for (std::size_t k = 0; k <= n / 2; ++k) {
    long double re = 0.0L;
    long double im = 0.0L;
    for (std::size_t j = 0; j < n; ++j) {
      const long double a =
          -2.0L * std::numbers::pi_v<long double> * static_cast<long double>((j * k) % n) / static_cast<long double>(n);
      re += x[j] * std::cos(a);
      im += x[j] * std::sin(a);
    }
    out[k] = {static_cast<double>(re), static_cast<double>(im)};
  }
  return out;
}

std::vector<double> RandomVector(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<double> x(n);
  for (double& v : x) v = g(rng);
  return x;
}

// FFT rounding error grows like eps * log2(n) * ||x||_2 (Frigo & Johnson 2005,
// section on accuracy); allow 100 times that on unit-variance inputs.
double Tolerance(long long n) {
  const double nd = static_cast<double>(n);
  return 100.0 * 2.2e-16 * std::max(1.0, std::log2(nd)) * std::sqrt(nd);
}

TEST(RealFftPlan, MatchesDirectDftForPowerOfTwoAndOtherSizes) {
  for (long long n : {2LL, 12LL, 64LL, 1000LL, 997LL}) {
    auto plan = RealFftPlan::Get(n);
    ASSERT_TRUE(plan) << plan.error().message;
    EXPECT_EQ((*plan)->size(), n);
    EXPECT_EQ((*plan)->output_size(), n / 2 + 1);
    const auto x = RandomVector(static_cast<std::size_t>(n), 7);
    AlignedBuffer<double> in(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) in[i] = x[i];
    AlignedBuffer<std::complex<double>> out(static_cast<std::size_t>(n / 2 + 1));
    (*plan)->Forward(in.span(), out.span());
    const auto ref = DirectDft(x);
    for (std::size_t k = 0; k < ref.size(); ++k) {
      EXPECT_NEAR(out[k].real(), ref[k].real(), Tolerance(n)) << n << " " << k;
      EXPECT_NEAR(out[k].imag(), ref[k].imag(), Tolerance(n)) << n << " " << k;
    }
    // The input is preserved (r2c out-of-place).
    for (std::size_t i = 0; i < x.size(); ++i) ASSERT_EQ(in[i], x[i]);
  }
}

TEST(RealFftPlan, MisalignedBuffersGiveTheSameResult) {
  const long long n = 256;
  auto plan = RealFftPlan::Get(n, FftRigor::kMeasure);
  ASSERT_TRUE(plan);
  const auto x = RandomVector(n, 9);
  AlignedBuffer<double> in(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) in[i] = x[i];
  AlignedBuffer<std::complex<double>> out(n / 2 + 1);
  (*plan)->Forward(in.span(), out.span());
  // Shift by one double: alignment differs from the plan's, so the copy path runs.
  std::vector<double> shifted(x.size() + 1);
  for (std::size_t i = 0; i < x.size(); ++i) shifted[i + 1] = x[i];
  std::vector<std::complex<double>> out2(n / 2 + 2);
  (*plan)->Forward(std::span<const double>(shifted.data() + 1, x.size()),
                   std::span<std::complex<double>>(out2.data(), n / 2 + 1));
  for (std::size_t k = 0; k < static_cast<std::size_t>(n / 2 + 1); ++k) {
    EXPECT_EQ(out[k], out2[k]) << k;
  }
}

TEST(RealFftPlan, IsCachedAndUsableFromManyThreads) {
  auto a = RealFftPlan::Get(4096);
  auto b = RealFftPlan::Get(4096);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->get(), b->get());
  const auto x = RandomVector(4096, 3);
  AlignedBuffer<double> in(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) in[i] = x[i];
  AlignedBuffer<std::complex<double>> ref(2049);
  (*a)->Forward(in.span(), ref.span());
  std::vector<int> mismatches(4, 0);
  {
    std::vector<std::jthread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&, t] {
        AlignedBuffer<std::complex<double>> out(2049);
        for (int rep = 0; rep < 50; ++rep) {
          // Planning other sizes concurrently must be safe too.
          auto other = RealFftPlan::Get(128 + 16 * t + rep % 3);
          if (!other) ++mismatches[t];
          (*a)->Forward(in.span(), out.span());
          for (std::size_t k = 0; k < 2049; ++k) {
            if (out[k] != ref[k]) ++mismatches[t];
          }
        }
      });
    }
  }
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

TEST(RealFftPlan, RejectsTooSmallSize) {
  auto plan = RealFftPlan::Get(1);
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kInput);
}

TEST(FftWisdom, RoundTripsThroughAFile) {
  ASSERT_TRUE(RealFftPlan::Get(512, FftRigor::kMeasure));
  const std::string path = ::testing::TempDir() + "/sn_fft_wisdom_test.txt";
  auto st = ExportFftWisdom(path);
  ASSERT_TRUE(st) << st.error().message;
  st = ImportFftWisdom(path);
  EXPECT_TRUE(st) << st.error().message;
  std::remove(path.c_str());
  auto missing = ImportFftWisdom(path);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::kInput);
}

}  // namespace
}  // namespace sn
