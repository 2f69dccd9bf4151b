#pragma once
// JSON text as wavedir reads it from users (configs, --set values, format files, transects):
// strict where nlohmann is lenient or obscure. Every failure is one JsonTextError (a
// ConfigError, exit 2) whose message starts with the source and says where:
//   "cfg.json:3:14: invalid JSON: ..."                      a syntax error, at line:column
//   "cfg.json: /train/lr: duplicate key 'lr'"               the last value would silently win
//   "cfg.json: /train/lr: number 1e400 is out of range"     beyond a double
#include <string>

#include <nlohmann/json.hpp>

#include "wavedir/core/error.hpp"

namespace wavedir {

class JsonTextError : public ConfigError {
 public:
  enum class Kind { Syntax, DuplicateKey, OutOfRange };
  JsonTextError(Kind kind, const std::string& message) : ConfigError(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// Parses `text`; `source` names it in errors (a path, or e.g. "--set train.lr").
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

// Reads the file at `path` and parses it as above; a file that cannot be read is a ConfigError
// naming it.
nlohmann::json parse_json_file(const std::string& path);

}  // namespace wavedir
