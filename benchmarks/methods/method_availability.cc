#include "benchmarks/methods/method_availability.h"

#include "dataset/layout.h"

namespace ft::benchmarks {

std::string NotRunReason(const ResolvedMethod& method, const EvalSplit& split) {
  if (!method.inputs.frame1 || split.keeps_frame1) return "";
  const std::string kept =
      split.frames_kept == "all"
          ? "was generated without the rgb output (generate it with --outputs listing rgb)"
          : "was kept with --frames " + split.frames_kept + " (generate it with --frames all)";
  return method.name + ": needs frame 1 of the true futures (" +
         dataset::FrameRgbPath(0, 1).string() + "); split '" + split.name + "' " + kept;
}

}  // namespace ft::benchmarks
