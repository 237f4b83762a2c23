// `lwm render RESULT_DIR --episode K`: a replay's frames drawn offscreen (lwm/render.hpp) and
// piped as raw RGB to Debian's ffmpeg binary, which writes an MP4 video or PNG frames.
#include "render_video.hpp"

#include <lwm/error.hpp>
#include <lwm/render.hpp>
#include <lwm/replay.hpp>

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace fs = std::filesystem;

namespace lwm_cli {

namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string ffmpeg_binary() {
  for (const char* p : {"/usr/bin/ffmpeg", "/usr/local/bin/ffmpeg"})
    if (::access(p, X_OK) == 0) return p;
  throw lwm::Error("ffmpeg is not installed (tools/install-deps installs Debian's ffmpeg)");
}

/// Pipes every frame of `r` to `ffmpeg ... <output args>`; true when ffmpeg succeeded.
void pipe_frames(const lwm::Replay& r, const RenderArgs& a, const std::string& output_args) {
  const std::string task_family = r.task.substr(0, r.task.find('/'));
  const lwm::Camera camera = a.camera.empty() ? lwm::family_cameras(task_family).front()
                                              : lwm::family_camera(task_family, a.camera);
  lwm::SceneRenderer renderer(a.width, a.height);
  const double fps = a.fps > 0 ? a.fps : (r.control_dt > 0 ? 1.0 / r.control_dt : 25.0);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.4g", fps);
  const std::string cmd = quoted(ffmpeg_binary()) + " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                          std::to_string(a.width) + "x" + std::to_string(a.height) + " -r " + rate + " -i - " +
                          output_args;
  FILE* pipe = ::popen(cmd.c_str(), "w");
  if (pipe == nullptr) throw lwm::Error("cannot start ffmpeg: " + cmd);
  bool written = true;
  for (std::size_t k = 0; k < r.poses.size() && written; ++k) {
    const lwm::Image img = renderer.render(r.bodies, r.poses[k], camera);
    written = std::fwrite(img.rgb.data(), 1, img.rgb.size(), pipe) == img.rgb.size();
  }
  const int status = ::pclose(pipe);
  if (!written || status != 0) throw lwm::Error("ffmpeg failed writing the frames (" + cmd + ")");
}

}  // namespace

void parse_size(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 ||
      h < 16 || w > 4096 || h > 4096 || w % 2 != 0 || h % 2 != 0)
    throw lwm::Error("--size " + text + ": give WIDTHxHEIGHT, even numbers from 16 to 4096 (e.g. 640x480)");
  width = w;
  height = h;
}

fs::path replay_of_episode(const fs::path& result_dir, int episode) {
  for (const fs::path& f : lwm::replay_files(result_dir)) {
    if (f.filename().string().rfind("episode-", 0) != 0) continue;
    if (lwm::read_replay(f).episode == episode) return f;
  }
  throw lwm::Error(result_dir.string() + " has no replay of episode " + std::to_string(episode) +
                   " (its replays are in " + (result_dir / "replays").string() + ")");
}

int render_command(const RenderArgs& a) {
  if (a.out.empty() == a.png.empty()) throw lwm::Error("lwm render: give --out FILE.mp4 or --png DIR (one of them)");
  const fs::path file = a.replay.empty() ? replay_of_episode(a.dir, a.episode) : fs::path(a.dir) / "replays" / a.replay;
  const lwm::Replay r = lwm::read_replay(file);
  // Written under a temporary name and renamed when complete: never half a video or frame folder.
  if (!a.out.empty()) {
    const fs::path out = fs::absolute(a.out);
    const fs::path tmp = out.parent_path() / (".partial-" + std::to_string(::getpid()) + "-" + out.filename().string());
    fs::create_directories(out.parent_path());
    try {
      pipe_frames(r, a, "-c:v libx264 -pix_fmt yuv420p -f mp4 " + quoted(tmp.string()));
      fs::rename(tmp, out);
    } catch (...) {
      fs::remove(tmp);
      throw;
    }
    std::printf("video: %s (%zu frames, %dx%d)\n", out.c_str(), r.poses.size(), a.width, a.height);
  } else {
    const fs::path out = fs::absolute(a.png);
    if (fs::exists(out) && !fs::is_empty(out))
      throw lwm::Error("--png " + out.string() + " exists and is not empty: give a new folder");
    const fs::path tmp = out.parent_path() / (".partial-" + std::to_string(::getpid()) + "-" + out.filename().string());
    fs::create_directories(tmp);
    try {
      pipe_frames(r, a, "-start_number 0 -f image2 " + quoted((tmp / "frame-%04d.png").string()));
      if (fs::exists(out)) fs::remove(out);
      fs::rename(tmp, out);
    } catch (...) {
      fs::remove_all(tmp);
      throw;
    }
    std::printf("frames: %s/frame-0000.png ... (%zu frames, %dx%d)\n", out.c_str(), r.poses.size(), a.width, a.height);
  }
  return 0;
}

}  // namespace lwm_cli
