#include "common/configuration/config_node.h"

#include <sys/stat.h>
#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>

namespace swarmanoid {
namespace {

std::string FormatLocation(const std::string& file, int line, const std::string& element,
                           const std::string& attribute, const std::string& what) {
  std::ostringstream out;
  out << file << ":" << line << ": ";
  if (!element.empty()) out << "<" << element << ">";
  if (!attribute.empty()) out << " attribute '" << attribute << "'";
  if (!element.empty() || !attribute.empty()) out << ": ";
  out << what;
  return out.str();
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitCommas(std::string_view s) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = s.find(',', start);
    parts.push_back(Trim(s.substr(start, comma == std::string_view::npos ? s.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return parts;
}

// Parses one finite double; nullopt for anything else ("abc", "1x", "nan", "inf").
std::optional<double> ParseDouble(std::string_view s) {
  s = Trim(s);
  if (s.empty()) return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  double value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

template <typename Int>
std::optional<Int> ParseInteger(std::string_view s) {
  s = Trim(s);
  if (s.empty()) return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  if (std::is_unsigned_v<Int> && !s.empty() && s.front() == '-') return std::nullopt;
  Int value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string element, std::string attribute,
                         const std::string& what)
    : InputError(CutQuotedValues(FormatLocation(file, line, element, attribute, what))),
      file_(std::move(file)),
      line_(line),
      element_(std::move(element)),
      attribute_(std::move(attribute)) {}

ConfigError::~ConfigError() = default;

std::string NearestName(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = EditDistance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  // Close means: at most a third of the word's letters changed (and at least one allowed).
  if (best_distance <= std::max<std::size_t>(1, word.size() / 3)) return best;
  return "";
}

ConfigNode::ConfigNode(const tinyxml2::XMLElement* element, std::shared_ptr<const std::string> file)
    : element_(element), file_(std::move(file)) {}

std::string ConfigNode::Name() const { return element_ ? element_->Name() : ""; }
int ConfigNode::Line() const {
  // An element a translation pass inserted has no line of its own: it reports the line of the
  // nearest element the file has (its parent's, usually).
  for (const tinyxml2::XMLNode* n = element_; n != nullptr; n = n->Parent())
    if (n->GetLineNum() != 0) return n->GetLineNum();
  return 0;
}

namespace {
// An attribute's value, or null: tinyxml2's Attribute(name) without making a C string of the
// name (the devices and controllers of thousands of robots read their elements at every load
// and reset).
const char* AttributeValue(const tinyxml2::XMLElement* element, std::string_view name) {
  if (!element) return nullptr;
  for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next())
    if (name == a->Name()) return a->Value();
  return nullptr;
}
}  // namespace

bool ConfigNode::Has(std::string_view attribute) const { return AttributeValue(element_, attribute) != nullptr; }

void ConfigNode::Fail(const std::string& message, std::string_view attribute) const {
  throw ConfigError(*file_, Line(), Name(), std::string(attribute), message);
}

std::string ConfigNode::GetText(std::string_view attribute) const {
  const char* v = AttributeValue(element_, attribute);
  if (!v) Fail("missing required attribute", attribute);
  return v;
}

std::vector<std::string> ConfigNode::AttributeNames() const {
  std::vector<std::string> names;
  if (!element_) return names;
  for (const tinyxml2::XMLAttribute* a = element_->FirstAttribute(); a; a = a->Next())
    names.emplace_back(a->Name());
  return names;
}

namespace {

[[noreturn]] void Expected(const ConfigNode& node, std::string_view attribute, const char* what,
                           const std::string& found) {
  node.Fail(std::string("expected ") + what + ", found \"" + found + "\"", attribute);
}

template <typename Int>
Int GetInteger(const ConfigNode& node, std::string_view attribute, const char* what) {
  const std::string text = node.GetText(attribute);
  auto v = ParseInteger<Int>(text);
  if (!v) Expected(node, attribute, what, text);
  return *v;
}

}  // namespace

template <>
std::string ConfigNode::Get<std::string>(std::string_view attribute) const {
  return GetText(attribute);
}

template <>
bool ConfigNode::Get<bool>(std::string_view attribute) const {
  const std::string text = GetText(attribute);
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  Expected(*this, attribute, "true or false", text);
}

template <>
int ConfigNode::Get<int>(std::string_view attribute) const {
  return GetInteger<int>(*this, attribute, "an integer");
}
template <>
std::int64_t ConfigNode::Get<std::int64_t>(std::string_view attribute) const {
  return GetInteger<std::int64_t>(*this, attribute, "an integer");
}
template <>
unsigned ConfigNode::Get<unsigned>(std::string_view attribute) const {
  return GetInteger<unsigned>(*this, attribute, "a non-negative integer");
}
template <>
std::uint64_t ConfigNode::Get<std::uint64_t>(std::string_view attribute) const {
  return GetInteger<std::uint64_t>(*this, attribute, "a non-negative integer");
}
template <>
std::uint8_t ConfigNode::Get<std::uint8_t>(std::string_view attribute) const {
  const std::string text = GetText(attribute);
  auto v = ParseInteger<unsigned>(text);
  if (!v || *v > 255) Expected(*this, attribute, "an integer in [0, 255]", text);
  return static_cast<std::uint8_t>(*v);
}

template <>
double ConfigNode::Get<double>(std::string_view attribute) const {
  const std::string text = GetText(attribute);
  auto v = ParseDouble(text);
  if (!v) Expected(*this, attribute, "a finite number", text);
  return *v;
}

template <>
math::Degrees ConfigNode::Get<math::Degrees>(std::string_view attribute) const {
  return math::Degrees(Get<double>(attribute));
}

template <>
math::Vector3 ConfigNode::Get<math::Vector3>(std::string_view attribute) const {
  const std::string text = GetText(attribute);
  const auto parts = SplitCommas(text);
  if (parts.size() != 3) Expected(*this, attribute, "3 comma-separated numbers (x,y,z)", text);
  math::Vector3 v;
  for (int i = 0; i < 3; ++i) {
    auto d = ParseDouble(parts[i]);
    if (!d) Expected(*this, attribute, "3 comma-separated finite numbers (x,y,z)", text);
    v[i] = *d;
  }
  return v;
}

template <>
math::Vector2 ConfigNode::Get<math::Vector2>(std::string_view attribute) const {
  const std::string text = GetText(attribute);
  const auto parts = SplitCommas(text);
  if (parts.size() != 2) Expected(*this, attribute, "2 comma-separated numbers (x,y)", text);
  math::Vector2 v;
  for (int i = 0; i < 2; ++i) {
    auto d = ParseDouble(parts[i]);
    if (!d) Expected(*this, attribute, "2 comma-separated finite numbers (x,y)", text);
    v[i] = *d;
  }
  return v;
}

template <>
Color ConfigNode::Get<Color>(std::string_view attribute) const {
  const std::string text = GetText(attribute);
  auto c = Color::Parse(text);
  if (!c) Expected(*this, attribute, "a colour name (red, green, ...) or r,g,b in [0, 255]", text);
  return *c;
}

template <typename T>
T ConfigNode::GetInRange(std::string_view attribute, const T& default_value, T min, T max) const {
  const T v = Get<T>(attribute, default_value);
  if (v < min || v > max) {
    std::ostringstream what;
    what << "expected a value in [" << +min << ", " << +max << "], found " << GetText(attribute);
    Fail(what.str(), attribute);
  }
  return v;
}

template double ConfigNode::GetInRange<double>(std::string_view, const double&, double, double) const;
template int ConfigNode::GetInRange<int>(std::string_view, const int&, int, int) const;
template unsigned ConfigNode::GetInRange<unsigned>(std::string_view, const unsigned&, unsigned,
                                                   unsigned) const;
template std::uint64_t ConfigNode::GetInRange<std::uint64_t>(std::string_view,
                                                             const std::uint64_t&, std::uint64_t,
                                                             std::uint64_t) const;
template std::int64_t ConfigNode::GetInRange<std::int64_t>(std::string_view, const std::int64_t&,
                                                           std::int64_t, std::int64_t) const;

double ConfigNode::GetPositive(std::string_view attribute, std::optional<double> default_value) const {
  if (!Has(attribute)) {
    if (default_value) return *default_value;
    Fail("missing required attribute", attribute);
  }
  const double v = Get<double>(attribute);
  if (!(v > 0.0)) Fail("expected a positive number, found " + GetText(attribute), attribute);
  return v;
}

math::Vector3 ConfigNode::GetPositiveVector3(std::string_view attribute,
                                             std::optional<math::Vector3> default_value) const {
  if (!Has(attribute)) {
    if (default_value) return *default_value;
    Fail("missing required attribute", attribute);
  }
  const math::Vector3 v = Get<math::Vector3>(attribute);
  if (!(v.x() > 0 && v.y() > 0 && v.z() > 0))
    Fail("expected 3 positive numbers, found \"" + GetText(attribute) + "\"", attribute);
  return v;
}

std::vector<ConfigNode> ConfigNode::Children() const {
  std::vector<ConfigNode> out;
  if (!element_) return out;
  for (auto* c = element_->FirstChildElement(); c; c = c->NextSiblingElement())
    out.emplace_back(c, file_);
  return out;
}

std::vector<ConfigNode> ConfigNode::Children(std::string_view name) const {
  std::vector<ConfigNode> out;
  if (!element_) return out;
  const std::string n(name);
  for (auto* c = element_->FirstChildElement(n.c_str()); c; c = c->NextSiblingElement(n.c_str()))
    out.emplace_back(c, file_);
  return out;
}

std::optional<ConfigNode> ConfigNode::Child(std::string_view name) const {
  if (!element_) return std::nullopt;
  auto* c = element_->FirstChildElement(std::string(name).c_str());
  if (!c) return std::nullopt;
  return ConfigNode(c, file_);
}

ConfigNode ConfigNode::RequiredChild(std::string_view name) const {
  auto c = Child(name);
  if (!c) Fail("missing required element <" + std::string(name) + ">");
  return *c;
}

void ConfigNode::CheckAttributes(const std::vector<std::string>& allowed) const {
  for (const auto& name : AttributeNames()) {
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string message = "unknown attribute";
    const std::string near = NearestName(name, allowed);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    else if (!allowed.empty()) {
      message += "; expected one of:";
      for (const auto& a : allowed) message += " " + a;
    } else {
      message += "; this element takes no attributes";
    }
    Fail(message, name);
  }
}

void ConfigNode::CheckChildren(const std::vector<std::string>& allowed) const {
  for (const auto& child : Children()) {
    const std::string name = child.Name();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string message = "unknown element <" + name + "> inside <" + Name() + ">";
    const std::string near = NearestName(name, allowed);
    if (!near.empty()) message += "; did you mean <" + near + ">?";
    else if (!allowed.empty()) {
      message += "; expected one of:";
      for (const auto& a : allowed) message += " <" + a + ">";
    }
    throw ConfigError(child.File(), child.Line(), name, "", message);
  }
}

// ---------------------------------------------------------------------------------------------

ConfigDocument::ConfigDocument()
    : doc_(std::make_unique<tinyxml2::XMLDocument>()),
      file_(std::make_shared<const std::string>("<none>")) {}
ConfigDocument::~ConfigDocument() = default;
ConfigDocument::ConfigDocument(ConfigDocument&&) noexcept = default;
ConfigDocument& ConfigDocument::operator=(ConfigDocument&&) noexcept = default;

namespace {

void CheckParsed(tinyxml2::XMLDocument& doc, const std::string& name) {
  if (doc.Error()) {
    std::string what = doc.ErrorStr() ? doc.ErrorStr() : "malformed XML";
    if (what.size() > 300) what = what.substr(0, 300) + "...";
    // TinyXML2's message repeats the line; keep the part after "Line number=N:" if present.
    throw ConfigError(name, doc.ErrorLineNum(), "", "", "malformed XML: " + what);
  }
  if (!doc.RootElement()) throw ConfigError(name, 1, "", "", "the file has no root element");
}

// The most attributes one element may have. TinyXML2 checks each attribute of an element
// against those before it, which is quadratic in their number (100,000 attributes took 40 s):
// a linear scan of the text refuses more before TinyXML2 parses it.
constexpr std::size_t kMaxAttributes = 1000;

void CheckAttributeCounts(std::string_view text, const std::string& name) {
  const std::size_t n = text.size();
  std::size_t i = 0;
  int line = 1;
  // Skips to just past `end`, counting lines; false when the text ends first.
  auto skip_past = [&](std::string_view end) {
    const std::size_t at = text.find(end, i);
    const std::size_t stop = at == std::string_view::npos ? n : at + end.size();
    for (; i < stop; ++i)
      if (text[i] == '\n') ++line;
    return at != std::string_view::npos;
  };
  while (i < n) {
    if (text[i] != '<') {
      if (text[i] == '\n') ++line;
      ++i;
      continue;
    }
    const std::string_view rest = text.substr(i);
    bool closed = true;
    if (rest.rfind("<!--", 0) == 0) closed = skip_past("-->");
    else if (rest.rfind("<![CDATA[", 0) == 0) closed = skip_past("]]>");
    else if (rest.rfind("<?", 0) == 0) closed = skip_past("?>");
    else if (rest.rfind("<!", 0) == 0 || rest.rfind("</", 0) == 0) closed = skip_past(">");
    else {
      // A start tag: its name, then one '=' per attribute outside quoted values.
      const int tag_line = line;
      std::size_t j = i + 1;
      while (j < n && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '>' && text[j] != '/') ++j;
      const std::string_view element = text.substr(i + 1, std::min<std::size_t>(j - i - 1, 200));
      std::size_t count = 0;
      char quote = 0;
      for (; j < n; ++j) {
        const char c = text[j];
        if (c == '\n') ++line;
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '=') {
          ++count;
        } else if (c == '>') {
          break;
        }
      }
      if (count > kMaxAttributes)
        throw ConfigError(name, tag_line, std::string(element), "",
                          "the element has " + std::to_string(count) + " attributes; at most " +
                              std::to_string(kMaxAttributes) + " are read");
      i = j + 1;
      continue;
    }
    if (!closed) return;  // TinyXML2 says what is wrong
  }
}

}  // namespace

ConfigDocument ConfigDocument::LoadFile(const std::string& path) {
  struct stat status {};
  std::ifstream in(path, std::ios::binary);
  if (!in || ::stat(path.c_str(), &status) != 0 || S_ISDIR(status.st_mode))
    throw InputError(path + ": cannot read the experiment file");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the experiment file");
  return Parse(text.str(), path);
}

ConfigDocument ConfigDocument::Parse(const std::string& text, const std::string& name) {
  ConfigDocument d;
  d.file_ = std::make_shared<const std::string>(name);
  CheckAttributeCounts(text, name);
  d.text_ = std::make_shared<const std::string>(text);
  d.doc_->Parse(d.text_->c_str(), d.text_->size());
  CheckParsed(*d.doc_, name);
  return d;
}

ConfigDocument ConfigDocument::Clone() const {
  if (!text_) return ConfigDocument();
  ConfigDocument d = Parse(*text_, *file_);
  for (const auto& edit : edits_) edit(d);
  return d;
}

ConfigNode ConfigDocument::Root() const { return ConfigNode(doc_->RootElement(), file_); }

tinyxml2::XMLDocument& ConfigDocument::Xml() { return *doc_; }

void ConfigDocument::RecordRewrite(std::function<void(ConfigDocument&)> replay) {
  edits_.push_back([replay = std::move(replay)](ConfigDocument& d) {
    replay(d);
    d.RecordRewrite(replay);
  });
}

void ConfigDocument::ApplyOverride(const std::string& assignment) {
  const auto fail = [&](const std::string& why) -> void {
    throw InputError("--set " + assignment + ": " + why);
  };
  // The value starts at the first '=' outside brackets ([@id='x'] holds one too).
  std::size_t eq = std::string::npos;
  int depth = 0;
  for (std::size_t i = 0; i < assignment.size() && eq == std::string::npos; ++i) {
    if (assignment[i] == '[') ++depth;
    else if (assignment[i] == ']') --depth;
    else if (assignment[i] == '=' && depth == 0) eq = i;
  }
  if (eq == std::string::npos) fail("expected path/to/element/@attribute=value");
  std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const auto at = path.rfind('@');
  if (at != std::string::npos && path.find(']', at) != std::string::npos) fail("the path must end with /@attribute");
  if (at == std::string::npos || at == path.size() - 1) fail("the path must end with /@attribute");
  const std::string attribute = path.substr(at + 1);
  path = path.substr(0, at);
  while (!path.empty() && path.back() == '/') path.pop_back();
  while (!path.empty() && path.front() == '/') path.erase(0, 1);

  // Walk the steps, keeping every matching element.
  std::vector<tinyxml2::XMLElement*> current = {doc_->RootElement()};
  std::istringstream steps(path);
  std::string step;
  bool first = true;
  while (std::getline(steps, step, '/')) {
    std::string name = step, predicate;
    if (auto b = step.find('['); b != std::string::npos) {
      if (step.back() != ']') fail("malformed step '" + step + "'");
      name = step.substr(0, b);
      predicate = step.substr(b + 1, step.size() - b - 2);
    }
    std::vector<tinyxml2::XMLElement*> next;
    if (first && (name == doc_->RootElement()->Name())) {
      next = current;  // the root may be named or omitted
    } else {
      for (auto* e : current)
        for (auto* c = e->FirstChildElement(name.c_str()); c; c = c->NextSiblingElement(name.c_str()))
          next.push_back(c);
    }
    first = false;
    if (!predicate.empty()) {
      std::vector<tinyxml2::XMLElement*> kept;
      if (predicate.front() == '@') {
        const auto peq = predicate.find('=');
        if (peq == std::string::npos) fail("malformed predicate [" + predicate + "]");
        const std::string pa = predicate.substr(1, peq - 1);
        std::string pv = predicate.substr(peq + 1);
        if (pv.size() >= 2 && (pv.front() == '\'' || pv.front() == '"')) pv = pv.substr(1, pv.size() - 2);
        for (auto* e : next)
          if (const char* a = e->Attribute(pa.c_str()); a && pv == a) kept.push_back(e);
      } else {
        auto index = ParseInteger<unsigned>(predicate);
        if (!index || *index == 0) fail("expected [N] with N >= 1 or [@attr='value']");
        if (*index <= next.size()) kept.push_back(next[*index - 1]);
      }
      next = kept;
    }
    current = next;
    if (current.empty()) fail("no element matches '" + step + "'");
  }
  for (auto* e : current) e->SetAttribute(attribute.c_str(), value.c_str());
  edits_.push_back([assignment](ConfigDocument& d) { d.ApplyOverride(assignment); });
}

}  // namespace swarmanoid
