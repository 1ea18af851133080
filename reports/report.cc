#include "reports/report.h"

#include "core/error.h"
#include "dataset/manifest.h"
#include "viewer/viewer_layout.h"

namespace ft::reports {

void CheckReportOptions(const ReportOptions& options) {
  if (options.pictures < 0) throw InputError("pictures: expected a count >= 0");
}

Report MakeReport(benchmarks::BenchmarkResult result, const ReportOptions& options) {
  CheckReportOptions(options);
  Report report;
  report.options = options;
  const dataset::Manifest data = dataset::Manifest::Read(result.config.data);
  for (const benchmarks::SplitScore& split : result.splits) {
    report.pictures.push_back(SplitPictures(data, split, result.config.samples, options.pictures));
    // each pictured scene links to its page in the split's viewer, where one was written
    for (ScenePicture& p : report.pictures.back()) {
      p.viewer_link =
          viewer::DefaultViewerSceneLink(result.config.data, split.name, p.id, result.config.out);
    }
  }
  report.result = std::move(result);
  return report;
}

OrderedJson ConfigJson(const Report& report) {
  const benchmarks::RunConfig& c = report.result.config;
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
          {"pictures", report.options.pictures},
          {"skip_unavailable", c.skip_unavailable},
          {"title", report.options.title}};
}

}  // namespace ft::reports
