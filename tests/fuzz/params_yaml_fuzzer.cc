// libFuzzer target: the params/model YAML reader (workbench/params_yaml.h), as
// `simulate --model`, `validate --params` and `export` call it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_check.h"
#include "workbench/params_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto model = sn::ParseModelYaml(text, "fuzz.yaml");
  if (!model) sn::fuzz::CheckOneLine(model.error().message);
  return 0;
}
