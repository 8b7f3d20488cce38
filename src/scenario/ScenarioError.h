// A bad scenario input, located: file, line, column and the key that is wrong (line 0: the file
// as a whole, e.g. one that does not exist).
#pragma once

#include <stdexcept>
#include <string>

namespace spacearm::scenario {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key, const std::string& what)
      : std::runtime_error(
            file +
            (line > 0 ? ":" + std::to_string(line) + ":" + std::to_string(column) : std::string()) +
            ": " + (key.empty() ? std::string() : key + ": ") + what),
        file_(std::move(file)),
        detail_((key.empty() ? std::string() : key + ": ") + what),
        line_(line),
        column_(column),
        key_(std::move(key)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  // The message without its location ("key: what").
  const std::string& detail() const { return detail_; }

 private:
  std::string file_;
  std::string detail_;
  int line_, column_;
  std::string key_;
};

}  // namespace spacearm::scenario
