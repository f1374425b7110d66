// msdsynth: the command line. A thin layer that parses arguments and calls the rest.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"msdsynth: a real-time instrument built on mass-spring-damper physics"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("msdsynth ") + MSD_VERSION);
  std::vector<std::pair<CLI::App*, msd::app::Runner>> commands;
  auto add = [&](msd::app::Runner (*registrar)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    msd::app::Runner run = registrar(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(run));
  };
  add(msd::app::AddSimulateCommand);
  add(msd::app::AddPlayCommand);
  add(msd::app::AddDevicesCommand);
  add(msd::app::AddRenderCommand);
  add(msd::app::AddSpectrogramCommand);
  add(msd::app::AddAccuracyCommand);
  add(msd::app::AddCompareCommand);
  add(msd::app::AddCheckCommand);
  add(msd::app::AddPresetsCommand);
  add(msd::app::AddExportCommand);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "msdsynth: %s\n", e.what());
    return 2;
  }
  try {
    for (auto& [sub, run] : commands)
      if (sub->parsed()) return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 1;
}
