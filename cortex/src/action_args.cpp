#include "petrel/cortex/action_args.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace petrel::cortex {
namespace {

bool IsWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}
bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string FormatNumber(double v) {
  std::ostringstream s;
  s.precision(15);
  s << v;
  return s.str();
}

// A cursor over the argument text that reports 1-based columns.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}
  void SkipSpace() {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) ++pos_;
  }
  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek() const { return AtEnd() ? '\0' : text_[pos_]; }
  int column() const { return static_cast<int>(pos_) + 1; }
  [[noreturn]] void Fail(const std::string& what, const std::string& expected) const {
    const std::string found = AtEnd() ? "the end" : "'" + std::string(1, text_[pos_]) + "'";
    throw ArgSyntaxError("column " + std::to_string(column()) + ": " + what + ": found " + found +
                             ", expected " + expected,
                         column());
  }
  std::string Word() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && IsWordChar(text_[pos_])) ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }
  // A number token: sign, digits, dot, exponent; parsed by strtod as a whole.
  std::optional<double> Number() {
    std::size_t end = pos_;
    while (end < text_.size() && (IsWordChar(text_[end]) || text_[end] == '.' ||
                                  text_[end] == '-' || text_[end] == '+')) {
      ++end;
    }
    const std::string token(text_.substr(pos_, end - pos_));
    char* stop = nullptr;
    errno = 0;
    const double v = std::strtod(token.c_str(), &stop);
    if (token.empty() || stop != token.c_str() + token.size() || errno == ERANGE ||
        !std::isfinite(v)) {
      return std::nullopt;
    }
    pos_ = end;
    return v;
  }
  std::string Quoted() {
    ++pos_;  // the opening quote
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '"') ++pos_;
    if (AtEnd()) {
      pos_ = start - 1;
      Fail("unterminated string", "a closing \"");
    }
    std::string s(text_.substr(start, pos_ - start));
    ++pos_;
    return s;
  }
  void Advance() { ++pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

const char* ArgTypeName(ArgType type) {
  switch (type) {
    case ArgType::kNumber: return "number";
    case ArgType::kBool: return "bool";
    case ArgType::kString: return "string";
  }
  return "?";
}

ArgType TypeOf(const ArgValue& value) {
  switch (value.index()) {
    case 0: return ArgType::kNumber;
    case 1: return ArgType::kBool;
    default: return ArgType::kString;
  }
}

std::string FormatArgValue(const ArgValue& value) {
  if (const double* d = std::get_if<double>(&value)) return FormatNumber(*d);
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  const std::string& s = std::get<std::string>(value);
  bool word = !s.empty() && s != "true" && s != "false" &&
              std::isdigit(static_cast<unsigned char>(s[0])) == 0;
  for (char c : s) word = word && IsWordChar(c);
  return word ? s : "\"" + s + "\"";
}

std::string DescribeArgs(const ArgList& specs) {
  if (specs.empty()) return "no arguments";
  std::string out;
  for (const ArgSpec& s : specs) {
    if (!out.empty()) out += ", ";
    out += s.name + " (" + ArgTypeName(s.type);
    if (s.default_value) out += ", default " + FormatArgValue(*s.default_value);
    out += ")";
  }
  return out;
}

const ArgValue& ActionArgs::Get(std::string_view name) const {
  const auto it = values_.find(std::string(name));
  if (it == values_.end()) {
    throw std::out_of_range("no argument [" + std::string(name) + "]");
  }
  return it->second;
}

double ActionArgs::Number(std::string_view name) const {
  const ArgValue& v = Get(name);
  if (const double* d = std::get_if<double>(&v)) return *d;
  throw std::invalid_argument("argument [" + std::string(name) + "] is a " +
                              ArgTypeName(TypeOf(v)) + ", not a number");
}

bool ActionArgs::Bool(std::string_view name) const {
  const ArgValue& v = Get(name);
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  throw std::invalid_argument("argument [" + std::string(name) + "] is a " +
                              ArgTypeName(TypeOf(v)) + ", not a bool");
}

const std::string& ActionArgs::String(std::string_view name) const {
  const ArgValue& v = Get(name);
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  throw std::invalid_argument("argument [" + std::string(name) + "] is a " +
                              ArgTypeName(TypeOf(v)) + ", not a string");
}

std::string ActionArgs::ToString() const {
  std::string out;
  for (const auto& [name, value] : values_) {
    if (!out.empty()) out += ", ";
    out += name + "=" + FormatArgValue(value);
  }
  return out;
}

std::vector<std::pair<std::string, ArgValue>> ParseArgList(std::string_view text) {
  std::vector<std::pair<std::string, ArgValue>> out;
  Scanner in(text);
  in.SkipSpace();
  if (in.AtEnd()) return out;
  while (true) {
    in.SkipSpace();
    const int key_column = in.column();
    if (!IsWordChar(in.Peek()) || std::isdigit(static_cast<unsigned char>(in.Peek())) != 0) {
      in.Fail("bad argument name", "a name of letters, digits and _ (key=value)");
    }
    std::string key = in.Word();
    in.SkipSpace();
    if (in.Peek() != '=') in.Fail("argument [" + key + "] has no value", "'=' and a value");
    in.Advance();
    in.SkipSpace();
    ArgValue value;
    const char c = in.Peek();
    if (c == '"') {
      value = in.Quoted();
    } else if (std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '+' ||
               c == '.') {
      const std::optional<double> number = in.Number();
      if (!number) in.Fail("bad number for argument [" + key + "]", "a finite number");
      value = *number;
    } else if (IsWordChar(c)) {
      const std::string word = in.Word();
      if (word == "true" || word == "false") {
        value = word == "true";
      } else {
        value = word;
      }
    } else {
      in.Fail("argument [" + key + "] has no value",
              "a number, true, false, a word or a \"string\"");
    }
    for (const auto& [k, v] : out) {
      if (k == key) {
        throw ArgSyntaxError(
            "column " + std::to_string(key_column) + ": argument [" + key + "] given twice",
            key_column);
      }
    }
    out.emplace_back(std::move(key), std::move(value));
    in.SkipSpace();
    if (in.AtEnd()) return out;
    if (in.Peek() != ',') in.Fail("after argument [" + out.back().first + "]", "',' or the end");
    in.Advance();
  }
}

ActionArgs BindArgs(const ArgList& specs,
                    const std::vector<std::pair<std::string, ArgValue>>& given) {
  ActionArgs out;
  for (const auto& [key, value] : given) {
    const ArgSpec* spec = nullptr;
    for (const ArgSpec& s : specs) {
      if (s.name == key) spec = &s;
    }
    if (spec == nullptr) {
      throw std::invalid_argument("no argument [" + key + "] (it takes " + DescribeArgs(specs) +
                                  ")");
    }
    if (TypeOf(value) != spec->type) {
      throw std::invalid_argument("argument [" + key + "] is a " + ArgTypeName(spec->type) +
                                  ", got the " + ArgTypeName(TypeOf(value)) + " " +
                                  FormatArgValue(value));
    }
    out.Set(key, value);
  }
  for (const ArgSpec& s : specs) {
    if (out.Has(s.name)) continue;
    if (!s.default_value) {
      throw std::invalid_argument("argument [" + s.name + "] (" + ArgTypeName(s.type) +
                                  (s.doc.empty() ? "" : ": " + s.doc) +
                                  ") is required and missing (it takes " + DescribeArgs(specs) +
                                  ")");
    }
    out.Set(s.name, *s.default_value);
  }
  return out;
}

}  // namespace petrel::cortex
