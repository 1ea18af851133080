#pragma once
// Whether a method can run on a split: what it reads besides frame 0 (MethodInputs) against what
// the split kept (docs/benchmark.md, "Methods that cannot run on a split"). A method that cannot
// is left out of that split's table and listed as not run, decided before any work starts.
#include <string>

#include "benchmarks/methods/method_registry.h"
#include "benchmarks/runner/eval_data.h"

namespace ft::benchmarks {

// "" when `method` can run on `split`; else "<method>: <why>" for the split's not-run list:
// "forecaster-2f: needs frame 1 of the true futures (frames/f000/rgb_00001.png); split
// 'eval-ood' was kept with --frames first (generate it with --frames all)".
std::string NotRunReason(const ResolvedMethod& method, const EvalSplit& split);

}  // namespace ft::benchmarks
