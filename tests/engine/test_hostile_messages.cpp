// The second hostile run (issue 28) at the msd message language: ranges in `get` clamped to
// the model with no signed overflow (H02), and nesting bounded (H01).
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "engine/limits.h"
#include "engine/msd_message.h"
#include "engine/msd_name.h"
#include "engine/msd_program.h"
#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

template <typename E, typename F>
void ExpectThrowContains(F&& fn, const std::string& part) {
  try {
    fn();
    ADD_FAILURE() << "no exception; expected one with '" << part << "'";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

struct Ids : MsdAnswerSink {
  std::vector<int> ids;
  void Answer(const MsdOp&, int id, const std::string&, const double*, int) override {
    ids.push_back(id);
  }
};

// Runs fn on a thread; a hang (the bug this file holds) ends the test binary with a failure
// line instead of waiting for ctest's timeout.
template <typename F>
void FinishesWithin(std::chrono::seconds limit, const char* what, F fn) {
  std::packaged_task<void()> task(fn);
  auto done = task.get_future();
  std::thread(std::move(task)).detach();
  if (done.wait_for(limit) != std::future_status::ready) {
    std::fprintf(stderr, "FAILED: %s did not finish within %lld s\n", what,
                 static_cast<long long>(limit.count()));
    std::_Exit(1);
  }
  done.get();
}

Model<double> Chain(int n) {
  Model<double> m(1);
  for (int i = 0; i < n; ++i)
    RunMsdMessage(m, ParseMsdText("mass a mobile 1 " + std::to_string(i), 1));
  for (int i = 0; i + 1 < n; ++i)
    RunMsdMessage(
        m, ParseMsdText("link l " + std::to_string(i) + " " + std::to_string(i + 1) + " 1 0", 1));
  return m;
}

// `get SELECTOR FIRST LAST`: a range of creation numbers, as the OSC door makes it
// (host/osc_request.cpp: msd 0.09's script `get` takes a list of elements instead).
std::vector<int> Get(Model<double>& m, const std::string& text) {
  std::vector<std::string_view> words;
  SplitWords(text, words);
  MsdMessage g = ParseMsdText(
      std::string(words[0]) + " " + std::string(words[1]) + " " + std::string(words[2]), 1);
  if (words.size() == 4) g.rangeLast = std::stoi(std::string(words[3]));
  Ids sink;
  RunMsdMessage(m, g, &sink);
  return sink.ids;
}

// H02: `get massesPos 0 2147483647` overflowed `++id` (UB) and never ended on the audio
// thread; `0 2147483646` took 2^31 steps. A range is clamped to the numbers given so far.
TEST(HostileMessages, GetRangesAreClampedToTheModelWithoutOverflow) {
  Model<double> m = Chain(5);
  RunMsdMessage(m, ParseMsdText("deleteMass 2", 1));  // numbers 0 1 3 4 remain
  FinishesWithin(std::chrono::seconds(20), "get ranges to INT_MAX", [&] {
    EXPECT_EQ(Get(m, "get massesPos 0 2147483647"), (std::vector<int>{0, 1, 3, 4}));
    EXPECT_EQ(Get(m, "get massesPos 3 2147483646"), (std::vector<int>{3, 4}));
    EXPECT_EQ(Get(m, "get massesPos 2147483647 2147483647"), std::vector<int>{});
    EXPECT_EQ(Get(m, "get linksLengths 1 2147483647"), (std::vector<int>{3}));
  });
  // Inside the model a range is what it was.
  EXPECT_EQ(Get(m, "get massesPos 1 3"), (std::vector<int>{1, 3}));
  EXPECT_EQ(Get(m, "get massesPos 2 2"), std::vector<int>{});
}

// A long range over a big model costs about n steps, not the range's width.
TEST(HostileMessages, AHugeRangeCostsTheModelNotTheRange) {
  Model<double> m = Chain(2000);
  FinishesWithin(std::chrono::seconds(20), "1000 huge get ranges", [&] {
    for (int k = 0; k < 1000; ++k) ASSERT_EQ(Get(m, "get massesPos 1000 2147483646").size(), 1000u);
  });
}

std::string NestedUndelete(std::size_t depth) {
  std::string text;
  for (std::size_t i = 0; i < depth; ++i) text += "undelete 5 ";
  return text + "mass a mobile 1 0";
}

// H01: 10,000 nested undeletes (a script line, a terminal edit, an 18 KB OSC datagram, an LV2
// state) overflowed the stack in ParseMsdMessage. Nesting is bounded at 64.
TEST(HostileMessages, NestingIsBoundedBeforeItRecurses) {
  EXPECT_EQ(ParseMsdText(NestedUndelete(kMaxMsdNesting), 1).restoreId, 5);
  ExpectThrowContains<ScriptError>([&] { ParseMsdText(NestedUndelete(kMaxMsdNesting + 1), 1); },
                                   "undelete: nested more than 64 deep");
  ExpectThrowContains<ScriptError>([&] { ParseMsdText(NestedUndelete(100000), 1); },
                                   "nested more than 64 deep");
  // Over OSC the words come as arguments: the same bound.
  std::vector<MsdArg> args;
  for (int i = 0; i < 100000; ++i) {
    MsdArg id;
    id.number = 5;
    id.isNumber = true;
    args.push_back(id);
    args.push_back(MsdArg{"undelete"});
  }
  args.back().text = "mass";
  ExpectThrowContains<ScriptError>([&] { ParseMsdMessage("undelete", args, 1); },
                                   "nested more than 64 deep");
}

// H19: OSC /msd/mass named "", "0", "a b", a newline, '#', control bytes or broken UTF-8
// was accepted, and "" and "0" could never be named again.
TEST(HostileMessages, ANameIsANonEmptyWordThatIsNotANumber) {
  for (const std::string& bad :
       {std::string(""), std::string("0"), std::string("1e5"), std::string("a b"),
        std::string("a\nb"), std::string("#"), std::string("a;b"), std::string("\x01x"),
        std::string("\xC3("), std::string("\x7F")}) {
    const MsdArg args[] = {{bad}, {"mobile"}, {"", 1, true}, {"", 0, true}};
    ExpectThrowContains<ScriptError>([&] { ParseMsdMessage("mass", args, 1); }, "NAME: '");
  }
  for (const char* good : {"a", "m9", "caf\xC3\xA9", "x.y", "-a"}) {
    const MsdArg args[] = {{good}, {"mobile"}, {"", 1, true}, {"", 0, true}};
    EXPECT_EQ(ParseMsdMessage("mass", args, 1).name, good);
  }
  EXPECT_EQ(NameProblem("0"), "is a number (a number names a creation number)");
  EXPECT_EQ(NameProblem(""), "is empty");
  EXPECT_EQ(NameProblem("\xFF"), "is not valid UTF-8");
}

}  // namespace
}  // namespace msd::test
