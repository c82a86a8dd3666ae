// The browser view's page, compiled in from service/view/ by
// service/CMakeLists.txt (roadtest_embed), so that the binary serves it
// without any file of the source tree.
#pragma once

namespace roadtest::service {

extern const char kViewIndexHtml[];  ///< service/view/index.html
extern const char kViewJs[];         ///< service/view/view.js
extern const char kViewCss[];        ///< service/view/view.css

}  // namespace roadtest::service
