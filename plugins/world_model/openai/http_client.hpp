#pragma once
// One HTTP POST of a JSON body through libcurl, with the response's status, headers and body.
// Transport failures (no connection, timeout, reset) are reported, never thrown.
#include <map>
#include <string>
#include <vector>

namespace lwm::openai {

struct HttpRequest {
  std::string url;
  std::string body;
  std::vector<std::string> headers;  ///< "Name: value" lines (may hold a credential: never log)
  double timeout_s = 60.0;           ///< whole request
  double connect_timeout_s = 10.0;
  std::size_t max_body_bytes = 16u << 20;
};

struct HttpResponse {
  bool transport_ok = false;  ///< a complete HTTP response arrived (any status)
  bool timed_out = false;     ///< the transport failure was a timeout
  bool too_large = false;     ///< the body exceeded max_body_bytes (retrying will not help)
  std::string transport_error;  ///< libcurl's explanation when !transport_ok
  long status = 0;
  std::map<std::string, std::string> headers;  ///< names in lower case; the last value wins
  std::string body;
};

/// Sends the request. Loopback hosts never go through a proxy.
HttpResponse http_post(const HttpRequest& request);

}  // namespace lwm::openai
