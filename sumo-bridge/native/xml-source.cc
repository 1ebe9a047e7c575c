#include "sumo-bridge/native/xml-source.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace skyroad {
namespace native {

XmlSource::XmlSource(const std::string& path, const std::string& what) : m_path(path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(what + " '" + path + "': no such file");
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  m_lineStarts.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') m_lineStarts.push_back(static_cast<std::ptrdiff_t>(i + 1));
  }
  const pugi::xml_parse_result result = m_doc.load_buffer(text.data(), text.size());
  if (!result) {
    const auto it = std::upper_bound(m_lineStarts.begin(), m_lineStarts.end(), result.offset);
    throw Error(path + ":" + std::to_string(it - m_lineStarts.begin()) + ": malformed " + what +
                ": " + result.description());
  }
}

std::string XmlSource::Where(const pugi::xml_node& node) const {
  const auto it = std::upper_bound(m_lineStarts.begin(), m_lineStarts.end(), node.offset_debug());
  return m_path + ":" + std::to_string(it - m_lineStarts.begin());
}

void XmlSource::Fail(const pugi::xml_node& node, const std::string& message) const {
  throw Error(Where(node) + ": <" + node.name() + ">: " + message);
}

void XmlSource::CheckAttributes(const pugi::xml_node& node,
                                std::initializer_list<const char*> allowed) const {
  for (const pugi::xml_attribute& a : node.attributes()) {
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* name) {
      return std::strcmp(name, a.name()) == 0;
    });
    if (!known) {
      Fail(node, std::string("attribute ") + a.name() + "=\"" + a.value() +
                     "\" is not supported by the native traffic model");
    }
  }
}

std::string XmlSource::Required(const pugi::xml_node& node, const char* name) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) Fail(node, std::string("missing attribute ") + name);
  return a.value();
}

double XmlSource::Number(const pugi::xml_node& node, const char* name, double fallback) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  const char* text = a.value();
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') {
    Fail(node, std::string("attribute ") + name + "=\"" + text + "\" is not a number");
  }
  return v;
}

double XmlSource::RequiredNumber(const pugi::xml_node& node, const char* name) const {
  Required(node, name);
  return Number(node, name, 0.0);
}

int XmlSource::Integer(const pugi::xml_node& node, const char* name, int fallback, int lo,
                       int hi) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  const char* text = a.value();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text, &end, 10);
  if (end == text || *end != '\0' || errno == ERANGE || v < lo || v > hi) {
    Fail(node, std::string("attribute ") + name + "=\"" + text + "\" is not an integer in [" +
                   std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

int XmlSource::RequiredInteger(const pugi::xml_node& node, const char* name, int lo, int hi) const {
  Required(node, name);
  return Integer(node, name, 0, lo, hi);
}

bool ParseShape(const std::string& text, std::vector<double>& xyz) {
  xyz.clear();
  for (const std::string& point : SplitWords(text)) {
    double v[3] = {0.0, 0.0, 0.0};
    int n = 0;
    std::istringstream in(point);
    std::string part;
    while (std::getline(in, part, ',')) {
      if (n == 3) return false;
      char* end = nullptr;
      v[n] = std::strtod(part.c_str(), &end);
      if (end == part.c_str() || *end != '\0') return false;
      ++n;
    }
    if (n < 2) return false;
    xyz.insert(xyz.end(), v, v + 3);
  }
  return !xyz.empty();
}

std::vector<std::string> SplitWords(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace native
}  // namespace skyroad
