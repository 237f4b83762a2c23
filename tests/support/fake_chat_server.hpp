#pragma once
// A small HTTP/1.1 server for tests that speaks enough of the chat-completions protocol: it
// listens on 127.0.0.1 at a free port chosen by the kernel, answers each request with the next
// scripted reply (in order), and records what it received. One thread per connection, so a
// slow reply does not hold up the next request; stop() (or the destructor) ends every thread.
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace lwm_test {

class FakeChatServer {
 public:
  struct Seen {
    std::string request_line;                    ///< "POST /v1/chat/completions HTTP/1.1"
    std::map<std::string, std::string> headers;  ///< names in lower case
    std::string body;
    std::string raw;  ///< everything received on the connection
  };
  struct Reply {
    int status = 200;
    std::string body;
    std::vector<std::pair<std::string, std::string>> headers;
    double delay_s = 0.0;                         ///< wait before answering
    std::function<std::string(const Seen&)> make;  ///< when set, builds the body from the request
  };

  /// A chat-completions body whose first choice says `content`.
  static std::string chat(const std::string& content, const std::string& finish_reason = "stop") {
    nlohmann::json j = {
        {"id", "chatcmpl-test"},
        {"object", "chat.completion"},
        {"created", 1700000000},
        {"model", "test-model"},
        {"choices",
         {{{"index", 0},
           {"message", {{"role", "assistant"}, {"content", content}}},
           {"finish_reason", finish_reason}}}},
        {"usage", {{"prompt_tokens", 10}, {"completion_tokens", 20}, {"total_tokens", 30}}}};
    return j.dump();
  }
  /// An OpenAI-style error body.
  static std::string error(const std::string& message, const std::string& type,
                           const std::string& code) {
    nlohmann::json j = {{"error", {{"message", message}, {"type", type}, {"param", nullptr},
                                   {"code", code.empty() ? nlohmann::json() : nlohmann::json(code)}}}};
    return j.dump();
  }
  static Reply ok(const std::string& content) { return Reply{200, chat(content), {}, 0.0, {}}; }

  FakeChatServer() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) throw std::runtime_error("fake server: socket() failed");
    int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;  // the kernel picks a free port
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd_, 16) != 0) {
      ::close(fd_);
      throw std::runtime_error("fake server: bind/listen on 127.0.0.1 failed");
    }
    socklen_t len = sizeof addr;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    acceptor_ = std::thread([this] { accept_loop(); });
  }
  ~FakeChatServer() { stop(); }
  FakeChatServer(const FakeChatServer&) = delete;
  FakeChatServer& operator=(const FakeChatServer&) = delete;

  int port() const { return port_; }
  std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

  void push(Reply r) {
    std::lock_guard<std::mutex> lock(mutex_);
    script_.push_back(std::move(r));
  }
  std::vector<Seen> seen() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return seen_;
  }
  std::size_t requests() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return seen_.size();
  }
  std::size_t pending() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return script_.size();
  }
  /// Everything every connection sent, concatenated: what a server operator could log.
  std::string log() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string all;
    for (const Seen& s : seen_) all += s.raw;
    return all;
  }

  /// Stops accepting, wakes delayed replies, joins every thread; the port is closed afterwards.
  void stop() {
    if (stopping_.exchange(true)) return;
    wake_.notify_all();
    if (acceptor_.joinable()) acceptor_.join();
    std::vector<std::thread> workers;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      workers.swap(workers_);
    }
    for (auto& t : workers) t.join();
    ::close(fd_);
  }

 private:
  void accept_loop() {
    while (!stopping_) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) continue;
      const int client = ::accept(fd_, nullptr, nullptr);
      if (client < 0) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      workers_.emplace_back([this, client] { serve(client); });
    }
  }

  static std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
  }

  /// Reads one request; false when the peer went away or the server stops.
  bool read_request(int client, Seen* seen) {
    std::string data;
    char buf[4096];
    std::size_t header_end = std::string::npos;
    std::size_t need = 0;
    for (;;) {
      if (header_end != std::string::npos && data.size() >= header_end + 4 + need) break;
      pollfd p{client, POLLIN, 0};
      const int ready = ::poll(&p, 1, 20);
      if (stopping_) return false;
      if (ready <= 0) continue;
      const ssize_t n = ::recv(client, buf, sizeof buf, 0);
      if (n <= 0) return false;
      data.append(buf, static_cast<std::size_t>(n));
      if (header_end == std::string::npos) {
        header_end = data.find("\r\n\r\n");
        if (header_end != std::string::npos) {
          std::size_t line_start = data.find("\r\n") + 2;
          seen->request_line = data.substr(0, line_start - 2);
          while (line_start < header_end) {
            std::size_t line_end = data.find("\r\n", line_start);
            const std::string line = data.substr(line_start, line_end - line_start);
            const auto colon = line.find(':');
            if (colon != std::string::npos) {
              std::string value = line.substr(colon + 1);
              value.erase(0, value.find_first_not_of(' '));
              seen->headers[lower(line.substr(0, colon))] = value;
            }
            line_start = line_end + 2;
          }
          if (auto it = seen->headers.find("content-length"); it != seen->headers.end())
            need = std::stoul(it->second);
        }
      }
    }
    seen->body = data.substr(header_end + 4, need);
    seen->raw = data;
    return true;
  }

  void serve(int client) {
    Seen seen;
    if (!read_request(client, &seen)) {
      ::close(client);
      return;
    }
    Reply reply;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      seen_.push_back(seen);
      if (script_.empty()) {
        reply.status = 500;
        reply.body = error("fake server: no scripted reply left", "server_error", "");
        reply.headers = {{"x-should-retry", "false"}};
      } else {
        reply = script_.front();
        script_.pop_front();
      }
    }
    if (reply.delay_s > 0.0) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::duration<double>(reply.delay_s), [this] { return stopping_.load(); });
    }
    if (reply.make) reply.body = reply.make(seen);
    std::string out = "HTTP/1.1 " + std::to_string(reply.status) + " " +
                      (reply.status == 200 ? "OK" : "Error") + "\r\n";
    out += "Content-Type: application/json\r\n";
    out += "Content-Length: " + std::to_string(reply.body.size()) + "\r\n";
    out += "Connection: close\r\n";
    for (const auto& [k, v] : reply.headers) out += k + ": " + v + "\r\n";
    out += "\r\n" + reply.body;
    std::size_t sent = 0;
    while (sent < out.size()) {
      const ssize_t n = ::send(client, out.data() + sent, out.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) break;  // the client gave up (timeout): fine
      sent += static_cast<std::size_t>(n);
    }
    ::shutdown(client, SHUT_WR);
    ::close(client);
  }

  int fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Reply> script_;
  std::vector<Seen> seen_;
  std::thread acceptor_;
  std::vector<std::thread> workers_;
};

}  // namespace lwm_test
