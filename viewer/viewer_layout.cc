#include "viewer/viewer_layout.h"

#include "dataset/layout.h"

namespace ft::viewer {
namespace fs = std::filesystem;

fs::path DataDir() { return "data"; }
fs::path DataStagingDir() { return ".data.staging"; }
fs::path IndexScript() { return "index.js"; }
fs::path ListPageScript(int page) {
  return fs::path("list") / ("p" + dataset::SceneId(page) + ".js");
}
fs::path SceneScript(const std::string& id) { return fs::path("scenes") / (id + ".js"); }

fs::path FutureScript(const std::string& id, int future) {
  return fs::path("scenes") / id / (dataset::FutureName(future) + ".js");
}

fs::path FutureDepthImage(const std::string& id, int future) {
  return fs::path("scenes") / id / (dataset::FutureName(future) + "_depth.png");
}

fs::path FutureFlowImage(const std::string& id, int future) {
  return fs::path("scenes") / id / (dataset::FutureName(future) + "_flow.png");
}

std::string UrlOf(const fs::path& relative) {
  static const char* kHex = "0123456789ABCDEF";
  std::string url;
  for (const char ch : relative.generic_string()) {
    const unsigned char c = static_cast<unsigned char>(ch);
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    if (plain) {
      url += ch;
    } else {
      url += '%';
      url += kHex[c >> 4];
      url += kHex[c & 15];
    }
  }
  return url;
}

std::string SceneAddress(const std::string& id) { return "#scene=" + UrlOf(id); }

std::string DefaultViewerSceneLink(const fs::path& dataset, const std::string& split,
                                   const std::string& id, const fs::path& from) {
  const fs::path page = dataset::DefaultViewerDir(dataset, split) / dataset::kViewerPage;
  std::error_code ec;
  if (!fs::is_regular_file(page, ec)) return "";
  const fs::path base = fs::weakly_canonical(from.empty() ? fs::path(".") : from, ec);
  if (ec) return "";
  const fs::path target = fs::weakly_canonical(page, ec);
  if (ec) return "";
  return UrlOf(target.lexically_relative(base)) + SceneAddress(id);
}

std::string DataScript(const std::string& function, const OrderedJson& value) {
  return function + "(" + value.dump(-1, ' ', false, OrderedJson::error_handler_t::replace) +
         ");\n";
}

}  // namespace ft::viewer
