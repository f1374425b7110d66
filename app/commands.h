// The `msdsynth` subcommands. Each file adds one to the CLI11 app; main() dispatches.
#pragma once

#include <CLI/CLI.hpp>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>

namespace msd::app {

// A number in [lo, hi] written in decimal. Refuses NaN, infinities (CLI::Range lets NaN through),
// hexadecimal, and anything out of range, before CLI11 converts it; strips the leading zeros of
// an integer part, which CLI11 would read as octal ("010" is ten): add it with ->transform(),
// which may change the text (->check() may not). CLI11 names the flag.
inline CLI::Validator Finite(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        std::size_t i = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
        const std::size_t digits = i;
        std::size_t j = i;
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
        if (j == digits) return "'" + text.substr(0, 80) + "' is not a decimal number";
        for (std::size_t k = j; k < text.size(); ++k)
          if (!std::isdigit(static_cast<unsigned char>(text[k])) && text[k] != '.' &&
              text[k] != 'e' && text[k] != 'E' && text[k] != '-' && text[k] != '+')
            return "'" + text.substr(0, 80) + "' is not a decimal number";
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || !std::isfinite(v))
          return "'" + text.substr(0, 80) + "' is not a finite decimal number";
        if (!(v >= lo && v <= hi))
          return "'" + text.substr(0, 80) + "' is outside " + CLI::detail::to_string(lo) + " to " +
                 CLI::detail::to_string(hi);
        while (i + 1 < j && text[i] == '0') text.erase(i, 1), --j;  // "010" is ten, not octal
        return "";
      },
      "NUMBER in [" + CLI::detail::to_string(lo) + " - " + CLI::detail::to_string(hi) + "]");
}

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
Runner AddPresetsCommand(CLI::App& app);

// "Bundled preset (additive, ..., string) or WHAT": a scene argument's help, from the one table.
std::string PresetHelp(const std::string& what);
Runner AddExportCommand(CLI::App& app);

}  // namespace msd::app
