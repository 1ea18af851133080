#include "benchmarks/runner/run_config.h"

namespace ft::benchmarks {

OrderedJson RunConfigJson(const RunConfig& c) {
  return {{"data", c.data.string()},
          {"methods", c.methods},
          {"trackers", c.trackers},
          {"samples", c.samples},
          {"splits", c.splits},
          {"out", c.out.string()},
          {"threads", c.threads},
          {"train_split", c.train_split},
          {"checkpoints", c.checkpoints.string()},
          {"fvmd_accel", c.fvmd_accel},
          {"clip_margin", c.clip_margin ? OrderedJson(*c.clip_margin) : OrderedJson()},
          {"seed", c.seed},
          {"skip_unavailable", c.skip_unavailable}};
}

}  // namespace ft::benchmarks
