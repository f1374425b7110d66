// The `msdsynth` subcommands. Each file adds one to the CLI11 app; main() dispatches.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace msd::app {

// A command registers its options and returns what runs it; the runner returns the exit code.
using Runner = std::function<int()>;

Runner AddSimulateCommand(CLI::App& app);
Runner AddPlayCommand(CLI::App& app);
Runner AddDevicesCommand(CLI::App& app);
Runner AddRenderCommand(CLI::App& app);
Runner AddSpectrogramCommand(CLI::App& app);
Runner AddAccuracyCommand(CLI::App& app);
Runner AddCompareCommand(CLI::App& app);
Runner AddCheckCommand(CLI::App& app);

}  // namespace msd::app
