#pragma once
/// @file
/// Arguments of primitive actions: what an action declares it takes (ArgSpec,
/// in its ActionManifest), what an action place gives it in its label
/// (`action.Kick(strength=0.5)`), and the checked values an instance is
/// created with (ActionArgs). The HierarchyLoader checks every action place
/// against the manifest, so a net that gives an unknown argument, a value of
/// the wrong type or omits a required one is refused before anything runs.
///
/// Label syntax: `action.<Name>[#suffix][(<arg>, ...)]`, each `<arg>` is
/// `key=value` and a value is a number (`3`, `-0.5`, `1e-3`), `true` or
/// `false`, a word of letters, digits and _ (`pass=short`), or a string in
/// double quotes without quotes inside (`note="a b"`).

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace petrel::cortex {

/// The type of an argument.
enum class ArgType { kNumber, kBool, kString };
/// "number", "bool" or "string".
const char* ArgTypeName(ArgType type);

/// A value of an argument.
using ArgValue = std::variant<double, bool, std::string>;
ArgType TypeOf(const ArgValue& value);
/// The value as a label writes it: `0.5`, `true`, `short`, `"a b"`.
std::string FormatArgValue(const ArgValue& value);

/// One argument an action declares.
struct ArgSpec {
  std::string name;
  ArgType type = ArgType::kNumber;
  std::optional<ArgValue> default_value;  ///< nullopt: the place must give it
  std::string doc;                        ///< one line, may be empty
  bool required() const { return !default_value.has_value(); }
};
/// What the arguments of an action are, one entry per argument.
using ArgList = std::vector<ArgSpec>;

/// The C++ type an argument of type T is held as (double, bool or std::string).
template <typename T>
constexpr ArgType ArgTypeOf() {
  static_assert(
      std::is_same_v<T, double> || std::is_same_v<T, bool> || std::is_same_v<T, std::string>,
      "[ArgTypeOf]: action arguments are double, bool or std::string");
  if constexpr (std::is_same_v<T, double>) return ArgType::kNumber;
  if constexpr (std::is_same_v<T, bool>) return ArgType::kBool;
  return ArgType::kString;
}

/// Declares an optional argument of type T with its default.
template <typename T>
ArgSpec InputArg(std::string name, T default_value, std::string doc = {}) {
  return ArgSpec{std::move(name), ArgTypeOf<T>(), ArgValue(std::move(default_value)),
                 std::move(doc)};
}
/// Declares an argument every place naming the action must give.
template <typename T>
ArgSpec RequiredArg(std::string name, std::string doc = {}) {
  return ArgSpec{std::move(name), ArgTypeOf<T>(), std::nullopt, std::move(doc)};
}

/// `x (number), y (number, default 0)`: the declared arguments, for messages.
std::string DescribeArgs(const ArgList& specs);

/// The arguments one action instance is created with: every declared
/// argument, as given by its place or else its default.
class ActionArgs {
 public:
  ActionArgs() = default;

  /// @throws std::out_of_range if @p name is not held, std::invalid_argument
  /// naming both types if it holds another type.
  double Number(std::string_view name) const;
  bool Bool(std::string_view name) const;
  const std::string& String(std::string_view name) const;
  bool Has(std::string_view name) const { return values_.count(std::string(name)) != 0; }

  void Set(std::string name, ArgValue value) { values_[std::move(name)] = std::move(value); }
  const std::map<std::string, ArgValue>& values() const { return values_; }
  bool empty() const { return values_.empty(); }
  /// `strength=0.5, lob_angle=0`, in name order.
  std::string ToString() const;

 private:
  const ArgValue& Get(std::string_view name) const;
  std::map<std::string, ArgValue> values_;
};

/// A malformed argument list; column() is 1-based into the text given.
class ArgSyntaxError : public std::invalid_argument {
 public:
  ArgSyntaxError(const std::string& what, int column)
      : std::invalid_argument(what), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
};

/// The `key=value` pairs of @p text (the part between the parentheses of a
/// label), in order. Empty text gives none.
/// @throws ArgSyntaxError naming the column and what was expected; a key given
/// twice is an error too.
std::vector<std::pair<std::string, ArgValue>> ParseArgList(std::string_view text);

/// Checks @p given against @p specs and returns every declared argument with
/// its value (given, else the default). An integer-looking number given to a
/// number argument is a number; nothing is converted between types.
/// @throws std::invalid_argument naming the first argument that is not
/// declared, has the wrong type or is required and missing, and what was
/// expected (DescribeArgs()).
ActionArgs BindArgs(const ArgList& specs,
                    const std::vector<std::pair<std::string, ArgValue>>& given);

}  // namespace petrel::cortex
