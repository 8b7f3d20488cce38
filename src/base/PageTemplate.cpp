// Loading a page's template, partials and style sheet, and rendering it from a JSON context.
#include "base/PageTemplate.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <kainjow/mustache.hpp>

#include "base/EmbeddedResources.h"

namespace spacearm::base {
namespace {

namespace fs = std::filesystem;
namespace mstch = kainjow::mustache;
using nlohmann::json;

std::optional<std::string> readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return ss.str();
}

// The {{> name}} tags of a template.
std::vector<std::string> partialReferences(const std::string& text) {
  static const std::regex tag(R"(\{\{>\s*([^\s}]+)\s*\}\})");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator();
       ++it)
    names.push_back((*it)[1].str());
  return names;
}

bool containsStyleEnd(const std::string& css) {
  std::string lower(css.size(), '\0');
  std::transform(css.begin(), css.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find("</style") != std::string::npos;
}

// A context error: its JSON path (empty for the whole) and what is wrong.
struct ContextError {
  std::string path, message;
};

void checkNoPartialKeys(const json& value, const std::map<std::string, std::string>& partials,
                        const std::string& path) {
  if (value.is_object()) {
    for (const auto& [key, sub] : value.items()) {
      const std::string sub_path = path.empty() ? key : path + "." + key;
      if (partials.count(key))
        throw ContextError{sub_path,
                           "the key \"" + key + "\" is the name of a partial template; rename it"};
      checkNoPartialKeys(sub, partials, sub_path);
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      checkNoPartialKeys(value[i], partials, path + "[" + std::to_string(i) + "]");
  }
}

mstch::data toData(const json& v) {
  switch (v.type()) {
    case json::value_t::object: {
      mstch::data d{mstch::data::type::object};
      for (const auto& [key, sub] : v.items()) d.set(key, toData(sub));
      return d;
    }
    case json::value_t::array: {
      mstch::data d{mstch::data::type::list};
      for (const auto& sub : v) d.push_back(toData(sub));
      return d;
    }
    case json::value_t::string:
      return mstch::data{v.get<std::string>()};
    case json::value_t::boolean:
      return mstch::data{v.get<bool>()};
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return mstch::data{pageNumber(v)};
    case json::value_t::null:
      return mstch::data{false};
    default:
      throw ContextError{"", "binary data cannot be rendered"};
  }
}

}  // namespace

PageTemplateError::PageTemplateError(const std::string& template_name, const std::string& message)
    : std::runtime_error(template_name + ": " + message),
      template_name_(template_name),
      message_(message) {}

PageSources::PageSources(fs::path templates_dir, fs::path assets_dir)
    : templates_dir_(std::move(templates_dir)), assets_dir_(std::move(assets_dir)) {}

std::string PageSources::where(const std::string& relative) const {
  if (!templates_dir_) return "embedded:" + relative;
  return relative.rfind("templates/", 0) == 0
             ? (*templates_dir_ / relative.substr(std::strlen("templates/"))).string()
             : (*assets_dir_ / relative.substr(std::strlen("assets/"))).string();
}

std::optional<std::string> PageSources::read(const std::string& relative) const {
  if (!templates_dir_) {
    const auto bytes = embeddedResource(relative);
    return bytes ? std::optional<std::string>(std::string(*bytes)) : std::nullopt;
  }
  return readFile(where(relative));
}

std::map<std::string, std::string> PageSources::partials(const std::string& template_name) const {
  std::map<std::string, std::string> out;  // by name, in name order
  const std::string suffix = ".mustache";
  auto take = [&](const std::string& file) {
    if (file.size() <= suffix.size() ||
        file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
      return;
    const std::string name = file.substr(0, file.size() - suffix.size());
    const auto text = read("templates/partials/" + file);
    if (!text)
      throw PageTemplateError(template_name,
                              "cannot read the partial " + where("templates/partials/" + file));
    out[name] = *text;
  };
  if (!templates_dir_) {
    const std::string prefix = "templates/partials/";
    for (const auto& r : embeddedResources())
      if (r.path.rfind(prefix, 0) == 0) take(std::string(r.path.substr(prefix.size())));
    return out;
  }
  std::error_code ec;
  const fs::path dir = *templates_dir_ / "partials";
  if (fs::is_directory(dir, ec))
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file()) take(entry.path().filename().string());
  return out;
}

std::string pageNumber(const json& number) {
  if (number.is_number_unsigned()) return std::to_string(number.get<std::uint64_t>());
  if (number.is_number_integer()) return std::to_string(number.get<std::int64_t>());
  if (!number.is_number_float()) throw std::invalid_argument("formatNumber: not a number");
  const double x = number.get<double>();
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0) return "0";  // also -0
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 6);
  return std::string(buf, res.ptr);
}

struct PageTemplate::Parsed {
  explicit Parsed(const std::string& text) : tmpl(text) {}
  mstch::mustache tmpl;
};

PageTemplate::~PageTemplate() = default;
PageTemplate::PageTemplate(PageTemplate&&) noexcept = default;

PageTemplate::PageTemplate(const std::string& name, const PageSources& sources) : name_(name) {
  const auto found = sources.read("templates/" + name);
  if (!found)
    throw PageTemplateError(name, "cannot read the template " + sources.where("templates/" + name));
  const std::string& text = *found;

  partials_ = sources.partials(name);
  for (const auto& ref : partialReferences(text))
    if (!partials_.count(ref))
      throw PageTemplateError(name, "the partial \"" + ref + "\" does not exist (" +
                                        sources.where("templates/partials/" + ref + ".mustache") +
                                        ")");
  for (const auto& [partial_name, partial_text] : partials_)
    for (const auto& ref : partialReferences(partial_text))
      if (!partials_.count(ref))
        throw PageTemplateError(
            partial_name + ".mustache",
            "the partial \"" + ref + "\" does not exist (used by " + name + ")");

  const auto found_style = sources.read("assets/style.css");
  if (!found_style)
    throw PageTemplateError(name,
                            "cannot read the style sheet " + sources.where("assets/style.css"));
  style_ = *found_style;
  if (containsStyleEnd(style_))
    throw PageTemplateError(
        name, "the style sheet " + sources.where("assets/style.css") + " contains \"</style\"");

  parsed_ = std::make_unique<Parsed>(text);
  if (!parsed_->tmpl.is_valid()) throw PageTemplateError(name, parsed_->tmpl.error_message());
}

std::string PageTemplate::render(json context) const {
  mstch::data data;
  try {
    checkNoPartialKeys(context, partials_, "");
    context["style"] = style_;
    data = toData(context);
  } catch (const ContextError& e) {
    throw PageTemplateError(
        name_, "context" + (e.path.empty() ? std::string() : ": " + e.path) + ": " + e.message);
  }
  for (const auto& [partial_name, partial_text] : partials_) {
    const std::string body = partial_text;
    data.set(partial_name, mstch::data{mstch::partial{[body] { return body; }}});
  }
  std::string html = parsed_->tmpl.render(data);
  if (!parsed_->tmpl.is_valid()) throw PageTemplateError(name_, parsed_->tmpl.error_message());
  return html;
}

}  // namespace spacearm::base
