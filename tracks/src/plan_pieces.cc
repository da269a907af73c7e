#include "plan_pieces.h"

namespace flange::tracks::plan {

// State at arc length u into piece p, from its start placement.
State PieceState(const Piece& p, double u) {
  State st;
  switch (p.kind) {
    case Piece::kLine:
      st = {p.x0 + u * std::cos(p.psi0), p.y0 + u * std::sin(p.psi0), p.psi0, 0.0};
      break;
    case Piece::kArc: {
      const double k = p.k0;
      st.psi = p.psi0 + k * u;
      st.x = p.x0 + (std::sin(st.psi) - std::sin(p.psi0)) / k;
      st.y = p.y0 - (std::cos(st.psi) - std::cos(p.psi0)) / k;
      st.kappa = k;
      break;
    }
    case Piece::kClothoid: {
      const double dk = (p.k1 - p.k0) / p.length;
      auto psi = [&](double v) { return p.psi0 + p.k0 * v + 0.5 * dk * v * v; };
      // composite Gauss-Legendre over sub-intervals of at most 1 m
      const int n = std::max(1, static_cast<int>(std::ceil(u / 1.0)));
      double sx = 0.0, sy = 0.0;
      for (int i = 0; i < n; ++i) {
        const double a = u * i / n, b = u * (i + 1) / n;
        for (int g = 0; g < 8; ++g) {
          const double v = 0.5 * (a + b) + 0.5 * (b - a) * kGlX[g];
          sx += 0.5 * (b - a) * kGlW[g] * std::cos(psi(v));
          sy += 0.5 * (b - a) * kGlW[g] * std::sin(psi(v));
        }
      }
      st = {p.x0 + sx, p.y0 + sy, psi(u), p.k0 + dk * u};
      break;
    }
    case Piece::kParametric: {
      double q[2], d1[2], d2[2];
      p.curve->Eval(p.curve->ParamAt(u), q, d1, d2);
      const double c = std::cos(p.rot), s = std::sin(p.rot);
      const double lx = q[0] - p.cx, ly = q[1] - p.cy;
      st.x = p.x0 + c * lx - s * ly;
      st.y = p.y0 + s * lx + c * ly;
      st.psi = p.rot + std::atan2(d1[1], d1[0]);
      st.kappa = (d1[0] * d2[1] - d1[1] * d2[0]) / std::pow(std::hypot(d1[0], d1[1]), 3);
      break;
    }
    case Piece::kKink:
      st = {p.x0, p.y0, p.psi0 + p.kink, 0.0};
      break;
  }
  return st;
}

void Place(std::vector<Piece>& pieces, TrackGeometry& g) {
  State st;
  for (Piece& p : pieces) {
    p.x0 = st.x;
    p.y0 = st.y;
    p.psi0 = st.psi;
    if (p.kind == Piece::kParametric) {
      double q[2], d1[2], d2[2];
      p.curve->Eval(0.0, q, d1, d2);
      p.cx = q[0];
      p.cy = q[1];
      p.rot = st.psi - std::atan2(d1[1], d1[0]);
    }
    if (p.kind == Piece::kKink) {
      g.kink_s.push_back(p.s0);
      g.kink_angle.push_back(p.kink);
    }
    st = PieceState(p, p.length);
  }
}

}  // namespace flange::tracks::plan
