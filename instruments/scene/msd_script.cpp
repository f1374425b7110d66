#include "instruments/scene/msd_script.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/input_file.h"
#include "engine/limits.h"

namespace msd {

namespace {

[[noreturn]] void Fail(const std::string& file, int line, const std::string& what) {
  throw ScriptError(file + ":" + std::to_string(line) + ": " + what);
}

// Runs `fn`, prefixing any ScriptError it throws with the file and line.
template <typename F>
auto At(const std::string& file, int line, F&& fn) {
  try {
    return fn();
  } catch (const ScriptError& e) {
    Fail(file, line, e.what());
  }
}

bool ParseCount(std::string_view s, long long& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

MsdScript ParseMsdScript(const std::string& text, const std::string& file) {
  MsdScript script;
  script.file = file;
  std::istringstream in(text);
  std::string lineText;
  std::vector<std::string_view> words;
  std::vector<MsdArg> args;
  for (int line = 1; std::getline(in, lineText); ++line) {
    const std::string_view code = std::string_view(lineText).substr(0, lineText.find('#'));
    for (size_t begin = 0; begin <= code.size();) {
      const size_t end = std::min(code.find(';', begin), code.size());
      SplitWords(code.substr(begin, end - begin), words);
      begin = end + 1;
      if (words.empty()) continue;
      MsdLine m;
      m.line = line;
      size_t first = 0;
      if (words[0] == "at") {
        long long tick;
        if (words.size() < 3) Fail(file, line, "at: takes TICK MESSAGE");
        if (!ParseCount(words[1], tick) || tick < 0)
          Fail(file, line, "TICK: '" + std::string(words[1]) + "' is not a tick number >= 0");
        m.atTick = tick;
        first = 2;
      }
      const std::string_view verb = words[first];
      const bool isFirst = script.dims == 0;
      if (isFirst != (verb == "dims"))
        Fail(file, line,
             EchoToken(verb) + ": " +
                 (isFirst ? "the first message must be 'dims N'"
                          : "'dims' may only be the first message"));
      if (verb == "dims") {
        long long d;
        if (m.atTick >= 0) Fail(file, line, "dims: cannot be scheduled with 'at'");
        if (words.size() != first + 2) Fail(file, line, "dims: takes N (1 argument)");
        if (!ParseCount(words[first + 1], d) || d < 1 || d > kMaxDims)
          Fail(file, line,
               "N: '" + std::string(words[first + 1]) + "' is not a dimension count from 1 to " +
                   std::to_string(kMaxDims));
        script.dims = static_cast<int>(d);
        continue;
      }
      args.assign(words.size() - first - 1, MsdArg{});
      for (size_t i = first + 1; i < words.size(); ++i) args[i - first - 1].text = words[i];
      m.message = At(file, line, [&] { return ParseMsdMessage(verb, args, script.dims); });
      // A table file is read from beside the script, as a scene's `table` is.
      if (m.message.link.kind == LinkKind::kTable && !m.message.table.empty() &&
          !std::filesystem::path(m.message.table).is_absolute())
        m.message.table = (std::filesystem::path(file).parent_path() / m.message.table)
                              .lexically_normal()
                              .string();
      (m.atTick < 0 ? script.atLoad : script.scheduled).push_back(std::move(m));
    }
  }
  if (script.dims == 0) Fail(file, 1, "dims: the script is empty: it must start 'dims N'");
  std::stable_sort(script.scheduled.begin(), script.scheduled.end(),
                   [](const MsdLine& a, const MsdLine& b) { return a.atTick < b.atTick; });
  // Dry run: every message, in the order it will run, on a scratch model (no steps).
  // Links made through names are bounded in all (docs/scenes.md, "Limits"); one message's
  // product is bounded before it is made (ResolveMsdMessage).
  Model<double> scratch(script.dims);
  long long linkedByName = 0;
  for (const auto* list : {&script.atLoad, &script.scheduled})
    for (const MsdLine& m : *list) {
      if (m.message.verb == MsdVerb::kBang) continue;
      const long long before = scratch.LinkCount();
      At(file, m.line, [&] { return RunMsdMessage(scratch, m.message); });
      if (const long long made = scratch.LinkCount() - before; made > 1) linkedByName += made;
      if (linkedByName > kMaxLinksByName)
        Fail(file, m.line,
             "m1: the links made through names add up to " + std::to_string(linkedByName) +
                 "; at most " + std::to_string(kMaxLinksByName) + " in one script");
    }
  return script;
}

MsdScript LoadMsdScript(const std::string& path) {
  // A regular file of at most 16 MB, opened without blocking (engine/input_file.h).
  std::string text, why;
  if (!ReadInputFile(path, kMaxScriptFileBytes, text, why))
    throw ScriptError(path + ":0: file: " + (why.starts_with("cannot open") ? "cannot open" : why));
  return ParseMsdScript(text, path);
}

template <typename S>
void ApplyAtLoad(Model<S>& model, const MsdScript& script) {
  for (const MsdLine& m : script.atLoad)
    At(script.file, m.line, [&] { return RunMsdMessage(model, m.message); });
}

template <typename S>
Model<S> BuildModel(const MsdScript& script, IntegratorKind integrator, int substeps) {
  Model<S> model(script.dims, integrator, substeps);
  ApplyAtLoad(model, script);
  return model;
}

template <typename S>
MsdSchedule::MsdSchedule(const MsdScript& script, Model<S>& model, int spareMasses,
                         int spareLinks) {
  const std::uint32_t namesBefore = model.NameCount(), tablesBefore = model.TableCount();
  std::uint32_t namesAfter = namesBefore, tablesAfter = tablesBefore;
  std::size_t masses = 0, links = 0, sideRows = 0;
  // The dry run on a copy: each op resolved against the model as it will be when it runs.
  // Without scheduled messages there is nothing to run, and the model is not copied.
  if (!script.scheduled.empty()) {
    Model<S> copy = model;
    for (const MsdLine& m : script.scheduled) {
      const std::size_t first = program_.ops.size();
      At(script.file, m.line, [&] { ResolveMsdMessage(copy, m.message, program_); });
      for (std::size_t k = first; k < program_.ops.size(); ++k) {  // a get may give several
        program_.ops[k].atTick = m.atTick;
        program_.ops[k].line = m.line;
      }
      MsdOp& op = program_.ops.back();
      if (op.verb == MsdVerb::kBang || op.verb == MsdVerb::kGet || op.verb == MsdVerb::kList ||
          op.verb == MsdVerb::kInfos)
        continue;
      const int massesBefore = copy.MassCount(), linksBefore = copy.LinkCount();
      GrowFor(copy, op);
      const MsdResult r = ApplyMsdOp(copy, op, program_, nullptr);
      if (r == MsdResult::kNoRoom || r == MsdResult::kRefused)
        Fail(script.file, m.line, "message: refused by the model (beyond the guard limit?)");
      if (r == MsdResult::kRestore) {  // back to the state at load, keeping the names it met
        Model<S> reset = model;
        for (std::uint32_t id = namesBefore; id < copy.NameCount(); ++id)
          reset.InternName(copy.NameOfId(id));
        for (std::uint32_t id = tablesBefore; id < copy.TableCount(); ++id)
          reset.InternTable(copy.TableOfId(id));
        copy = std::move(reset);
      }
      masses += static_cast<std::size_t>(std::max(0, copy.MassCount() - massesBefore));
      const std::size_t made =
          static_cast<std::size_t>(std::max(0, copy.LinkCount() - linksBefore));
      links += made;
      if (op.link.kind != LinkKind::kPlain) sideRows += op.verb == MsdVerb::kSetLinkKind ? 1 : made;
    }
    // The live model takes the new names now, and room for every creation of the schedule.
    for (std::uint32_t id = namesBefore; id < copy.NameCount(); ++id)
      model.InternName(copy.NameOfId(id));
    for (std::uint32_t id = tablesBefore; id < copy.TableCount(); ++id)
      model.InternTable(copy.TableOfId(id));
    namesAfter = copy.NameCount();
    tablesAfter = copy.TableCount();
  }
  typename Model<S>::Capacity room = model.Capacities();
  room.masses = std::max(room.masses, model.MassCount() + masses + spareMasses);
  room.links = std::max(room.links, model.LinkCount() + links + spareLinks);
  room.sideRows += sideRows + static_cast<std::size_t>(spareLinks);
  room.names = std::max<std::size_t>(room.names, namesAfter + spareMasses + spareLinks);
  room.tables = std::max<std::size_t>(room.tables, tablesAfter + spareLinks);
  model.ReserveCapacity(room);
}

bool MsdSchedule::StructuralBetween(std::int64_t from, std::int64_t to) const {
  for (const MsdOp& op : program_.ops)
    if (op.atTick >= from && op.atTick < to && IsStructural(op.verb)) return true;
  return false;
}

template void ApplyAtLoad(Model<float>&, const MsdScript&);
template void ApplyAtLoad(Model<double>&, const MsdScript&);
template Model<float> BuildModel(const MsdScript&, IntegratorKind, int);
template Model<double> BuildModel(const MsdScript&, IntegratorKind, int);
template MsdSchedule::MsdSchedule(const MsdScript&, Model<float>&, int, int);
template MsdSchedule::MsdSchedule(const MsdScript&, Model<double>&, int, int);

}  // namespace msd
