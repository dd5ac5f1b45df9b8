#pragma once
/// @file
/// Scripts that drive a hierarchy tick by tick with predicate values and
/// events, and check what is marked: how `pnet run` tests a net in isolation,
/// as the thesis tested its nets without the higher levels.
///
/// One line is one tick; `#` at the start of a token starts a comment (so
/// `?action.Stop#2` names a place with an instance suffix); blank lines are skipped.
/// Tokens, separated by spaces:
///
///     SeeBall=1  HasBall=false   predicate values from this tick on
///                                (1/0/true/false; predicates never set are false)
///     !FoulTaken                 raise event FoulTaken before this tick, in every
///                                running net with an event.FoulTaken transition
///     *20                        run this line 20 times (events only the first time)
///     ?action.Kick               after the tick, some running net marks action.Kick
///     ?!action.Kick              after the tick, no running net marks it
///     -                          nothing changes (a tick with no tokens)

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace petrel::cortex {

struct ScriptTick {
  int line = 0;  ///< in the script file
  std::vector<std::pair<std::string, bool>> predicates;
  std::vector<std::string> events;
  int repeat = 1;
  std::vector<std::string> expect_marked;    ///< place labels
  std::vector<std::string> expect_unmarked;  ///< place labels
};

struct TickScript {
  std::string file;
  std::vector<ScriptTick> ticks;
};

/// @throws LoadError (`file:line: error: ...`) for a token that is none of the above.
TickScript ParseTickScript(std::string_view text, const std::string& file);
/// @throws LoadError as ParseTickScript(), or if the file cannot be read.
TickScript ReadTickScript(const std::string& path);

}  // namespace petrel::cortex
