// A Ceres iteration callback that stops the solver when the call it runs in
// is interrupted (lib/interrupt.h). An exception must not cross Ceres, so
// the callback aborts the solve and the caller throws after it returns:
//   SolverInterrupt stop;
//   options.callbacks.push_back(&stop);
//   ceres::Solve(options, ...);
//   ThrowIfInterrupted();
#pragma once

#include <ceres/iteration_callback.h>

#include "lib/interrupt.h"

namespace sn {

class SolverInterrupt final : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return InterruptRequested() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
};

}  // namespace sn
