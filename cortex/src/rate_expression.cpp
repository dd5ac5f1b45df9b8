#include "petrel/cortex/rate_expression.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "petrel/cortex/marking.h"

namespace petrel::cortex {

// Recursive descent over the grammar in rate_expression.h, emitting postfix code.
class RateExpressionParser {
 public:
  RateExpressionParser(std::string_view text, const RateExpression::PlaceResolver& resolve,
                       RateExpression* out)
      : text_(text), resolve_(resolve), out_(out) {}

  void Run() {
    SkipSpace();
    if (pos_ >= text_.size()) Fail("empty rate expression", "a number or an expression");
    Expr();
    SkipSpace();
    if (pos_ < text_.size()) {
      Fail("unexpected '" + std::string(1, text_[pos_]) + "'", "an operator + - * / or the end");
    }
  }

 private:
  using Op = RateExpression::Op;

  [[noreturn]] void Fail(const std::string& what, const std::string& expected) {
    throw RateExpressionError("rate expression '" + std::string(text_) + "': " + what +
                                  " at column " + std::to_string(pos_ + 1) + " (expected " +
                                  expected + ")",
                              static_cast<int>(pos_ + 1));
  }

  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool Accept(char c) {
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void Expect(char c, const char* expected) {
    if (!Accept(c)) {
      if (pos_ >= text_.size()) Fail("unexpected end", expected);
      Fail("unexpected '" + std::string(1, text_[pos_]) + "'", expected);
    }
  }
  void Emit(Op op, int arg = 0, double value = 0.0) {
    out_->program_.push_back(RateExpression::Instruction{op, arg, value});
    depth_ += op == Op::kNumber || op == Op::kPlace ? 1 : op == Op::kNeg ? 0 : 1 - arg;
    out_->max_stack_ = std::max(out_->max_stack_, depth_);
  }

  void Expr() {
    Term();
    for (;;) {
      if (Accept('+')) {
        Term();
        Emit(Op::kAdd, 2);
      } else if (Accept('-')) {
        Term();
        Emit(Op::kSub, 2);
      } else {
        return;
      }
    }
  }

  void Term() {
    Factor();
    for (;;) {
      if (Accept('*')) {
        Factor();
        Emit(Op::kMul, 2);
      } else if (Accept('/')) {
        Factor();
        Emit(Op::kDiv, 2);
      } else {
        return;
      }
    }
  }

  void Factor() {
    // Each level of nesting is a few frames of recursion: bounded, so that
    // a rate from a file cannot overflow the stack (found by tests/fuzz).
    struct Nesting {
      explicit Nesting(int* n) : n_(n) { ++*n_; }
      ~Nesting() { --*n_; }
      int* n_;
    } nesting(&nesting_);
    if (nesting_ > kMaxNesting) {
      Fail("nested deeper than " + std::to_string(kMaxNesting) + " levels",
           "a shallower expression");
    }
    SkipSpace();
    if (pos_ >= text_.size()) Fail("unexpected end", "a number, #(place), min, max or (");
    const char c = text_[pos_];
    if (c == '-') {
      ++pos_;
      Factor();
      Emit(Op::kNeg, 1);
      return;
    }
    if (c == '(') {
      ++pos_;
      Expr();
      Expect(')', "')'");
      return;
    }
    if (c == '#') {
      ++pos_;
      Expect('(', "'(' after '#'");
      const std::size_t start = pos_;
      const std::size_t close = text_.find(')', pos_);
      if (close == std::string_view::npos) Fail("unclosed #(", "')'");
      std::string_view name = text_.substr(start, close - start);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) {
        name.remove_prefix(1);
      }
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) {
        name.remove_suffix(1);
      }
      if (name.empty()) Fail("empty place name in #()", "#(<place name or id>)");
      const std::optional<PlaceId> place = resolve_ ? resolve_(name) : std::nullopt;
      if (!place) Fail("unknown place '" + std::string(name) + "'", "a place of this net");
      pos_ = close + 1;
      Emit(Op::kPlace, place->value());
      if (std::find(out_->places_.begin(), out_->places_.end(), *place) == out_->places_.end()) {
        out_->places_.push_back(*place);
      }
      return;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      double value = 0.0;
      const char* begin = text_.data() + pos_;
      const char* end = text_.data() + text_.size();
      const std::from_chars_result r = std::from_chars(begin, end, value);
      if (r.ec != std::errc()) Fail("bad number", "a decimal number such as 2.5");
      pos_ += static_cast<std::size_t>(r.ptr - begin);
      Emit(Op::kNumber, 0, value);
      return;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      const std::size_t start = pos_;
      while (pos_ < text_.size() && std::isalpha(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      const std::string_view word = text_.substr(start, pos_ - start);
      if (word != "min" && word != "max") {
        pos_ = start;
        Fail("unknown function '" + std::string(word) + "'", "min(...) or max(...)");
      }
      Expect('(', "'(' after min/max");
      int count = 0;
      do {
        Expr();
        ++count;
      } while (Accept(','));
      Expect(')', "',' or ')'");
      Emit(word == "min" ? Op::kMin : Op::kMax, count);
      return;
    }
    Fail("unexpected '" + std::string(1, c) + "'", "a number, #(place), min, max or (");
  }

  std::string_view text_;
  const RateExpression::PlaceResolver& resolve_;
  RateExpression* out_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  static constexpr int kMaxNesting = 200;  // of '(', '-', min( and max(
  int nesting_ = 0;
};

RateExpression RateExpression::Constant(double value) {
  RateExpression e;
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), value);
  e.text_.assign(buffer, r.ptr);
  e.program_.push_back(Instruction{Op::kNumber, 0, value});
  return e;
}

RateExpression RateExpression::Parse(std::string_view text, const PlaceResolver& resolve) {
  RateExpression e;
  e.text_ = std::string(text);
  RateExpressionParser(text, resolve, &e).Run();
  return e;
}

double RateExpression::Evaluate(const Marking& marking) const {
  return Evaluate(marking.tokens().data());
}

double RateExpression::Evaluate(const int* tokens) const {
  constexpr int kInline = 32;
  double inline_stack[kInline] = {};
  std::vector<double> heap_stack;
  double* stack = inline_stack;
  if (max_stack_ > kInline) {
    heap_stack.resize(static_cast<std::size_t>(max_stack_));
    stack = heap_stack.data();
  }
  int top = 0;
  for (const Instruction& in : program_) {
    switch (in.op) {
      case Op::kNumber: stack[top++] = in.value; break;
      case Op::kPlace: stack[top++] = static_cast<double>(tokens[in.arg]); break;
      case Op::kAdd:
        --top;
        stack[top - 1] += stack[top];
        break;
      case Op::kSub:
        --top;
        stack[top - 1] -= stack[top];
        break;
      case Op::kMul:
        --top;
        stack[top - 1] *= stack[top];
        break;
      case Op::kDiv:
        --top;
        if (stack[top] == 0.0) {
          throw std::domain_error("rate expression '" + text_ + "' divides by zero");
        }
        stack[top - 1] /= stack[top];
        break;
      case Op::kNeg: stack[top - 1] = -stack[top - 1]; break;
      case Op::kMin:
      case Op::kMax: {
        double v = stack[top - in.arg];
        for (int i = top - in.arg + 1; i < top; ++i) {
          v = in.op == Op::kMin ? std::min(v, stack[i]) : std::max(v, stack[i]);
        }
        top -= in.arg;
        stack[top++] = v;
        break;
      }
    }
  }
  return stack[0];
}

}  // namespace petrel::cortex
