#include "sim/mjcf_document.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "io/read_file.h"

namespace hongsim::mjcf {
namespace {

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

void parse(tinyxml2::XMLDocument& doc, const std::filesystem::path& file) {
  const std::string text = io::read_file(file);
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(file.string() + ": XML error: " + doc.ErrorStr());
  if (!doc.RootElement() || std::string(doc.RootElement()->Name()) != "mujoco")
    throw std::runtime_error(file.string() + ": not an MJCF file (no <mujoco> root)");
}

// Replaces every <include file=...> below `parent` by the included file's children, as
// MuJoCo's parser does (paths relative to the main file's folder).
void inline_includes(tinyxml2::XMLDocument& doc, XMLNode* parent, const std::filesystem::path& dir, int depth) {
  if (depth > 16) throw std::runtime_error("MJCF includes nested deeper than 16");
  for (XMLNode* node = parent->FirstChild(); node;) {
    XMLElement* e = node->ToElement();
    if (e && std::string(e->Name()) == "include") {
      const char* file = e->Attribute("file");
      if (!file) throw std::runtime_error("<include> without file");
      tinyxml2::XMLDocument inc;
      parse(inc, dir / file);
      XMLNode* last = node;
      for (const XMLNode* c = inc.RootElement()->FirstChild(); c; c = c->NextSibling())
        last = parent->InsertAfterChild(last, c->DeepClone(&doc));
      XMLNode* next = node->NextSibling();  // the first inlined node: included files may include more
      parent->DeleteChild(node);
      node = next;
      continue;
    }
    if (e) {
      if (e->Attribute("file"))
        throw std::runtime_error("<" + std::string(e->Name()) + " file=...>: models with asset files are not supported");
      inline_includes(doc, e, dir, depth + 1);
    }
    node = node->NextSibling();
  }
}

}  // namespace

Document::Document(const std::filesystem::path& file) {
  parse(doc_, file);
  try {
    inline_includes(doc_, root(), file.parent_path(), 0);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

tinyxml2::XMLElement* Document::find(const char* tag, const std::string& name) {
  XMLElement* found = nullptr;
  for_each_element([&](XMLElement* e) {
    if (!found && std::string(e->Name()) == tag && e->Attribute("name") && name == e->Attribute("name")) found = e;
    return false;
  });
  return found;
}

void Document::set_timestep(double timestep_s) {
  bool have = false;
  for (XMLElement* o = root()->FirstChildElement("option"); o; o = o->NextSiblingElement("option")) {
    o->SetAttribute("timestep", number(timestep_s).c_str());
    have = true;
  }
  if (!have) root()->InsertFirstChild(doc_.NewElement("option"))->ToElement()->SetAttribute("timestep", number(timestep_s).c_str());
}

void Document::set_numeric(const std::string& name, const std::vector<double>& values) {
  for_each_element([&](XMLElement* e) {
    const bool drop = std::string(e->Name()) == "numeric" && e->Attribute("name") && name == e->Attribute("name");
    if (drop) e->Parent()->DeleteChild(e);
    return drop;
  });
  XMLElement* custom = root()->FirstChildElement("custom");
  if (!custom) custom = root()->InsertEndChild(doc_.NewElement("custom"))->ToElement();
  XMLElement* n = custom->InsertEndChild(doc_.NewElement("numeric"))->ToElement();
  n->SetAttribute("name", name.c_str());
  n->SetAttribute("data", numbers(values).c_str());
}

void Document::add_comment(const std::string& text) { root()->InsertFirstChild(doc_.NewComment((" " + text + " ").c_str())); }

std::string Document::text() {
  tinyxml2::XMLPrinter printer;
  doc_.Print(&printer);
  return printer.CStr();
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string numbers(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : " ") + number(x);
  return out;
}

std::vector<double> parse_numbers(const char* text) {
  std::istringstream is(text);
  std::vector<double> v;
  double x;
  while (is >> x) v.push_back(x);
  return v;
}

ModelPtr load_generated(const std::string& text, const std::string& source) {
  static std::atomic<int> counter{0};
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
                                    ("hongsim_model_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".xml");
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(tmp.string() + ": cannot write the generated model");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !written) throw std::runtime_error(tmp.string() + ": cannot write the generated model");
  try {
    ModelPtr model = load_model(tmp);
    std::filesystem::remove(tmp);
    return model;
  } catch (const std::exception& e) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(source + ": " + e.what());
  }
}

}  // namespace hongsim::mjcf
