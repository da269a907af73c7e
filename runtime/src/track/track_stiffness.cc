#include "flange/runtime/track/track_stiffness.h"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flange::runtime {

struct ProgrammedTrackStiffness::Parsers {
  std::array<std::string, kChannels> text;
  std::array<std::unique_ptr<mu::Parser>, kChannels> parser;
  mutable double s = 0;

  explicit Parsers(const std::array<std::string, kChannels>& given) : text(given) {
    for (std::size_t c = 0; c < kChannels; ++c)
      if (!text[c].empty()) parser[c] = Compile(c);
  }
  // the channel's expression compiled to bytecode, so that evaluating it never allocates
  std::unique_ptr<mu::Parser> Compile(std::size_t c) {
    auto p = std::make_unique<mu::Parser>();
    const std::string what = std::string(kNames[c]) + " = '" + text[c] + "'";
    try {
      p->DefineVar("s", &s);
      p->DefineConst("pi", std::numbers::pi);
      p->DefineConst("g", 9.81);
      p->SetExpr(text[c]);
      if (!std::isfinite(p->Eval())) throw std::invalid_argument(what + " is not finite at s = 0");
    } catch (const mu::Parser::exception_type& e) {
      throw std::invalid_argument(what + ": " + e.GetMsg());
    }
    return p;
  }
};

ProgrammedTrackStiffness::ProgrammedTrackStiffness() = default;
ProgrammedTrackStiffness::~ProgrammedTrackStiffness() = default;
ProgrammedTrackStiffness::ProgrammedTrackStiffness(const ProgrammedTrackStiffness& o) { *this = o; }
ProgrammedTrackStiffness& ProgrammedTrackStiffness::operator=(const ProgrammedTrackStiffness& o) {
  // the other's expressions compiled again: each copy evaluates on its own
  if (this != &o) parsers_ = o.parsers_ ? std::make_unique<Parsers>(o.parsers_->text) : nullptr;
  return *this;
}

ProgrammedTrackStiffness ProgrammedTrackStiffness::FromExpressions(
    const std::array<std::string, kChannels>& expressions) {
  ProgrammedTrackStiffness out;
  // none at all: empty, so that a run without them looks nothing up
  const bool any = std::any_of(expressions.begin(), expressions.end(), [](const std::string& e) { return !e.empty(); });
  if (any) out.parsers_ = std::make_unique<Parsers>(expressions);
  return out;
}

void ProgrammedTrackStiffness::At(double s, std::array<double, kChannels>* out) const {
  out->fill(0.0);
  if (!parsers_) return;
  parsers_->s = s;
  for (std::size_t c = 0; c < kChannels; ++c)
    if (parsers_->parser[c]) (*out)[c] = parsers_->parser[c]->Eval();
}

}  // namespace flange::runtime
