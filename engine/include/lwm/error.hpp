#pragma once
// Errors for user mistakes (bad config, missing plugin, bad asset). Broken invariants abort instead.
#include <stdexcept>
#include <string>
#include <vector>

namespace lwm {

/// Base of every error the host reports to a user. The message is complete: callers print what()
/// and never re-word it.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~Error() override;
};

/// A file the user wrote is wrong: names the file, the line and the key.
class ConfigError : public Error {
 public:
  ConfigError(std::string file, int line, std::string key, std::string problem);
  ~ConfigError() override;
  const std::string file, key, problem;
  const int line;
};

/// A plugin could not be found, loaded or created. Built where the failure happened.
class PluginLoadError : public Error {
 public:
  struct Details {
    std::string requested;              ///< "kind/name" or a path
    std::string reason;                 ///< one line: what went wrong
    std::string resolved_path;          ///< library tried, if any
    std::string loader_message;         ///< dlerror text / exception text, verbatim
    std::vector<std::string> searched;  ///< every folder searched, in order
    std::vector<std::string> available; ///< what exists of the requested kind
    std::string closest;                ///< closest available name, if any
  };
  explicit PluginLoadError(Details d);
  ~PluginLoadError() override;
  const Details details;
};

/// Edit distance, used for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The candidate closest to `word`, or "" when none is plausibly meant.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace lwm
