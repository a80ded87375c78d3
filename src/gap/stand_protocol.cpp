#include "gap/stand_protocol.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "sim/model.h"
#include "sim/params.h"
#include "sim/yaml_reader.h"

namespace hongsim::gap {
namespace {

StandSegment read_segment(const YAML::Node& n, const std::string& file, const std::string& where) {
  MapReader r(n, file, where);
  for (const char* required : {"duration", "throttle"})
    if (!r.has(required)) r.fail(n, "key '" + r.key_path(required) + "' is missing");
  StandSegment s;
  s.duration_s = r.number("duration", 0, 1e-3, 600);
  s.throttle = r.number("throttle", 0, 0, 1);
  // Beyond 0.5 the law clips on both sides at any C: no longer a cyclic.
  s.amplitude = r.number("amplitude", 0, 0, 0.5);
  s.phase_deg = r.number("phase_deg", 0, -360, 360);
  s.v_axial_m_s = r.number("v_axial_m_s", 0, 0, 30);
  r.finish();
  return s;
}

double mixer_gamma0_deg(const std::filesystem::path& stand_model) {
  const ModelPtr m = load_model(stand_model);
  if (has_param(m.get(), "mixer.gamma0_deg")) return param(m.get(), "mixer.gamma0_deg");
  const ModelPtr aircraft = load_model(bundled_model("hong_he.xml"));
  return param(aircraft.get(), "mixer.gamma0_deg");
}

}  // namespace

double StandProtocol::duration_s() const {
  double t = 0;
  for (const auto& s : segments) t += s.duration_s;
  return t;
}

const StandSegment& StandProtocol::segment_at(double t_s) const {
  double end = 0;
  for (const auto& s : segments) {
    end += s.duration_s;
    if (t_s < end) return s;
  }
  return segments.back();
}

StandProtocol load_stand_protocol(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const std::string f = file.string();
  YAML::Node root = load_yaml_mapping(file, "stand protocol");
  for (const auto& o : overrides) apply_override(root, o, f);

  const std::filesystem::path dir = file.parent_path();
  MapReader r(root, f, "");
  StandProtocol p;
  p.file = file;
  p.name = r.text("name", file.stem().string());
  p.model = resolve_data_path(dir, r.text("model", "test_stand.xml"));
  if (!std::filesystem::exists(p.model)) r.fail(r.get("model"), "model file not found: " + p.model.string());
  p.overlays = overlay_file_list(r, "overlays", dir);
  p.effects = read_inline_effects(r, "effects");
  p.spin_up_s = r.number("spin_up", p.spin_up_s, 0.05, 10);
  p.load_cell_rate_hz = r.number("load_cell_rate_hz", p.load_cell_rate_hz, 10, 10000);
  const bool gamma0_given = r.has("gamma0_deg");
  p.gamma0_deg = r.number("gamma0_deg", 0, -180, 180);
  p.use_encoder = r.flag("use_encoder", p.use_encoder);
  p.seed = static_cast<std::uint64_t>(r.number("seed", 1, 0, 1e15));

  if (!r.has("segments")) r.fail(root, "key 'segments' is missing (a protocol flies at least one segment)");
  const YAML::Node segments = r.get("segments");
  if (!segments.IsSequence() || segments.size() == 0)
    r.fail(segments, "key 'segments': expected a non-empty list of {duration, throttle, amplitude, phase_deg, v_axial_m_s}");
  for (std::size_t i = 0; i < segments.size(); ++i)
    p.segments.push_back(read_segment(segments[i], f, "segments[" + std::to_string(i) + "]"));
  r.finish();
  if (!gamma0_given) p.gamma0_deg = mixer_gamma0_deg(p.model);
  return p;
}

}  // namespace hongsim::gap
