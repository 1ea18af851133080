#pragma once
// The files of a viewer folder (`generate-dataset view`, viewer.h), stated once. Paths are
// relative to the folder, which holds the page; the page (page/viewer.js) builds only the
// index's and a scene's script name itself (a link names the scene by id) and reads every
// other path from the data scripts.
//
//   DIR/index.html                       the page (viewer_page.h): the same for every dataset
//   DIR/.lock                            the writer's lock, while it writes (core/writer_lock.h)
//   DIR/data/                            what the page shows of the split, replaced whole
//   DIR/data/index.js                    the split: sizes, outputs, the list's pages
//   DIR/data/list/pPPPPP.js              page P of the scene list, kListPageSize scenes
//   DIR/data/scenes/<id>.js              a scene: its scene.json, query objects, futures
//   DIR/data/scenes/<id>/fFFF.js         future F: tracks, visibility, its frames, collisions
//   DIR/data/scenes/<id>/fFFF_depth.png  its depth, the T frames stacked (outputs depth)
//   DIR/data/scenes/<id>/fFFF_flow.png   its forward flow as colour, stacked (outputs flow)
//   DIR/.data.staging/                   data/ while it is written, renamed into place
//
// Each script calls one function of the page (window.ftViewer.index, .page, .scene, .future)
// with one JSON value, so that a page opened from file:// loads it with a <script> tag.
#include <filesystem>
#include <string>

#include "core/json_io.h"

namespace ft::viewer {

// Scenes per page of the scene list.
inline constexpr int kListPageSize = 48;

std::filesystem::path DataDir();         // data
std::filesystem::path DataStagingDir();  // .data.staging
// The rest, relative to the data folder:
std::filesystem::path IndexScript();                                        // index.js
std::filesystem::path ListPageScript(int page);                             // list/pPPPPP.js
std::filesystem::path SceneScript(const std::string& id);                   // scenes/<id>.js
std::filesystem::path FutureScript(const std::string& id, int future);      // scenes/<id>/fFFF.js
std::filesystem::path FutureDepthImage(const std::string& id, int future);  // .../fFFF_depth.png
std::filesystem::path FutureFlowImage(const std::string& id, int future);   // .../fFFF_flow.png

// A relative path as a URL path: '/' separators, every byte but A-Z a-z 0-9 - . _ ~ / written
// as %XX (a dataset folder may hold spaces, '#' or '%').
std::string UrlOf(const std::filesystem::path& relative);

// The address of scene `id` in the page, to append to a link to index.html: "#scene=<id>".
std::string SceneAddress(const std::string& id);

// A link from the folder `from` to scene `id`'s page in the viewer of split `split` of the
// dataset at `dataset`, where `generate-dataset view` writes it by default
// (dataset::DefaultViewerDir), or "" when no viewer has been written there.
std::string DefaultViewerSceneLink(const std::filesystem::path& dataset, const std::string& split,
                                   const std::string& id, const std::filesystem::path& from);

// The text of a data script: `<function>(<value as compact JSON>);` and a newline (a byte that
// is not UTF-8 becomes U+FFFD).
std::string DataScript(const std::string& function, const OrderedJson& value);

}  // namespace ft::viewer
