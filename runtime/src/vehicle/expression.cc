#include "flange/runtime/vehicle/expression.h"

#include <cctype>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {
namespace {

class Parser {
 public:
  Parser(const std::string& t, const std::function<bool(const std::string&, double*)>& lookup)
      : t_(t), lookup_(lookup) {}

  double Parse() {
    const double v = Sum();
    Skip();
    if (i_ != t_.size()) Fail("unexpected '" + std::string(1, t_[i_]) + "'");
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::invalid_argument("expression '" + t_ + "' at " + std::to_string(i_ + 1) + ": " + what);
  }
  void Skip() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }
  bool Eat(char c) {
    Skip();
    if (i_ < t_.size() && t_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  double Sum() {
    double v = Product();
    while (true) {
      if (Eat('+')) v += Product();
      else if (Eat('-')) v -= Product();
      else return v;
    }
  }
  double Product() {
    double v = Unary();
    while (true) {
      if (Eat('*')) v *= Unary();
      else if (Eat('/')) {
        const double d = Unary();
        if (d == 0.0) Fail("division by zero");
        v /= d;
      } else {
        return v;
      }
    }
  }
  // unary minus binds looser than ^ (-2^2 = -4), ^ is right-associative
  double Unary() {
    if (Eat('-')) return -Unary();
    if (Eat('+')) return Unary();
    return Power();
  }
  double Power() {
    const double base = Atom();
    if (Eat('^')) return std::pow(base, Unary());
    return base;
  }
  double Atom() {
    Skip();
    if (i_ >= t_.size()) Fail("expected a number, name or '('");
    if (Eat('(')) {
      const double v = Sum();
      if (!Eat(')')) Fail("expected ')'");
      return v;
    }
    const char c = t_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t used = 0;
      double v;
      try {
        v = std::stod(t_.substr(i_), &used);
      } catch (const std::exception&) {
        Fail("bad number");
      }
      i_ += used;
      return v;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = i_;
      while (i_ < t_.size() && (std::isalnum(static_cast<unsigned char>(t_[i_])) || t_[i_] == '_')) ++i_;
      const std::string name = t_.substr(start, i_ - start);
      if (Eat('(')) return Call(name);
      double v;
      if (lookup_ && lookup_(name, &v)) return v;
      if (name == "pi") return std::numbers::pi;
      if (name == "g") return 9.81;
      i_ = start;
      Fail("unknown name '" + name + "'");
    }
    Fail("unexpected '" + std::string(1, c) + "'");
  }
  double Call(const std::string& f) {
    const double a = Sum();
    double b = 0.0;
    const bool two = f == "min" || f == "max";
    if (two) {
      if (!Eat(',')) Fail(f + " takes two arguments");
      b = Sum();
    }
    if (!Eat(')')) Fail("expected ')'");
    if (f == "sqrt") {
      if (a < 0.0) Fail("sqrt of a negative number");
      return std::sqrt(a);
    }
    if (f == "abs") return std::abs(a);
    if (f == "sin") return std::sin(a);
    if (f == "cos") return std::cos(a);
    if (f == "tan") return std::tan(a);
    if (f == "atan") return std::atan(a);
    if (f == "exp") return std::exp(a);
    if (f == "log") {
      if (a <= 0.0) Fail("log of a non-positive number");
      return std::log(a);
    }
    if (f == "min") return std::min(a, b);
    if (f == "max") return std::max(a, b);
    Fail("unknown function '" + f + "'");
  }

  const std::string& t_;
  const std::function<bool(const std::string&, double*)>& lookup_;
  std::size_t i_ = 0;
};

}  // namespace

double EvaluateExpression(const std::string& text, const std::function<bool(const std::string&, double*)>& lookup) {
  Parser p(text, lookup);
  const double v = p.Parse();
  if (!std::isfinite(v)) throw std::invalid_argument("expression '" + text + "' does not give a finite number");
  return v;
}

}  // namespace flange::runtime
