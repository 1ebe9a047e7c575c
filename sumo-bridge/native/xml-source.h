#pragma once
/// @file
/// Reading SUMO XML files for the native traffic model: a loaded document that knows its file name
/// and turns a node into "file:line", and the check that every element and attribute is one the
/// native model understands (anything else would change behaviour and is rejected).

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include <pugixml.hpp>

namespace skyroad {
namespace native {

class XmlSource {
 public:
  /// Loads `path`; throws Error naming the file (and line, for malformed XML). `what` names the
  /// file's role in messages ("net-file", "route-file").
  XmlSource(const std::string& path, const std::string& what);

  const std::string& Path() const { return m_path; }
  pugi::xml_node Root() const { return m_doc.document_element(); }
  /// "path:line" of a node.
  std::string Where(const pugi::xml_node& node) const;
  /// Throws Error "path:line: <element>: message".
  [[noreturn]] void Fail(const pugi::xml_node& node, const std::string& message) const;
  /// Throws if `node` has an attribute not in `allowed`.
  void CheckAttributes(const pugi::xml_node& node,
                       std::initializer_list<const char*> allowed) const;
  /// A required attribute's value; throws naming the element when it is missing.
  std::string Required(const pugi::xml_node& node, const char* name) const;
  /// A number attribute, `fallback` if absent; throws when it is not a number.
  double Number(const pugi::xml_node& node, const char* name, double fallback) const;
  /// A required number attribute.
  double RequiredNumber(const pugi::xml_node& node, const char* name) const;
  /// An integer attribute in [lo, hi], `fallback` if absent; throws naming the attribute, its
  /// value and the range when it is not a whole number in range.
  int Integer(const pugi::xml_node& node, const char* name, int fallback, int lo, int hi) const;
  /// A required integer attribute in [lo, hi].
  int RequiredInteger(const pugi::xml_node& node, const char* name, int lo, int hi) const;

 private:
  std::string m_path;
  pugi::xml_document m_doc;
  std::vector<std::ptrdiff_t> m_lineStarts;  // byte offset of each line's start
};

/// Parses "x,y[,z] x,y[,z] ..." (a SUMO shape); returns false on malformed input.
bool ParseShape(const std::string& text, std::vector<double>& xyz);

/// Splits a whitespace-separated list.
std::vector<std::string> SplitWords(const std::string& text);

}  // namespace native
}  // namespace skyroad
