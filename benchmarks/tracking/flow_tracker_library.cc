// libft_flow_tracker.so: the `dis-flow` tracker's OpenCV side (benchmarks/tracking/flow_tracker.h).
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "benchmarks/tracking/flow_tracker.h"
#include "core/shared_library.h"
#include "core/version.h"

namespace ft::benchmarks {

namespace {

cv::Mat Grey(const Image8& rgb) {
  const cv::Mat view(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.pixels.data()));
  cv::Mat grey;
  cv::cvtColor(view, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

// The flow (CV_32FC2) at continuous image position (x, y): bilinear between the pixel
// centres (pixel (i, j) holds the flow of (i + 0.5, j + 0.5)), clamped at the border.
cv::Vec2f Sample(const cv::Mat& flow, double x, double y) {
  const double u = x - 0.5, v = y - 0.5;
  const int i0 = static_cast<int>(std::floor(u)), j0 = static_cast<int>(std::floor(v));
  const double a = u - i0, b = v - j0;
  const auto at = [&](int i, int j) {
    i = std::min(std::max(i, 0), flow.cols - 1);
    j = std::min(std::max(j, 0), flow.rows - 1);
    return flow.at<cv::Vec2f>(j, i);
  };
  const cv::Vec2f f = at(i0, j0) * static_cast<float>((1 - a) * (1 - b)) +
                      at(i0 + 1, j0) * static_cast<float>(a * (1 - b)) +
                      at(i0, j0 + 1) * static_cast<float>((1 - a) * b) +
                      at(i0 + 1, j0 + 1) * static_cast<float>(a * b);
  return f;
}

bool InImage(double x, double y, int width, int height) {
  return x >= 0 && y >= 0 && x < width && y < height;
}

TrackOutput TrackWithDisFlow(const TrackInput& input) {
  const int points = input.grid_y * input.grid_x;
  TrackOutput out;
  out.tracks.resize(static_cast<std::size_t>(input.frames) * points * 2);
  out.visible.assign(static_cast<std::size_t>(input.frames) * points, 0);
  std::copy(input.query.begin(), input.query.end(), out.tracks.begin());
  std::vector<double> x(points), y(points);
  std::vector<bool> inside(points);
  for (int p = 0; p < points; ++p) {
    x[p] = input.query[2 * p];
    y[p] = input.query[2 * p + 1];
    inside[p] = InImage(x[p], y[p], input.width, input.height);
    out.visible[p] = inside[p] ? 1 : 0;
  }

  // one forward and one backward flow per pair of consecutive frames
  const cv::Ptr<cv::DISOpticalFlow> dis =
      cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
  cv::Mat previous = Grey((*input.video)[0]);
  for (int t = 0; t + 1 < input.frames; ++t) {
    const cv::Mat next = Grey((*input.video)[t + 1]);
    cv::Mat forward, backward;
    dis->calc(previous, next, forward);
    dis->calc(next, previous, backward);
    for (int p = 0; p < points; ++p) {
      const std::size_t k = static_cast<std::size_t>(t + 1) * points + p;
      if (inside[p]) {
        const cv::Vec2f f = Sample(forward, x[p], y[p]);
        const double nx = x[p] + f[0], ny = y[p] + f[1];
        inside[p] = InImage(nx, ny, input.width, input.height);
        if (inside[p]) {
          x[p] = nx;
          y[p] = ny;
          const cv::Vec2f b = Sample(backward, nx, ny);
          const double ex = f[0] + b[0], ey = f[1] + b[1];
          const double f2 = f[0] * f[0] + f[1] * f[1], b2 = b[0] * b[0] + b[1] * b[1];
          out.visible[k] = ex * ex + ey * ey <= 0.01 * (f2 + b2) + 0.5 ? 1 : 0;
        }
      }
      out.tracks[2 * k] = static_cast<float>(x[p]);
      out.tracks[2 * k + 1] = static_cast<float>(y[p]);
    }
    previous = next;
  }
  return out;
}

const FlowTrackerApi kApi{&TrackWithDisFlow};

}  // namespace

}  // namespace ft::benchmarks

FT_LIBRARY_EXPORT const char* ft_library_version() { return ft::kVersion; }

FT_LIBRARY_EXPORT const ft::benchmarks::FlowTrackerApi* ft_flow_tracker_api() {
  return &ft::benchmarks::kApi;
}
