// The expressions of .mdl arguments (fileformats/mdl_file.h, EvaluateMdlExpression).
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "fileformats/mdl_file.h"

namespace msd::mdl {
namespace {

// Recursive descent over one token: expr = term (('+'|'-') term)*, term = power (('*'|'/')
// power)*, power = unary (('^'|'**') power)?, unary = '-' unary | atom, atom = number | name |
// '(' expr ')'.
class Expression {
 public:
  Expression(std::string_view text, const std::vector<std::pair<std::string, double>>& params)
      : s_(text), params_(params) {}

  double Value() {
    const double v = Sum();
    if (at_ != s_.size()) Fail("unexpected '" + std::string(1, s_[at_]) + "'");
    if (!std::isfinite(v)) Fail("the value is not finite");
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& why) const {
    throw MdlError("'" + std::string(s_) + "': " + why);
  }
  bool Eat(std::string_view op) {
    if (s_.substr(at_, op.size()) != op) return false;
    at_ += op.size();
    return true;
  }
  double Sum() {
    double v = Product();
    for (;;) {
      if (Eat("+"))
        v += Product();
      else if (Eat("-"))
        v -= Product();
      else
        return v;
    }
  }
  double Product() {
    double v = Power();
    for (;;) {
      if (s_.substr(at_, 2) == "**") return v;
      if (Eat("*"))
        v *= Power();
      else if (Eat("/"))
        v /= Power();
      else
        return v;
    }
  }
  double Power() {
    const double base = Unary();
    if (Eat("^") || Eat("**")) return std::pow(base, Power());
    return base;
  }
  double Unary() {
    if (Eat("-")) return -Unary();
    if (Eat("+")) return Unary();
    return Atom();
  }
  double Atom() {
    if (Eat("(")) {
      const double v = Sum();
      if (!Eat(")")) Fail("a '(' is not closed");
      return v;
    }
    if (at_ >= s_.size()) Fail("a value is missing");
    const char c = s_[at_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return Number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return Name();
    Fail("unexpected '" + std::string(1, c) + "'");
  }
  double Number() {
    const std::string rest(s_.substr(at_));
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(rest, &used);
    } catch (const std::exception&) {
      Fail("not a number");
    }
    at_ += used;
    return v;
  }
  double Name() {
    std::size_t end = at_;
    while (end < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[end])) || s_[end] == '_'))
      ++end;
    const std::string name(s_.substr(at_, end - at_));
    at_ = end;
    if (Eat("(")) return Call(name);
    for (const auto& [n, v] : params_)
      if (n == name) return v;
    Fail("no param named '" + name + "' before this line");
  }
  // The functions of gen~'s expressions that mi-gen~ models use: sqrt, exp, log, abs, sin,
  // cos, tan, floor, ceil (one argument), pow, min, max (two).
  double Call(const std::string& f) {
    std::vector<double> a{Sum()};
    while (Eat(",")) a.push_back(Sum());
    if (!Eat(")")) Fail("a '(' is not closed");
    static const std::pair<const char*, double (*)(double)> kOne[] = {{"sqrt", [](double x) { return std::sqrt(x); }},
                                                                      {"exp", [](double x) { return std::exp(x); }},
                                                                      {"log", [](double x) { return std::log(x); }},
                                                                      {"abs", [](double x) { return std::abs(x); }},
                                                                      {"sin", [](double x) { return std::sin(x); }},
                                                                      {"cos", [](double x) { return std::cos(x); }},
                                                                      {"tan", [](double x) { return std::tan(x); }},
                                                                      {"floor", [](double x) { return std::floor(x); }},
                                                                      {"ceil", [](double x) { return std::ceil(x); }}};
    for (const auto& [name, fn] : kOne)
      if (f == name) {
        if (a.size() != 1) Fail(f + " takes 1 argument");
        return fn(a[0]);
      }
    if (f == "pow" || f == "min" || f == "max") {
      if (a.size() != 2) Fail(f + " takes 2 arguments");
      return f == "pow"   ? std::pow(a[0], a[1])
             : f == "min" ? std::min(a[0], a[1])
                          : std::max(a[0], a[1]);
    }
    Fail("no function named '" + f + "'");
  }

  std::string_view s_;
  const std::vector<std::pair<std::string, double>>& params_;
  std::size_t at_ = 0;
};

}  // namespace

double EvaluateMdlExpression(std::string_view text,
                             const std::vector<std::pair<std::string, double>>& params) {
  return Expression(text, params).Value();
}

}  // namespace msd::mdl
