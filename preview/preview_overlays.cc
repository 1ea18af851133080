#include "preview/preview_overlays.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ft::preview {

cv::Mat FlowToBgr(const float* flow, int width, int height, double max_magnitude) {
  const Image8 rgb = generator::FlowToRgb(flow, width, height, max_magnitude);
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb.pixels.data())), bgr,
               cv::COLOR_RGB2BGR);
  return bgr;
}

void MarkCollisions(const OrderedJson& events, int frame, double scale, cv::Mat* image) {
  for (const auto& e : events["collisions"]) {
    const int age = frame - e["frame"].get<int>();
    if (age < 0 || age > 2 || e["image_position"].is_null()) continue;
    const cv::Point2d centre(e["image_position"][0].get<double>() * scale,
                             e["image_position"][1].get<double>() * scale);
    const double fade = 1.0 - age / 3.0;
    cv::circle(*image, centre, static_cast<int>(std::lround(4 * scale + 3 * age * scale)),
               cv::Scalar(0, 220 * fade, 255 * fade), 2, cv::LINE_AA);
  }
}

}  // namespace ft::preview
