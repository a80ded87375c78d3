#include <cstdio>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "io/json_file.h"
#include "sim/quasi_steady_model.h"

namespace hongsim::cli {

void add_model_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("model", "Write the MJCF a rotor model flies, for MuJoCo's own tools "
                                          "(mujoco-simulate, mujoco-testxml): the quasi_steady variant of a model");
  struct Args {
    std::string mjcf, out, rotor = "quasi_steady", stand;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("mjcf", a->mjcf, "the blade-resolved MJCF (e.g. mjcf/hong_he.xml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "the MJCF to write")->required();
  cmd->add_option("--rotor", a->rotor, "rotor model: quasi_steady")->check(CLI::IsMember({"quasi_steady"}))->capture_default_str();
  cmd->add_option("--stand", a->stand, "the `hongsim stand` result that calibrates it (default: mjcf/stand.json)")
      ->check(CLI::ExistingFile);
  cmd->callback([a] {
    const std::filesystem::path stand = a->stand.empty() ? bundled_stand_result() : std::filesystem::path(a->stand);
    const std::string text =
        quasi_steady_mjcf(a->mjcf, quasi_steady_params_from_stand(io::read_json(stand), stand.string()));
    io::write_file_atomically(a->out, text);
    // The generated file lives elsewhere than its source: it must not need the source's folder.
    load_model(a->out);
    std::printf("model: %s (%s rotor, calibrated by %s) -> %s\n", a->mjcf.c_str(), a->rotor.c_str(),
                stand.string().c_str(), a->out.c_str());
  });
}

}  // namespace hongsim::cli
