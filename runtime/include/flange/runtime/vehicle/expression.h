// Arithmetic expressions for vehicle parameters (identifiers, §1.1): numbers,
// named parameters, + - * / ^ (right-associative power), unary minus,
// parentheses, the constants pi and g (9.81 m/s^2), and the functions sqrt,
// abs, sin, cos, tan, atan, exp, log, min, max. A small recursive-descent
// parser, evaluated once when the model is built (never at run time).
#pragma once
#include <functional>
#include <string>

namespace flange::runtime {

// lookup(name, &value) returns false for unknown names. Throws
// std::invalid_argument with the position and what was expected.
double EvaluateExpression(const std::string& text, const std::function<bool(const std::string&, double*)>& lookup);

}  // namespace flange::runtime
