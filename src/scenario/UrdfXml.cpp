// Before a tree is built: a linear scan bounds the text's shape (TinyXML recurses once per level
// and checks each attribute against all before it), then libxml2 checks it is XML at all (TinyXML
// takes unquoted values and more). libxml2 only ever sees a text within the bounds.
#include "scenario/UrdfXml.h"

#include <libxml/parser.h>
#include <libxml/parserInternals.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>

#include "scenario/ScenarioError.h"

namespace spacearm::scenario {

namespace {

// A name from the file, cut (at a character) to a length a message can carry.
std::string shown(std::string_view name) {
  constexpr std::size_t kMax = 40;
  if (name.size() <= kMax) return std::string(name);
  std::size_t n = kMax;
  while (n > 0 && (static_cast<unsigned char>(name[n]) & 0xC0) == 0x80) --n;
  return std::string(name.substr(0, n)) + "...";
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool endsName(char c) {
  return isSpace(c) || c == '<' || c == '>' || c == '/' || c == '=' || c == '"' || c == '\'';
}

struct Where {
  int line = 1, column = 1;
};

// One pass over the text, each byte visited once: the elements' count, depth and attributes,
// and the DOCTYPE. It follows XML only as far as these need; what it skips or misreads in a
// text that is not XML, libxml2 reports after it.
class ShapeScan {
 public:
  ShapeScan(std::string_view text, const std::string& source, const UrdfArmLimits& limits)
      : t_(text), source_(source), limits_(limits) {}

  void run() {
    while (i_ < t_.size()) {
      const std::size_t lt = t_.find('<', i_);
      if (lt == std::string_view::npos) return;
      moveTo(lt);
      const Where at = here_;
      if (startsWith("<!--")) {
        skipPast("-->", 4);
      } else if (startsWith("<![CDATA[")) {
        skipPast("]]>", 9);
      } else if (startsWith("<?")) {
        skipPast("?>", 2);
      } else if (startsWith("<!DOCTYPE")) {
        doctype(at);
      } else if (startsWith("</")) {
        if (depth_ > 0) --depth_;
        skipPast(">", 2);
      } else if (startsWith("<!")) {
        skipPast(">", 2);
      } else {
        element(at);
      }
    }
  }

  // The DOCTYPE read to its end: [begin, end); begin == end when there is none.
  std::size_t doctype_begin = 0, doctype_end = 0;
  Where doctype_at;
  // A DOCTYPE holding something the scan does not follow, refused once libxml2 has had its say.
  std::optional<Where> unread_doctype;

 private:
  [[noreturn]] void fail(const Where& at, const std::string& key, const std::string& what) const {
    throw ScenarioError(source_, at.line, at.column, key, what);
  }

  bool startsWith(std::string_view s) const { return t_.substr(i_, s.size()) == s; }

  // Columns count characters (UTF-8 lead bytes); CR LF, CR and LF each end a line, as in XML.
  void advance() {
    const char c = t_[i_++];
    if (c == '\n' || (c == '\r' && (i_ == t_.size() || t_[i_] != '\n'))) {
      ++here_.line;
      here_.column = 1;
    } else if (c != '\r' && (static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      ++here_.column;
    }
  }
  void moveTo(std::size_t j) {
    j = std::min(j, t_.size());
    while (i_ < j) advance();
  }
  void skipSpace() {
    while (i_ < t_.size() && isSpace(t_[i_])) advance();
  }
  // Past the first `end` at least `from` bytes on, or to the end of the text.
  void skipPast(std::string_view end, std::size_t from) {
    const std::size_t j = t_.find(end, i_ + from);
    moveTo(j == std::string_view::npos ? t_.size() : j + end.size());
  }
  void skipQuoted() {
    const std::size_t j = t_.find(t_[i_], i_ + 1);
    moveTo(j == std::string_view::npos ? t_.size() : j + 1);
  }

  void element(const Where& at) {
    advance();  // '<'
    const std::size_t begin = i_;
    while (i_ < t_.size() && !endsName(t_[i_])) advance();
    const std::string key = "element <" + shown(t_.substr(begin, i_ - begin)) + ">";
    if (++elements_ > limits_.max_xml_elements)
      fail(at, key,
           "the file has more than " + std::to_string(limits_.max_xml_elements) +
               " elements; a URDF arm needs a few thousand at most");
    int attributes = 0;
    bool after_equals = false;  // a bare word there is a (badly quoted) value, not a name
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (isSpace(c)) {
        advance();
      } else if (c == '>') {
        advance();
        if (++depth_ > limits_.max_xml_depth)
          fail(at, key,
               "nested more than " + std::to_string(limits_.max_xml_depth) +
                   " elements deep; a URDF needs fewer than 10");
        return;
      } else if (c == '/') {
        advance();
        if (i_ < t_.size() && t_[i_] == '>') {
          advance();
          return;
        }
      } else if (c == '<') {
        return;
      } else if (c == '=') {
        advance();
        after_equals = true;
      } else if (c == '"' || c == '\'') {
        skipQuoted();
        after_equals = false;
      } else {
        if (!after_equals && ++attributes > limits_.max_xml_attributes)
          fail(at, key,
               "has more than " + std::to_string(limits_.max_xml_attributes) +
                   " attributes; a URDF element has at most 6");
        after_equals = false;
        while (i_ < t_.size() && !endsName(t_[i_])) advance();
      }
    }
  }

  // A markup declaration of the internal subset, to its '>'; whether it holds a quoted literal.
  bool declaration() {
    bool literal = false;
    while (i_ < t_.size() && t_[i_] != '>') {
      if (t_[i_] == '"' || t_[i_] == '\'') {
        skipQuoted();
        literal = true;
      } else if (t_[i_] == '%') {
        failParameterEntity(here_);
      } else {
        advance();
      }
    }
    if (i_ < t_.size()) advance();
    return literal;
  }

  [[noreturn]] void failParameterEntity(const Where& at) const {
    fail(at, "DOCTYPE",
         "refers to a parameter entity: a DOCTYPE with entity declarations or references is "
         "not accepted");
  }

  // <!DOCTYPE NAME> or <!DOCTYPE NAME [ declarations ]>. Accepted: element declarations,
  // attribute lists without defaults, notations, comments and processing instructions, none of
  // which changes what urdfdom reads.
  void doctype(const Where& at) {
    doctype_at = at;
    const std::size_t begin = i_;
    moveTo(i_ + 9);
    int words = 0;
    while (true) {
      skipSpace();
      if (i_ >= t_.size()) return;
      if (t_[i_] == '[' || t_[i_] == '>') break;
      const std::size_t word = i_;
      while (i_ < t_.size() && !isSpace(t_[i_]) && t_[i_] != '[' && t_[i_] != '>') advance();
      const std::string_view w = t_.substr(word, i_ - word);
      if (++words > 1) {
        if (w == "SYSTEM" || w == "PUBLIC")
          fail(at, "DOCTYPE",
               "names an external DTD (" + std::string(w) +
                   "): nothing outside the URDF file is read");
        unread_doctype = at;
        return;
      }
    }
    if (t_[i_] == '>') {
      advance();
      doctype_begin = begin;
      doctype_end = i_;
      return;
    }
    advance();  // '['
    while (true) {
      skipSpace();
      if (i_ >= t_.size()) return;
      const Where decl = here_;
      if (t_[i_] == ']') {
        advance();
        skipSpace();
        if (i_ < t_.size() && t_[i_] == '>') {
          advance();
          doctype_begin = begin;
          doctype_end = i_;
        } else {
          unread_doctype = decl;
        }
        return;
      }
      if (startsWith("<!--")) {
        skipPast("-->", 4);
      } else if (startsWith("<?")) {
        skipPast("?>", 2);
      } else if (startsWith("<!ENTITY")) {
        fail(decl, "DOCTYPE",
             "declares an entity: a DOCTYPE with entity declarations is not accepted (a URDF "
             "uses none, and their expansion can make a small file huge)");
      } else if (t_[i_] == '%') {
        failParameterEntity(decl);
      } else if (startsWith("<!ATTLIST")) {
        if (declaration())
          fail(decl, "DOCTYPE",
               "<!ATTLIST> gives an attribute a default value, which urdfdom would not apply: "
               "write the attribute on the element");
      } else if (startsWith("<!ELEMENT") || startsWith("<!NOTATION")) {
        declaration();
      } else {
        unread_doctype = decl;
        return;
      }
    }
  }

  std::string_view t_;
  const std::string& source_;
  const UrdfArmLimits& limits_;
  std::size_t i_ = 0;
  Where here_;  // of t_[i_]
  std::size_t elements_ = 0;
  int depth_ = 0;
};

// What libxml2 reports: its first error (a fatal one, that is a well-formedness error, if any),
// and whether an entity is declared.
struct XmlCheck {
  struct Error {
    int line = 0, column = 0;
    std::string message;
  };
  std::optional<Error> first_fatal, first;
  bool declares_entities = false;

  static XmlCheck& of(void* context) {
    return *static_cast<XmlCheck*>(static_cast<xmlParserCtxtPtr>(context)->_private);
  }
};

std::string oneLine(const char* message) {
  std::string s = message ? message : "";
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  constexpr std::size_t kMax = 300;
  if (s.size() > kMax) s = s.substr(0, kMax) + "...";
  return s;
}

// libxml2's push parser, fed in pieces and building no tree: one buffer of over 10 MB would be
// refused ("Huge input lookup"), and a tree of a large text would cost as much again as the two
// TinyXML builds after it. Returns whether the text declares an entity.
bool checkWellFormed(const std::string& text, const std::string& source) {
  static std::once_flag init;
  std::call_once(init, xmlInitParser);
  XmlCheck check;
  xmlSAXHandler sax{};
  sax.initialized = XML_SAX2_MAGIC;
  // Generic, as the handler's error parameter became const in later libxml2.
  sax.serror = [](void* context, auto* e) {
    XmlCheck& found = XmlCheck::of(context);
    // Undeclared namespace prefixes leave the text well-formed XML 1.0; urdfdom ignores them.
    if (e == nullptr || e->level < XML_ERR_ERROR || e->domain == XML_FROM_NAMESPACE) return;
    XmlCheck::Error error{e->line, e->int2, oneLine(e->message)};
    const auto* ctxt = static_cast<xmlParserCtxtPtr>(context);
    // At the end of the text, the push parser names an unclosed element "extra content".
    if (e->code == XML_ERR_DOCUMENT_END && ctxt->nameNr > 0 && ctxt->name)
      error.message =
          "Premature end of data in tag " + shown(reinterpret_cast<const char*>(ctxt->name));
    if (error.message.find("Huge input lookup") != std::string::npos)
      error.message += " (one comment, text or tag of over 10 MB)";
    if (!found.first) found.first = error;
    if (!found.first_fatal && e->level == XML_ERR_FATAL) found.first_fatal = error;
  };
  sax.entityDecl = [](void* context, const xmlChar*, int, const xmlChar*, const xmlChar*,
                      xmlChar*) { XmlCheck::of(context).declares_entities = true; };
  const std::unique_ptr<xmlParserCtxt, void (*)(xmlParserCtxtPtr)> ctxt(
      xmlCreatePushParserCtxt(&sax, nullptr, nullptr, 0, nullptr), xmlFreeParserCtxt);
  if (!ctxt) throw ScenarioError(source, 0, 0, "", "out of memory for the XML parser");
  ctxt->_private = &check;
  // No entity substitution (XML_PARSE_NOENT off), no external DTD (XML_PARSE_DTDLOAD off), no
  // network, libxml2's own size limits kept (XML_PARSE_HUGE off); read as UTF-8, as TinyXML does.
  xmlCtxtUseOptions(ctxt.get(), XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  xmlSwitchEncoding(ctxt.get(), XML_CHAR_ENCODING_UTF8);
  constexpr std::size_t kPiece = std::size_t{1} << 16;
  for (std::size_t at = 0; at < text.size() && ctxt->wellFormed; at += kPiece)
    xmlParseChunk(ctxt.get(), text.data() + at,
                  static_cast<int>(std::min(kPiece, text.size() - at)), 0);
  if (ctxt->wellFormed) xmlParseChunk(ctxt.get(), nullptr, 0, 1);
  if (ctxt->myDoc) {
    xmlFreeDoc(ctxt->myDoc);
    ctxt->myDoc = nullptr;
  }
  if (!ctxt->wellFormed) {
    const XmlCheck::Error e = check.first_fatal ? *check.first_fatal
                              : check.first     ? *check.first
                                                : XmlCheck::Error{1, 1, "cannot be parsed"};
    throw ScenarioError(source, std::max(e.line, 1), std::max(e.column, 1), "",
                        "not well-formed XML: " + e.message);
  }
  return check.declares_entities;
}

}  // namespace

std::string checkUrdfXml(const std::string& text, const std::string& source_name,
                         const UrdfArmLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    throw ScenarioError(source_name, 0, 0, "",
                        "is " + std::to_string(text.size()) + " bytes, over the limit of " +
                            std::to_string(limits.max_file_bytes >> 20) + " MiB for a URDF file");
  if (text.find('\0') != std::string::npos)
    throw ScenarioError(source_name, 0, 0, "", "holds a NUL byte: not a URDF (XML) file");
  if (text.find('<') == std::string::npos)
    throw ScenarioError(source_name, 0, 0, "", "holds no element: not a URDF (XML) file");
  ShapeScan scan(text, source_name, limits);
  scan.run();
  // The scan refuses entity declarations before libxml2 sees them; this holds if it missed one.
  if (checkWellFormed(text, source_name))
    throw ScenarioError(source_name, scan.doctype_at.line, scan.doctype_at.column, "DOCTYPE",
                        "declares an entity: a DOCTYPE with entity declarations is not accepted");
  if (scan.unread_doctype)
    throw ScenarioError(source_name, scan.unread_doctype->line, scan.unread_doctype->column,
                        "DOCTYPE",
                        "holds more than element declarations, attribute lists without defaults, "
                        "notations and comments, which is all a URDF's DOCTYPE may hold");
  if (scan.doctype_begin == scan.doctype_end) return text;
  // One space a character, so that columns after it on its last line stay where they were.
  std::string blanked = text.substr(0, scan.doctype_begin);
  for (std::size_t i = scan.doctype_begin; i < scan.doctype_end; ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r')
      blanked += c;
    else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80)
      blanked += ' ';
  }
  blanked.append(text, scan.doctype_end, std::string::npos);
  return blanked;
}

}  // namespace spacearm::scenario
