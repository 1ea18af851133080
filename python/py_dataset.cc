// The reader behind futuretracks.open_dataset(): the manifest and each scene's checked files
// through ft::dataset, so every error names the file as the C++ readers do. The .npy arrays
// are memory-mapped on the Python side (futuretracks/_dataset.py) and checked here.
#include <pybind11/stl.h>

#include <memory>

#include "dataset/layout.h"
#include "dataset/manifest.h"
#include "dataset/scene_files.h"
#include "python/bindings.h"
#include "python/py_arrays.h"

namespace ft::python {
namespace {

using dataset::Manifest;
using dataset::SceneFiles;
using dataset::SplitEntry;

// The split's sizes and scene list, for the Python side.
py::dict SplitInfo(const Manifest& manifest, const std::string& name) {
  const SplitEntry& s = manifest.Split(name);
  py::list scenes;
  for (const dataset::SceneEntry& e : s.scenes) {
    scenes.append(py::make_tuple(e.index, e.id, e.objects));
  }
  py::dict d;
  d["name"] = s.name;
  d["preset"] = s.preset;
  d["engine"] = s.engine;
  d["frames_kept"] = dataset::FramesKeptName(s.frames_kept);
  d["futures"] = s.futures;
  d["frames"] = s.frames;
  d["grid"] = s.grid;
  d["width"] = s.width;
  d["height"] = s.height;
  d["config"] = JsonToPython(s.config.dump());
  d["scenes"] = scenes;
  return d;
}

}  // namespace

void BindDataset(py::module_& m) {
  // the names of a scene's arrays (dataset/layout.h), so that the Python side spells none
  py::dict arrays;
  arrays["tracks"] = dataset::kTracksNpy;
  arrays["visible"] = dataset::kVisibleNpy;
  arrays["query_objects"] = dataset::kQueryObjectsNpy;
  arrays["poses"] = dataset::kPosesNpy;
  m.attr("_SCENE_ARRAYS") = arrays;

  py::class_<Manifest, std::shared_ptr<Manifest>>(m, "_Manifest",
                                                  "dataset.json, read and checked (internal)")
      .def(py::init([](const std::string& root) {
             return std::make_shared<Manifest>(Manifest::Read(root));
           }),
           py::arg("root"))
      .def_property_readonly("path", [](const Manifest& mf) { return mf.path().string(); })
      .def("split_names", &Manifest::SplitNames)
      .def("split_info", &SplitInfo, py::arg("name"))
      .def(
          "scene",
          [](const Manifest& mf, const std::string& split, std::size_t i) {
            const SplitEntry& s = mf.Split(split);
            if (i >= s.scenes.size()) throw py::index_error("scene position out of range");
            return SceneFiles(mf.root(), s, s.scenes[i]);
          },
          py::arg("split"), py::arg("position"));

  py::class_<SceneFiles>(m, "_SceneFiles", "one scene's files (internal)")
      .def_property_readonly("id", &SceneFiles::id)
      .def_property_readonly("index", &SceneFiles::index)
      .def_property_readonly("dir", [](const SceneFiles& s) { return s.dir().string(); })
      .def(
          "path", [](const SceneFiles& s, const std::string& f) { return s.Path(f).string(); },
          py::arg("file"))
      .def("check_exists", &SceneFiles::CheckExists)
      .def("scene_json", [](const SceneFiles& s) { return s.ReadSceneJson().dump(); })
      .def("image", [](const SceneFiles& s) { return ImageToNumpy(s.ReadImage()); })
      .def("mask", [](const SceneFiles& s) { return ImageToNumpy(s.ReadMask()); })
      .def("has_frame", &SceneFiles::HasFrame, py::arg("future"), py::arg("t"))
      .def("frame_path", [](const SceneFiles& s, int f,
                            int t) { return s.Path(dataset::FrameRgbPath(f, t)).string(); })
      .def(
          "frame",
          [](const SceneFiles& s, int f, int t) {
            return py::make_tuple(ImageToNumpy(s.ReadFrameRgb(f, t)),
                                  ImageToNumpy(s.ReadFrameMask(f, t)));
          },
          py::arg("future"), py::arg("t"))
      .def(
          "check_array",
          // the dtype and shape check of the C++ readers, for a mapped file's header
          [](const SceneFiles& s, const std::string& file, const std::string& dtype,
             const std::vector<std::int64_t>& shape) { s.CheckArray(file, dtype, shape); },
          py::arg("file"), py::arg("dtype"), py::arg("shape"))
      .def(
          "check_tracks_finite",
          [](const SceneFiles& s, const py::array_t<float, py::array::c_style>& tracks) {
            const float* data = tracks.data();
            const std::int64_t n = tracks.size();
            py::gil_scoped_release release;
            s.CheckTracksFinite(data, n);
          },
          py::arg("tracks"));
}

}  // namespace ft::python
