// `msdsynth export SCENE -o OUT.mdl`: a scene's model as a .mdl for mi-gen~ and mi_faust
// (docs/mdl.md). Nothing is written from a scene that cannot be exported.
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/output_file.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/mdl_writer.h"
#include "instruments/scene/scene.h"

namespace msd::app {

Runner AddExportCommand(CLI::App& app) {
  auto* sub = app.add_subcommand("export", "Write a scene's 1-D model as a .mdl (MIMS, mi-gen~)");
  struct Options {
    std::string scene, out;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("SCENE", o->scene, "A .toml, .msd or .mdl file, or a bundled preset")->required();
  sub->add_option("-o,--output", o->out, "Output .mdl")->required();
  return [o] {
    const auto scene = LoadScene(o->scene);
    const std::string text = MdlText(scene->Def());
    OutputFile out(o->out);
    std::fputs(text.c_str(), out.get());
    out.Commit();
    return 0;
  };
}

}  // namespace msd::app
