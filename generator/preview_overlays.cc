#include "generator/preview_overlays.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ft::generator {

cv::Mat FlowToBgr(const float* flow, int width, int height, double max_magnitude) {
  cv::Mat hsv(height, width, CV_8UC3);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const float* f = flow + (static_cast<std::size_t>(j) * width + i) * 2;
      cv::Vec3b& px = hsv.at<cv::Vec3b>(j, i);
      if (!std::isfinite(f[0]) || !std::isfinite(f[1])) {
        px = cv::Vec3b(0, 0, 0);
        continue;
      }
      const double angle = std::atan2(f[1], f[0]);  // -pi .. pi
      const double s = std::min(1.0, std::hypot(f[0], f[1]) / max_magnitude);
      // OpenCV's 8-bit hue runs 0..180
      px = cv::Vec3b(static_cast<unsigned char>(std::fmod((angle + M_PI) / (2 * M_PI) * 180, 180)),
                     static_cast<unsigned char>(std::lround(255 * s)), 255);
    }
  }
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr;
}

Image8 FlowToRgb(const float* flow, int width, int height, double max_magnitude) {
  cv::Mat rgb;
  cv::cvtColor(FlowToBgr(flow, width, height, max_magnitude), rgb, cv::COLOR_BGR2RGB);
  Image8 image{width, height, 3, {}};
  image.pixels.assign(rgb.data, rgb.data + rgb.total() * rgb.elemSize());
  return image;
}

double MaxFlowMagnitude(const float* flow, std::size_t count) {
  double m = 1.0;
  for (std::size_t k = 0; k < count; ++k) {
    const double v = std::hypot(flow[2 * k], flow[2 * k + 1]);
    if (std::isfinite(v)) m = std::max(m, v);
  }
  return m;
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

}  // namespace ft::generator
