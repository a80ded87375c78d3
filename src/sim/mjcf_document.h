#pragma once
// An MJCF file as an editable XML document (tinyxml2), for the model variants hongsim
// generates from the bundled MJCF instead of keeping second hand-written copies: the
// quasi_steady rotor (sim/quasi_steady_model.h), flap-compliant blades (sim/blade_flap_model.h),
// a main wing of another chord (sim/wing_chord_model.h).
// The includes are inlined as MuJoCo's parser would, so the text compiles from any folder.
#include <tinyxml2.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sim/model.h"

namespace hongsim::mjcf {

class Document {
 public:
  // Parses `file` and inlines its <include>s (relative to the file's folder). Throws
  // std::runtime_error naming the file on an XML error or a model with asset files.
  explicit Document(const std::filesystem::path& file);
  tinyxml2::XMLDocument& xml() { return doc_; }
  tinyxml2::XMLElement* root() { return doc_.RootElement(); }
  // Every element below the root, depth first; `f(e)` returns true when it deleted e.
  template <typename F>
  void for_each_element(const F& f) { visit(root(), f); }
  // The first element <tag name="name">, null if none.
  tinyxml2::XMLElement* find(const char* tag, const std::string& name);
  tinyxml2::XMLElement* find_body(const std::string& name) { return find("body", name); }
  // Sets the timestep on every <option> (MuJoCo merges them in order), adding one if none.
  void set_timestep(double timestep_s);
  // Appends <numeric name data> to the first <custom> (made if absent), replacing any
  // numeric of the same name.
  void set_numeric(const std::string& name, const std::vector<double>& values);
  // Rewrites every keyframe's qpos/qvel: out = f(in) (same for both; nq/nv given for checks).
  template <typename F>
  void edit_keyframes(const F& qpos, const F& qvel);
  void add_comment(const std::string& text);  // at the top
  std::string text();

 private:
  template <typename F>
  static void visit(tinyxml2::XMLElement* e, const F& f) {
    for (tinyxml2::XMLElement* c = e->FirstChildElement(); c;) {
      tinyxml2::XMLElement* next = c->NextSiblingElement();
      if (!f(c)) visit(c, f);
      c = next;
    }
  }
  tinyxml2::XMLDocument doc_;
};

std::string number(double v);                      // %.17g: round-trips
std::string numbers(const std::vector<double>& v);  // space-separated
std::vector<double> parse_numbers(const char* text);

// Compiles generated MJCF text through load_model (a private temporary file: mj_loadXML
// reads files only). `source` names the model in error messages.
ModelPtr load_generated(const std::string& text, const std::string& source);

template <typename F>
void Document::edit_keyframes(const F& qpos, const F& qvel) {
  for_each_element([&](tinyxml2::XMLElement* e) {
    if (std::string(e->Name()) != "key") return false;
    if (const char* t = e->Attribute("qpos")) e->SetAttribute("qpos", numbers(qpos(parse_numbers(t))).c_str());
    if (const char* t = e->Attribute("qvel")) e->SetAttribute("qvel", numbers(qvel(parse_numbers(t))).c_str());
    return false;
  });
}

}  // namespace hongsim::mjcf
