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

/// Thrown by a plugin's factory when one of its parameters is out of range (the host has already
/// checked the type): `key` is the parameter, `problem` what is wrong with its value. The host
/// turns it into a PluginParamError, and `lwm run` into a ConfigError naming where it was set.
class ParamError : public Error {
 public:
  ParamError(std::string key, std::string problem);
  ~ParamError() override;
  const std::string key, problem;
};

/// A factory refused a parameter's value: from a ParamError, or from any factory error whose
/// message names one of the plugin's declared parameters. Still a PluginLoadError.
class PluginParamError : public PluginLoadError {
 public:
  PluginParamError(Details d, std::string key, std::string problem);
  ~PluginParamError() override;
  const std::string key;      ///< the declared parameter
  const std::string problem;  ///< the factory's own words
};

/// Edit distance, used for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The candidate closest to `word`, or "" when none is plausibly meant.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);
/// What a task family throws for a task it lacks: "<family>: no task '<name>' (did you mean
/// '<closest>'?); known: <a>, <b>, ...", with the hint only when closest_name() finds one.
Error unknown_task_error(const std::string& family, const std::string& name,
                         const std::vector<std::string>& known);

}  // namespace lwm
