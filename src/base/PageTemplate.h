// A page from a mustache template of templates/: its partials, the style sheet inlined, a JSON
// context; what the report's pages and the compare page render with.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace spacearm::base {

// A template, a partial or a style sheet that cannot be read or parsed, or a context that cannot
// be rendered. what() is "<template name>: <message>".
class PageTemplateError : public std::runtime_error {
 public:
  PageTemplateError(const std::string& template_name, const std::string& message);
  const std::string& templateName() const { return template_name_; }
  const std::string& message() const { return message_; }

 private:
  std::string template_name_, message_;
};

// Where "templates/...", "templates/partials/..." and "assets/style.css" are read from: the
// resources embedded in the program, or a folder of templates (and its partials/) and a folder
// holding style.css, read at each load (for working on templates without a rebuild).
class PageSources {
 public:
  PageSources() = default;  // embedded
  PageSources(std::filesystem::path templates_dir, std::filesystem::path assets_dir);

  // "templates/..." or "assets/..." as the embedded resource or the file it is in the folders.
  std::optional<std::string> read(const std::string& relative) const;
  // Its name in messages: "embedded:templates/x.mustache" or the file's path.
  std::string where(const std::string& relative) const;
  // Every templates/partials/<name>.mustache by name; `template_name` names the messages.
  std::map<std::string, std::string> partials(const std::string& template_name) const;

 private:
  std::optional<std::filesystem::path> templates_dir_, assets_dir_;  // none: embedded
};

// How a JSON number appears in a page ("3", "0.333333", "1.5e-07", "NaN", "inf").
std::string pageNumber(const nlohmann::json& number);

// templates/<name> loaded with every partial (each {{> name}} checked to exist) and
// assets/style.css (checked not to close its <style> element), parsed, ready to render.
class PageTemplate {
 public:
  // Throws PageTemplateError naming `name` (or the partial at fault).
  PageTemplate(const std::string& name, const PageSources& sources = {});
  ~PageTemplate();
  PageTemplate(PageTemplate&&) noexcept;

  const std::map<std::string, std::string>& partials() const { return partials_; }

  // The page for `context`, a JSON object: its strings HTML-escaped by the template's {{ }},
  // numbers as pageNumber() writes them, null as false; "style" set to the style sheet. Throws
  // PageTemplateError for a key that names a partial (a context string must never be taken for
  // a template) or data that cannot be rendered.
  std::string render(nlohmann::json context) const;

 private:
  struct Parsed;
  std::string name_;
  std::map<std::string, std::string> partials_;
  std::string style_;
  std::unique_ptr<Parsed> parsed_;
};

}  // namespace spacearm::base
