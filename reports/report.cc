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
  OrderedJson j = benchmarks::RunConfigJson(report.result.config);
  // the report's own options, in the record's order
  OrderedJson out = OrderedJson::object();
  for (auto& [key, value] : j.items()) {
    if (key == "skip_unavailable") out["pictures"] = report.options.pictures;
    out[key] = std::move(value);
  }
  out["title"] = report.options.title;
  return out;
}

}  // namespace ft::reports
