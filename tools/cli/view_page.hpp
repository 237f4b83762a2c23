#pragma once
// `lwm view`: the self-contained replay viewer page of a result folder (tools/cli/view_page.cpp).
#include <filesystem>
#include <string>

namespace lwm_cli {

/// The page: tools/viewer/view.html with three.js, the viewer and every replay of `result_dir`
/// inlined. Throws lwm::Error for a folder without replays, a bad replay or missing libraries.
std::string view_page(const std::filesystem::path& result_dir, const std::filesystem::path& viewer_dir);
/// Writes RESULT_DIR/view.html atomically and returns its path.
std::filesystem::path write_view_page(const std::filesystem::path& result_dir, const std::filesystem::path& viewer_dir);
/// Serves `page_file` on 127.0.0.1:port (0: any free port) until the process is stopped.
int serve_page(const std::filesystem::path& page_file, int port);

}  // namespace lwm_cli
