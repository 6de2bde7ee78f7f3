#include "workbench/result/spec_check.h"

namespace sn {

const char* SpecVerdictName(SpecVerdict v) {
  switch (v) {
    case SpecVerdict::kPass:
      return "pass";
    case SpecVerdict::kFail:
      return "fail";
    case SpecVerdict::kInconclusive:
      return "inconclusive";
  }
  return "";
}

}  // namespace sn
