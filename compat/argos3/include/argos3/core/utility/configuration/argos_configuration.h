#pragma once
// The configuration tree as ARGoS3 code reads it: TConfigurationNode (an XML element of the
// experiment file), TConfigurationNodeIterator over child elements, and the helpers GetNode,
// NodeExists, GetNodeAttribute(OrDefault), GetNodeText(OrDefault), SetNodeAttribute.
//
// Values are read from the attribute's text with FromString: numbers must be whole ("abc" is
// not 0, "300" is not a UInt8), bool is "true" or "false", vectors "x,y[,z]", ranges
// "min:max", colours by name or "r,g,b". A fault is a CARGoSException whose message names the
// file, the line, the element and the attribute: "foraging.argos:41: <wheel_turning>
// attribute 'max_speed': expected a number, found \"fast\"".
// ARGoS3's configuration headers bring these in (its XML parser's do); code relies on it.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <argos3/core/utility/configuration/argos_exception.h>
#include <argos3/core/utility/datatypes/datatypes.h>
#include <argos3/core/utility/string_utilities.h>

namespace tinyxml2 {
class XMLElement;
class XMLAttribute;
}  // namespace tinyxml2

namespace argos {

class CConfigurationNode;
namespace compat {
class CConfigurationStore;
}

using TConfigurationNode = CConfigurationNode;

// One XML element. Nodes handed out by reference (GetNode, iterators) live as long as the
// document's store, which every node of the document shares.
class CConfigurationNode {
 public:
  // An empty node: no element (Value() is "", it has no attributes and no children).
  CConfigurationNode();
  CConfigurationNode(const CConfigurationNode&);
  CConfigurationNode& operator=(const CConfigurationNode&);
  ~CConfigurationNode();

  bool IsValid() const { return m_pcElement != nullptr; }
  // The element's name.
  std::string Value() const;
  // Its text content ("" when none, or CARGoSException when b_throw_if_not_found).
  std::string GetText(bool b_throw_if_not_found = false) const;
  int Row() const;
  int Column() const { return 0; }
  const std::string& GetDocumentName() const;

  bool HasAttribute(const std::string& str_name) const;
  // The attribute's text; CARGoSException naming the file, line, element and attribute when
  // it is missing.
  std::string GetAttribute(const std::string& str_name) const;
  std::string GetAttributeOrDefault(const std::string& str_name, const std::string& str_default) const;
  void SetAttribute(const std::string& str_name, const std::string& str_value);
  void RemoveAttribute(const std::string& str_name);
  std::vector<std::string> GetAttributeNames() const;

  bool NoChildren() const;
  // The first child element (named str_value when not empty); nullptr when there is none and
  // b_throw_if_no_children is false.
  CConfigurationNode* FirstChildElement(const std::string& str_value = "", bool b_throw_if_no_children = true) const;
  CConfigurationNode* NextSiblingElement(const std::string& str_value = "", bool b_throw_if_no_siblings = true) const;
  CConfigurationNode* Parent() const;

  // Throws a CARGoSException located at this element (and attribute, when not empty).
  [[noreturn]] void Fail(const std::string& str_message, const std::string& str_attribute = "") const;
  // "file:line: <element>": where this node is, for messages.
  std::string Location() const;

  // For the layer: the node of an element, shared by everything that reads the document.
  static CConfigurationNode& Of(const tinyxml2::XMLElement* pc_element, const std::string& str_file);
  const tinyxml2::XMLElement* GetElement() const { return m_pcElement; }

 private:
  friend class compat::CConfigurationStore;
  CConfigurationNode(const tinyxml2::XMLElement* pc_element, std::shared_ptr<compat::CConfigurationStore> pc_store);
  const tinyxml2::XMLElement* m_pcElement;
  std::shared_ptr<compat::CConfigurationStore> m_pcStore;
};

// Iterates over the child elements of a node (those named str_value, when not empty):
//   TConfigurationNodeIterator it("entity");
//   for(it = it.begin(&t_node); it != it.end(); ++it) { it->Value(); GetNodeAttribute(*it, ...); }
class CConfigurationNodeIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = CConfigurationNode;
  using difference_type = std::ptrdiff_t;
  using pointer = CConfigurationNode*;
  using reference = CConfigurationNode&;

  explicit CConfigurationNodeIterator(const std::string& str_value = "") : m_strValue(str_value) {}
  CConfigurationNodeIterator begin(const CConfigurationNode* pc_parent) const;
  CConfigurationNodeIterator end() const { return CConfigurationNodeIterator(m_strValue); }

  CConfigurationNodeIterator& operator++();
  CConfigurationNodeIterator operator++(int) {
    CConfigurationNodeIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const CConfigurationNodeIterator& c) const { return m_pcNode == c.m_pcNode; }
  bool operator!=(const CConfigurationNodeIterator& c) const { return m_pcNode != c.m_pcNode; }
  CConfigurationNode& operator*() const;
  CConfigurationNode* operator->() const { return &**this; }
  CConfigurationNode* Get() const { return m_pcNode; }

 private:
  std::string m_strValue;
  CConfigurationNode* m_pcNode = nullptr;
};
using TConfigurationNodeIterator = CConfigurationNodeIterator;

// One attribute, as the attribute iterator shows it.
class CConfigurationAttribute {
 public:
  CConfigurationAttribute(std::string str_name, std::string str_value)
      : m_strName(std::move(str_name)), m_strValue(std::move(str_value)) {}
  const std::string& Name() const { return m_strName; }
  const std::string& Value() const { return m_strValue; }
  template <typename T>
  void GetValue(T* pt_value) const {
    *pt_value = FromString<T>(m_strValue);
  }

 private:
  std::string m_strName, m_strValue;
};

class CConfigurationAttributeIterator {
 public:
  CConfigurationAttributeIterator() = default;
  CConfigurationAttributeIterator begin(const CConfigurationNode* pc_node) const;
  CConfigurationAttributeIterator end() const { return CConfigurationAttributeIterator(); }
  CConfigurationAttributeIterator& operator++() {
    if (++m_unIndex >= m_vecAttributes.size()) *this = CConfigurationAttributeIterator();
    return *this;
  }
  bool operator==(const CConfigurationAttributeIterator& c) const {
    return m_vecAttributes.empty() == c.m_vecAttributes.empty() && m_unIndex == c.m_unIndex;
  }
  bool operator!=(const CConfigurationAttributeIterator& c) const { return !(*this == c); }
  const CConfigurationAttribute& operator*() const { return m_vecAttributes[m_unIndex]; }
  const CConfigurationAttribute* operator->() const { return &m_vecAttributes[m_unIndex]; }

 private:
  std::vector<CConfigurationAttribute> m_vecAttributes;
  size_t m_unIndex = 0;
};
using TConfigurationAttributeIterator = CConfigurationAttributeIterator;

inline bool NodeExists(TConfigurationNode& t_node, const std::string& str_tag) {
  return t_node.FirstChildElement(str_tag, false) != nullptr;
}

// The first child element named str_tag; CARGoSException naming the file and line otherwise.
TConfigurationNode& GetNode(TConfigurationNode& t_node, const std::string& str_tag);

// Appends a copy of t_child_node under t_parent_node.
void AddChildNode(TConfigurationNode& t_parent_node, TConfigurationNode& t_child_node);

namespace compat {
// Parses str_text as a T, rethrowing a fault as located at the node and attribute.
template <typename T>
void ReadValue(const TConfigurationNode& t_node, const std::string& str_attribute, const std::string& str_text,
               T& t_buffer) {
  try {
    t_buffer = FromString<T>(str_text);
  } catch (const CARGoSException& e) {
    t_node.Fail(e.what(), str_attribute);
  }
}
}  // namespace compat

template <typename T>
void GetNodeText(TConfigurationNode& t_node, T& t_buffer) {
  compat::ReadValue(t_node, "", t_node.GetText(true), t_buffer);
}
template <typename T>
void GetNodeTextOrDefault(TConfigurationNode& t_node, T& t_buffer, const T& t_default) {
  const std::string text = t_node.GetText(false);
  if (text.empty())
    t_buffer = t_default;
  else
    compat::ReadValue(t_node, "", text, t_buffer);
}

inline bool NodeAttributeExists(TConfigurationNode& t_node, const std::string& str_attribute) {
  return t_node.HasAttribute(str_attribute);
}

template <typename T>
void GetNodeAttribute(TConfigurationNode& t_node, const std::string& str_attribute, T& t_buffer) {
  compat::ReadValue(t_node, str_attribute, t_node.GetAttribute(str_attribute), t_buffer);
}
template <typename T>
void GetNodeAttributeOrDefault(TConfigurationNode& t_node, const std::string& str_attribute, T& t_buffer,
                               const T& t_default) {
  if (t_node.HasAttribute(str_attribute))
    compat::ReadValue(t_node, str_attribute, t_node.GetAttribute(str_attribute), t_buffer);
  else
    t_buffer = t_default;
}

template <typename T>
void SetNodeAttribute(TConfigurationNode& t_node, const std::string& str_attribute, const T& t_value) {
  t_node.SetAttribute(str_attribute, ToString(t_value));
}
inline void SetNodeAttribute(TConfigurationNode& t_node, const std::string& str_attribute, bool b_value) {
  t_node.SetAttribute(str_attribute, b_value ? "true" : "false");
}
inline void SetNodeAttribute(TConfigurationNode& t_node, const std::string& str_attribute, const char* str_value) {
  t_node.SetAttribute(str_attribute, str_value);
}
inline void RemoveNodeAttribute(TConfigurationNode& t_node, const std::string& str_attribute) {
  t_node.RemoveAttribute(str_attribute);
}

}  // namespace argos
