// `lwm view RESULT_DIR`: one self-contained HTML page with three.js, the viewer script and every
// replay of the run inlined (tools/viewer/view.html is its template), and with --serve a small
// HTTP server for it on 127.0.0.1.
#include "view_page.hpp"

#include <lwm/atomic_file.hpp>
#include <lwm/error.hpp>
#include <lwm/replay.hpp>

#include <arpa/inet.h>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <netinet/in.h>
#include <sstream>
#include <sys/socket.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace lwm_cli {

namespace {

std::string slurp(const fs::path& file, const std::string& hint) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw lwm::Error("cannot read " + file.string() + hint);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

/// Text that goes inside a <script> element: no "</script" may end it early.
std::string script_safe(std::string s) {
  for (std::size_t at = 0; (at = s.find("</script", at)) != std::string::npos; at += 2) s.replace(at, 2, "<\\/");
  return s;
}

void fill(std::string& page, const std::string& marker, const std::string& text) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) throw lwm::Error("the viewer template has no " + marker);
  page.replace(at, marker.size(), text);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += {'\\', c};
    else if ((unsigned char)c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else out += c;
  }
  return out + "\"";
}

}  // namespace

std::string view_page(const fs::path& result_dir, const fs::path& viewer_dir) {
  const std::vector<fs::path> files = lwm::replay_files(result_dir);
  std::string list = "[";
  for (const fs::path& f : files) {
    const std::string bytes = slurp(f, "");
    lwm::decode_replay(bytes, f.string());  // a truncated or foreign file stops here, not in the browser
    if (list.size() > 1) list += ",\n";
    list += "{\"file\":" + json_string(f.filename().string()) + ",\"data\":\"" + base64(bytes) + "\"}";
  }
  list += "]";
  const std::string hint = ": run tools/install-deps (it installs three.js into tools/viewer/node_modules)";
  std::string page = slurp(viewer_dir / "view.html", "");
  fill(page, "/*LWM:THREE*/", script_safe(slurp(viewer_dir / "node_modules/three/build/three.min.js", hint)));
  fill(page, "/*LWM:ORBIT*/",
       script_safe(slurp(viewer_dir / "node_modules/three/examples/js/controls/OrbitControls.js", hint)));
  fill(page, "/*LWM:REPLAY_READER*/", script_safe(slurp(viewer_dir / "replay_reader.js", "")));
  fill(page, "/*LWM:VIEWER*/", script_safe(slurp(viewer_dir / "viewer.js", "")));
  fill(page, "/*LWM:TITLE*/", json_string(fs::absolute(result_dir).lexically_normal().filename().string()));
  fill(page, "/*LWM:REPLAYS*/", list);
  return page;
}

fs::path write_view_page(const fs::path& result_dir, const fs::path& viewer_dir) {
  const std::string page = view_page(result_dir, viewer_dir);
  const fs::path out = result_dir / "view.html";
  lwm::write_file_atomically(out, page);
  return out;
}

int serve_page(const fs::path& page_file, int port) {
  const std::string page = slurp(page_file, "");
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  if (s < 0) throw lwm::Error(std::string("cannot open a socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(s, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(s, 16) != 0) {
    const std::string why = std::strerror(errno);
    ::close(s);
    throw lwm::Error("cannot serve on 127.0.0.1:" + std::to_string(port) + ": " + why + " (try another --port)");
  }
  socklen_t len = sizeof addr;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&addr), &len);
  std::signal(SIGPIPE, SIG_IGN);
  std::printf("serving %s at http://127.0.0.1:%d/ (Ctrl-C stops)\n", page_file.c_str(), ntohs(addr.sin_port));
  std::fflush(stdout);
  const std::string head = "HTTP/1.1 200 OK\r\nContent-Type: text/html; charset=utf-8\r\nContent-Length: " +
                           std::to_string(page.size()) + "\r\nConnection: close\r\n\r\n";
  for (;;) {
    const int c = ::accept(s, nullptr, nullptr);
    if (c < 0) continue;
    char buf[4096];
    (void)::recv(c, buf, sizeof buf, 0);  // any request gets the page
    std::string reply = head + page;
    for (std::size_t at = 0; at < reply.size();) {
      const ssize_t n = ::send(c, reply.data() + at, reply.size() - at, 0);
      if (n <= 0) break;
      at += static_cast<std::size_t>(n);
    }
    ::close(c);
  }
}

}  // namespace lwm_cli
