// libFuzzer target: the results.json codec (workbench/result/run_result_json.h),
// as `fleet`, Python's read_results and the round-trip test use it. A refused
// input is one line; an accepted one must be lossless from then on: its text,
// read again, writes the same bytes.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "tests/fuzz/fuzz_check.h"
#include "workbench/result/run_result_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto result = sn::ParseRunResult(text, "fuzz.json");
  if (!result) {
    sn::fuzz::CheckOneLine(result.error().message);
    return 0;
  }
  const std::string written = sn::RunResultText(*result);
  auto again = sn::ParseRunResult(written, "written.json");
  sn::fuzz::Check(again.has_value(), "what the codec wrote does not read back",
                  again ? std::string_view() : std::string_view(again.error().message));
  sn::fuzz::Check(again && sn::RunResultText(*again) == written, "write, read, write changed the bytes", written);
  return 0;
}
