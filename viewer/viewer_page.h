#pragma once
// The viewer's page, index.html: one self-contained file (its style and script inline, nothing
// fetched from a network) that reads the data scripts of its folder (viewer_layout.h). Built
// from viewer/page/ (viewer.html, viewer.css and the scripts load.js, draw.js, details.js,
// viewer.js; cmake/FtEmbedPage.cmake), so the page is the same for every dataset.
#include <string_view>

namespace ft::viewer {

std::string_view ViewerPageHtml();

}  // namespace ft::viewer
