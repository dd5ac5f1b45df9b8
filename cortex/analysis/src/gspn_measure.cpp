#include "petrel/cortex/analysis/gspn_measure.h"

#include <cctype>
#include <limits>

namespace petrel::cortex {

bool MeasureCondition::Holds(int tokens) const {
  switch (op) {
    case Op::kEqual: return tokens == value;
    case Op::kNotEqual: return tokens != value;
    case Op::kGreaterEqual: return tokens >= value;
    case Op::kLessEqual: return tokens <= value;
    case Op::kGreater: return tokens > value;
    case Op::kLess: return tokens < value;
  }
  return false;
}

namespace {

class Parser {
 public:
  Parser(std::string_view text, const PlaceLookup& places, const TransitionLookup& transitions)
      : text_(text), places_(places), transitions_(transitions) {}

  Measure Parse() {
    Measure m;
    const std::size_t eq = text_.find('=');
    if (eq == std::string_view::npos) Fail("expected NAME=EXPR (no '=')", text_.size());
    std::size_t b = 0;
    std::size_t e = eq;
    while (b < e && std::isspace(static_cast<unsigned char>(text_[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(text_[e - 1]))) --e;
    m.name = std::string(text_.substr(b, e - b));
    if (m.name.empty()) Fail("empty measure name before '='", eq);
    for (std::size_t i = b; i < e; ++i) {
      const char c = text_[i];
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
        Fail(std::string("character '") + c + "' in measure name (expected letters, digits, _ - .)",
             i);
      }
    }
    pos_ = eq + 1;
    SkipSpace();
    m.expression = std::string(text_.substr(pos_));
    const std::size_t func_at = pos_;
    const std::string func = Word();
    if (func == "tokens") {
      m.kind = MeasureKind::kTokens;
      Expect('(');
      const auto [name, at] = Name();
      m.place = LookupPlace(name, at);
      Expect(')');
    } else if (func == "throughput") {
      m.kind = MeasureKind::kThroughput;
      Expect('(');
      const auto [name, at] = Name();
      try {
        m.transition = transitions_(name);
      } catch (const std::invalid_argument& error) {
        Fail(error.what(), at);
      }
      Expect(')');
    } else if (func == "prob") {
      m.kind = MeasureKind::kProbability;
      Expect('(');
      while (true) {
        m.conditions.push_back(Condition());
        SkipSpace();
        if (text_.substr(pos_, 2) != "&&") break;
        pos_ += 2;
      }
      Expect(')');
    } else {
      Fail(
          "unknown measure '" + func + "' (expected tokens(P), prob(P==k && ...) or throughput(T))",
          func_at);
    }
    SkipSpace();
    if (pos_ < text_.size()) Fail("unexpected '" + std::string(text_.substr(pos_)) + "'", pos_);
    return m;
  }

 private:
  [[noreturn]] void Fail(const std::string& what, std::size_t at) {
    const int column = static_cast<int>(at) + 1;
    throw MeasureError("column " + std::to_string(column) + ": " + what, column);
  }
  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  std::string Word() {
    SkipSpace();
    const std::size_t b = pos_;
    while (pos_ < text_.size() && std::isalpha(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return std::string(text_.substr(b, pos_ - b));
  }
  void Expect(char c) {
    SkipSpace();
    if (pos_ >= text_.size() || text_[pos_] != c) {
      Fail(std::string("expected '") + c + "'" +
               (pos_ < text_.size() ? std::string(", found '") + text_[pos_] + "'" : " at the end"),
           pos_);
    }
    ++pos_;
  }
  std::pair<std::string, std::size_t> Name() {
    SkipSpace();
    const std::size_t b = pos_;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == '=' ||
          c == '<' || c == '>' || c == '!' || c == '&' || c == ',') {
        break;
      }
      ++pos_;
    }
    if (pos_ == b) Fail("expected a name", b);
    return {std::string(text_.substr(b, pos_ - b)), b};
  }
  PlaceId LookupPlace(const std::string& name, std::size_t at) {
    try {
      return places_(name);
    } catch (const std::invalid_argument& error) {
      Fail(error.what(), at);
    }
  }
  MeasureCondition Condition() {
    const auto [name, at] = Name();
    MeasureCondition c;
    c.place = LookupPlace(name, at);
    SkipSpace();
    using Op = MeasureCondition::Op;
    const std::string_view rest = text_.substr(pos_);
    static const std::pair<std::string_view, Op> kOps[] = {
        {"==", Op::kEqual},     {"!=", Op::kNotEqual}, {">=", Op::kGreaterEqual},
        {"<=", Op::kLessEqual}, {">", Op::kGreater},   {"<", Op::kLess}};
    bool compared = false;
    for (const auto& [symbol, op] : kOps) {
      if (rest.substr(0, symbol.size()) == symbol) {
        c.op = op;
        pos_ += symbol.size();
        compared = true;
        break;
      }
    }
    if (!compared) {
      if (!rest.empty() && rest[0] == '=') Fail("'=' is not a comparison (expected ==)", pos_);
      c.op = Op::kGreaterEqual;
      c.value = 1;
      return c;
    }
    SkipSpace();
    const std::size_t b = pos_;
    long long v = 0;
    while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
      v = v * 10 + (text_[pos_++] - '0');
      if (v > std::numeric_limits<int>::max()) Fail("token count too large", b);
    }
    if (pos_ == b) Fail("expected a token count (an integer >= 0)", b);
    c.value = static_cast<int>(v);
    return c;
  }

  std::string_view text_;
  const PlaceLookup& places_;
  const TransitionLookup& transitions_;
  std::size_t pos_ = 0;
};

}  // namespace

Measure ParseMeasure(std::string_view spec, const PlaceLookup& places,
                     const TransitionLookup& transitions) {
  return Parser(spec, places, transitions).Parse();
}

std::vector<double> MeasureRewards(const Measure& measure, const GspnStateSpace& space) {
  if (measure.kind == MeasureKind::kThroughput) return space.TransitionRates(measure.transition);
  const int n = space.num_tangible();
  std::vector<double> r(static_cast<std::size_t>(n));
  std::vector<int> tokens(static_cast<std::size_t>(space.num_places()));
  for (int s = 0; s < n; ++s) {
    space.Tokens(s, tokens.data());
    if (measure.kind == MeasureKind::kTokens) {
      r[static_cast<std::size_t>(s)] = tokens[static_cast<std::size_t>(measure.place.value())];
      continue;
    }
    bool all = true;
    for (const MeasureCondition& c : measure.conditions) {
      all = all && c.Holds(tokens[static_cast<std::size_t>(c.place.value())]);
    }
    r[static_cast<std::size_t>(s)] = all ? 1.0 : 0.0;
  }
  return r;
}

}  // namespace petrel::cortex
