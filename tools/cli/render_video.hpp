#pragma once
// `lwm render`: videos and PNG frames of a recorded episode (tools/cli/render_video.cpp).
#include <filesystem>
#include <string>

namespace lwm_cli {

struct RenderArgs {
  std::string dir;       ///< result folder
  int episode = 0;       ///< planner episode
  std::string replay;    ///< or a file name in RESULT_DIR/replays (e.g. trace-00-policy.lwmr)
  std::string camera;    ///< a camera of the task's family; "" its first
  int width = 640, height = 480;
  double fps = 0;        ///< 0: real time (1 / control_dt)
  std::string out, png;  ///< an MP4 file, or a folder for frame-NNNN.png
};

/// "WxH" into width and height; lwm::Error for anything else.
void parse_size(const std::string& text, int& width, int& height);
/// The replay file of planner episode `episode`; lwm::Error when there is none.
std::filesystem::path replay_of_episode(const std::filesystem::path& result_dir, int episode);
int render_command(const RenderArgs& args);

}  // namespace lwm_cli
