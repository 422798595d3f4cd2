// TConfigurationNode over swarmanoid's parsed document (TinyXML2). Every node handed out by
// reference lives in the document's store; a store lives as long as a node copy holds it.
#include <tinyxml2.h>

#include <map>
#include <mutex>
#include <sstream>

#include <argos3/core/utility/configuration/argos_configuration.h>

namespace argos {
namespace compat {

class CConfigurationStore {
 public:
  CConfigurationStore(const tinyxml2::XMLDocument* pc_document, std::string str_file)
      : m_pcDocument(pc_document), m_strFile(std::move(str_file)) {}

  // The node of an element of this document (made once, then always the same object).
  CConfigurationNode& NodeOf(const tinyxml2::XMLElement* pc_element, const std::shared_ptr<CConfigurationStore>& self) {
    std::lock_guard lock(m_cMutex);
    auto it = m_mapNodes.find(pc_element);
    if (it == m_mapNodes.end())
      it = m_mapNodes.emplace(pc_element, std::unique_ptr<CConfigurationNode>(new CConfigurationNode(pc_element, self))).first;
    return *it->second;
  }
  const std::string& File() const { return m_strFile; }
  void SetFile(const std::string& str_file) {
    if (m_strFile != str_file) m_strFile = str_file;
  }

 private:
  const tinyxml2::XMLDocument* m_pcDocument;
  std::string m_strFile;
  std::mutex m_cMutex;
  std::map<const tinyxml2::XMLElement*, std::unique_ptr<CConfigurationNode>> m_mapNodes;
};

namespace {

// The stores of the documents seen, one per document address, kept for the process's life: the
// nodes a store hands out by reference hold their store, so a store cannot end with its last
// user's copy, and its document's end is not signalled here. A document later parsed at the
// same address reuses the store: its nodes are keyed by element address and hold nothing but
// that address, so a node made for an earlier element at that address is the node of the new
// one; the file name is the new document's. So the table grows only with distinct addresses.
std::mutex g_stores_mutex;
std::map<const tinyxml2::XMLDocument*, std::shared_ptr<CConfigurationStore>>& Stores() {
  static auto* stores = new std::map<const tinyxml2::XMLDocument*, std::shared_ptr<CConfigurationStore>>();
  return *stores;
}

std::shared_ptr<CConfigurationStore> StoreOf(const tinyxml2::XMLElement* pc_element, const std::string& str_file) {
  const tinyxml2::XMLDocument* doc = pc_element->GetDocument();
  std::lock_guard lock(g_stores_mutex);
  auto& stores = Stores();
  if (auto it = stores.find(doc); it != stores.end()) {
    it->second->SetFile(str_file);
    return it->second;
  }
  auto store = std::make_shared<CConfigurationStore>(doc, str_file);
  stores[doc] = store;
  return store;
}

const std::string kNoFile = "<no file>";

int LineOf(const tinyxml2::XMLNode* pc_node) {
  for (; pc_node; pc_node = pc_node->Parent())
    if (pc_node->GetLineNum() != 0) return pc_node->GetLineNum();
  return 0;
}

}  // namespace
}  // namespace compat

CConfigurationNode::CConfigurationNode() : m_pcElement(nullptr) {}
CConfigurationNode::CConfigurationNode(const tinyxml2::XMLElement* pc_element,
                                       std::shared_ptr<compat::CConfigurationStore> pc_store)
    : m_pcElement(pc_element), m_pcStore(std::move(pc_store)) {}
CConfigurationNode::CConfigurationNode(const CConfigurationNode&) = default;
CConfigurationNode& CConfigurationNode::operator=(const CConfigurationNode&) = default;
CConfigurationNode::~CConfigurationNode() = default;

CConfigurationNode& CConfigurationNode::Of(const tinyxml2::XMLElement* pc_element, const std::string& str_file) {
  auto store = compat::StoreOf(pc_element, str_file);
  return store->NodeOf(pc_element, store);
}

std::string CConfigurationNode::Value() const { return m_pcElement ? m_pcElement->Name() : ""; }

std::string CConfigurationNode::GetText(bool b_throw_if_not_found) const {
  const char* text = m_pcElement ? m_pcElement->GetText() : nullptr;
  if (!text) {
    if (b_throw_if_not_found) Fail("expected a text content");
    return "";
  }
  return text;
}

int CConfigurationNode::Row() const { return compat::LineOf(m_pcElement); }

const std::string& CConfigurationNode::GetDocumentName() const {
  return m_pcStore ? m_pcStore->File() : compat::kNoFile;
}

std::string CConfigurationNode::Location() const {
  std::ostringstream out;
  out << GetDocumentName() << ":" << Row() << ": <" << Value() << ">";
  return out.str();
}

void CConfigurationNode::Fail(const std::string& str_message, const std::string& str_attribute) const {
  std::ostringstream out;
  out << Location();
  if (!str_attribute.empty()) out << " attribute '" << str_attribute << "'";
  out << ": " << str_message;
  throw CARGoSException(out.str());
}

bool CConfigurationNode::HasAttribute(const std::string& str_name) const {
  return m_pcElement && m_pcElement->Attribute(str_name.c_str()) != nullptr;
}

std::string CConfigurationNode::GetAttribute(const std::string& str_name) const {
  const char* value = m_pcElement ? m_pcElement->Attribute(str_name.c_str()) : nullptr;
  if (!value) Fail("missing (the element has no such attribute)", str_name);
  return value;
}

std::string CConfigurationNode::GetAttributeOrDefault(const std::string& str_name, const std::string& str_default) const {
  const char* value = m_pcElement ? m_pcElement->Attribute(str_name.c_str()) : nullptr;
  return value ? value : str_default;
}

void CConfigurationNode::SetAttribute(const std::string& str_name, const std::string& str_value) {
  if (!m_pcElement) THROW_ARGOSEXCEPTION("cannot set attribute '" << str_name << "' of an empty node");
  const_cast<tinyxml2::XMLElement*>(m_pcElement)->SetAttribute(str_name.c_str(), str_value.c_str());
}

void CConfigurationNode::RemoveAttribute(const std::string& str_name) {
  if (m_pcElement) const_cast<tinyxml2::XMLElement*>(m_pcElement)->DeleteAttribute(str_name.c_str());
}

std::vector<std::string> CConfigurationNode::GetAttributeNames() const {
  std::vector<std::string> names;
  if (m_pcElement)
    for (const tinyxml2::XMLAttribute* a = m_pcElement->FirstAttribute(); a; a = a->Next()) names.emplace_back(a->Name());
  return names;
}

bool CConfigurationNode::NoChildren() const { return !m_pcElement || m_pcElement->FirstChildElement() == nullptr; }

CConfigurationNode* CConfigurationNode::FirstChildElement(const std::string& str_value, bool b_throw) const {
  const tinyxml2::XMLElement* child =
      m_pcElement ? m_pcElement->FirstChildElement(str_value.empty() ? nullptr : str_value.c_str()) : nullptr;
  if (!child) {
    if (b_throw) Fail(str_value.empty() ? "expected a child element" : "expected a child element <" + str_value + ">");
    return nullptr;
  }
  return &m_pcStore->NodeOf(child, m_pcStore);
}

CConfigurationNode* CConfigurationNode::NextSiblingElement(const std::string& str_value, bool b_throw) const {
  const tinyxml2::XMLElement* next =
      m_pcElement ? m_pcElement->NextSiblingElement(str_value.empty() ? nullptr : str_value.c_str()) : nullptr;
  if (!next) {
    if (b_throw) Fail("expected a following element" + (str_value.empty() ? std::string() : " <" + str_value + ">"));
    return nullptr;
  }
  return &m_pcStore->NodeOf(next, m_pcStore);
}

CConfigurationNode* CConfigurationNode::Parent() const {
  const tinyxml2::XMLElement* parent =
      m_pcElement && m_pcElement->Parent() ? m_pcElement->Parent()->ToElement() : nullptr;
  return parent ? &m_pcStore->NodeOf(parent, m_pcStore) : nullptr;
}

CConfigurationNodeIterator CConfigurationNodeIterator::begin(const CConfigurationNode* pc_parent) const {
  CConfigurationNodeIterator it(m_strValue);
  if (pc_parent) it.m_pcNode = pc_parent->FirstChildElement(m_strValue, false);
  return it;
}

CConfigurationNodeIterator& CConfigurationNodeIterator::operator++() {
  if (m_pcNode) m_pcNode = m_pcNode->NextSiblingElement(m_strValue, false);
  return *this;
}

CConfigurationNode& CConfigurationNodeIterator::operator*() const {
  if (!m_pcNode) THROW_ARGOSEXCEPTION("dereferencing a TConfigurationNodeIterator past its end");
  return *m_pcNode;
}

CConfigurationAttributeIterator CConfigurationAttributeIterator::begin(const CConfigurationNode* pc_node) const {
  CConfigurationAttributeIterator it;
  if (pc_node && pc_node->GetElement())
    for (const tinyxml2::XMLAttribute* a = pc_node->GetElement()->FirstAttribute(); a; a = a->Next())
      it.m_vecAttributes.emplace_back(a->Name(), a->Value());
  return it;
}

TConfigurationNode& GetNode(TConfigurationNode& t_node, const std::string& str_tag) {
  CConfigurationNode* child = t_node.FirstChildElement(str_tag, false);
  if (!child) t_node.Fail("expected a child element <" + str_tag + ">");
  return *child;
}

void AddChildNode(TConfigurationNode& t_parent_node, TConfigurationNode& t_child_node) {
  auto* parent = const_cast<tinyxml2::XMLElement*>(t_parent_node.GetElement());
  const tinyxml2::XMLElement* child = t_child_node.GetElement();
  if (!parent || !child) THROW_ARGOSEXCEPTION("AddChildNode: both nodes must be elements of a document");
  parent->InsertEndChild(child->DeepClone(parent->GetDocument()));
}

}  // namespace argos
