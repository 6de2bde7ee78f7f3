#include "lib/sample_buffer.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstring>
#include <new>
#include <utility>

namespace sn {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;  // 2 MiB
// Small buffers are not worth a mapping of their own; they still use mmap so
// that one code path serves all sizes, rounded to a single 4 KiB page.
std::size_t RoundUp(std::size_t bytes, std::size_t to) { return (bytes + to - 1) / to * to; }
}  // namespace

SampleBuffer::~SampleBuffer() { Release(); }

SampleBuffer::SampleBuffer(SampleBuffer&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      capacity_(std::exchange(other.capacity_, 0)),
      mapped_bytes_(std::exchange(other.mapped_bytes_, 0)) {}

SampleBuffer& SampleBuffer::operator=(SampleBuffer&& other) noexcept {
  if (this != &other) {
    Release();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    capacity_ = std::exchange(other.capacity_, 0);
    mapped_bytes_ = std::exchange(other.mapped_bytes_, 0);
  }
  return *this;
}

void SampleBuffer::Release() {
  if (data_ != nullptr) munmap(data_, mapped_bytes_);
  data_ = nullptr;
  size_ = capacity_ = mapped_bytes_ = 0;
}

void SampleBuffer::Resize(std::size_t size) {
  if (size <= capacity_) {
    size_ = size;
    return;
  }
  const std::size_t bytes = size * sizeof(double);
  const bool huge = bytes >= kHugePage;
  const std::size_t mapped = huge ? RoundUp(bytes, kHugePage) : RoundUp(bytes, 4096);
  // Over-map by one huge page so the start can be aligned to 2 MiB, which the
  // kernel needs to back the region with huge pages.
  const std::size_t request = huge ? mapped + kHugePage : mapped;
  void* raw = mmap(nullptr, request, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  char* base = static_cast<char*>(raw);
  if (huge) {
    const auto addr = reinterpret_cast<std::uintptr_t>(base);
    const std::size_t lead = (kHugePage - addr % kHugePage) % kHugePage;
    if (lead > 0) munmap(base, lead);
    const std::size_t tail = request - lead - mapped;
    if (tail > 0) munmap(base + lead + mapped, tail);
    base += lead;
    madvise(base, mapped, MADV_HUGEPAGE);  // a hint: failure only costs speed
  }
  auto* fresh = reinterpret_cast<double*>(base);
  if (data_ != nullptr && size_ > 0) std::memcpy(fresh, data_, size_ * sizeof(double));
  Release();
  data_ = fresh;
  size_ = size;
  capacity_ = mapped / sizeof(double);
  mapped_bytes_ = mapped;
}

}  // namespace sn
