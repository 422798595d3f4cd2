#pragma once
// The configuration tree: a read-only view of one XML element of an experiment file, with
// checked, typed attribute getters. Every error names the file, the line, the element and the
// attribute, says what was expected and what was found ("abc" is not 0, 300 is not a uint8_t,
// NaN is not a length), and suggests the near miss for unknown names.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/math/vectors.h"
#include "common/utility/color.h"
#include "common/utility/errors.h"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
class XMLNode;
}  // namespace tinyxml2

namespace swarmanoid {

// An error in an experiment file: InputError with the location kept apart for tests and tools.
class ConfigError : public InputError {
 public:
  ConfigError(std::string file, int line, std::string element, std::string attribute,
              const std::string& what);
  ~ConfigError() override;
  const std::string& File() const { return file_; }
  int Line() const { return line_; }
  const std::string& Element() const { return element_; }
  const std::string& Attribute() const { return attribute_; }

 private:
  std::string file_;
  int line_;
  std::string element_;
  std::string attribute_;
};

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string NearestName(std::string_view word, const std::vector<std::string>& candidates);

class ConfigNode {
 public:
  ConfigNode() = default;
  ConfigNode(const tinyxml2::XMLElement* element, std::shared_ptr<const std::string> file);

  bool Valid() const { return element_ != nullptr; }
  std::string Name() const;
  int Line() const;
  const std::string& File() const { return *file_; }

  bool Has(std::string_view attribute) const;
  // The raw text of an attribute; fails when it is missing.
  std::string GetText(std::string_view attribute) const;
  std::vector<std::string> AttributeNames() const;

  // Typed getters. T is one of: std::string, bool, int, std::int64_t, unsigned, std::uint64_t,
  // std::uint8_t, double, math::Vector2, math::Vector3, math::Degrees, Color.
  // Without a default the attribute is required.
  template <typename T>
  T Get(std::string_view attribute) const;
  template <typename T>
  T Get(std::string_view attribute, const T& default_value) const {
    return Has(attribute) ? Get<T>(attribute) : default_value;
  }
  // Numbers within [min, max].
  template <typename T>
  T GetInRange(std::string_view attribute, const T& default_value, T min, T max) const;
  // A number > 0 (sizes, radii, rates).
  double GetPositive(std::string_view attribute, std::optional<double> default_value) const;
  // A vector whose every component is > 0.
  math::Vector3 GetPositiveVector3(std::string_view attribute,
                                   std::optional<math::Vector3> default_value) const;

  // Children.
  std::vector<ConfigNode> Children() const;
  std::vector<ConfigNode> Children(std::string_view name) const;
  std::optional<ConfigNode> Child(std::string_view name) const;
  ConfigNode RequiredChild(std::string_view name) const;

  // Fails on any attribute not in `allowed`, suggesting the nearest allowed name.
  void CheckAttributes(const std::vector<std::string>& allowed) const;
  // Fails on any child element not in `allowed`.
  void CheckChildren(const std::vector<std::string>& allowed) const;

  // Throws a ConfigError located at this element (and attribute, when given).
  [[noreturn]] void Fail(const std::string& message, std::string_view attribute = {}) const;

  const tinyxml2::XMLElement* Element() const { return element_; }

 private:
  const tinyxml2::XMLElement* element_ = nullptr;
  std::shared_ptr<const std::string> file_ = std::make_shared<const std::string>("<none>");
};

// An experiment file in memory: the parsed document, its name, and command-line overrides.
class ConfigDocument {
 public:
  ConfigDocument();
  ~ConfigDocument();
  ConfigDocument(ConfigDocument&&) noexcept;
  ConfigDocument& operator=(ConfigDocument&&) noexcept;

  // Parses a file; malformed XML is a ConfigError with the line of the first fault.
  static ConfigDocument LoadFile(const std::string& path);
  // Parses text; `name` stands for the file in messages.
  static ConfigDocument Parse(const std::string& text, const std::string& name);

  ConfigNode Root() const;
  const std::string& FileName() const { return *file_; }

  // Applies "path/to/element/@attribute=value" (a subset of XPath: steps are element names,
  // optionally with [N] (1-based) or [@attr='value']; the last step is @attribute). Creates the
  // attribute when the element exists; fails when no element matches.
  void ApplyOverride(const std::string& assignment);

  // The parsed document itself, for translation passes that rewrite it before loading (the
  // ARGoS3 layer's, simulator/compat_xml.h). Elements they insert report their parent's line.
  tinyxml2::XMLDocument& Xml();

  // Records a rewrite of Xml() that was just applied (a translation pass), so that Clone()
  // replays it, in order with the overrides.
  void RecordRewrite(std::function<void(ConfigDocument&)> replay);

  // A document of its own, parsed again from the same text with the same overrides and
  // rewrites, replayed in order: the same elements on the same lines. What a simulation keeps, so that the elements its plugins were
  // made from outlive the caller's document (Simulation::Reset makes them again).
  ConfigDocument Clone() const;

 private:
  std::unique_ptr<tinyxml2::XMLDocument> doc_;
  std::shared_ptr<const std::string> file_;
  std::shared_ptr<const std::string> text_;  // what was parsed
  std::vector<std::function<void(ConfigDocument&)>> edits_;  // overrides and rewrites, in order
};

}  // namespace swarmanoid
