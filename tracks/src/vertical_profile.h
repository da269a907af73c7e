// The vertical profile of a layout (BuildTrack, geometry.cc): slopes joined
// by smoothing arcs and point sections (cubic splines), one after another
// from z = 0; and the quadratic blend at a kink of a piecewise-linear
// function that both the smoothing arcs and the cant ramps use. Internal
// to tracks/.
#pragma once
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "flange/formats/text_fields.h"

#include "flange/tracks/cubic_spline.h"
#include "flange/tracks/layout.h"

namespace flange::tracks::plan {

// a quadratic blend of `length` centred at s from slope m1 to slope m2
struct Blend {
  double s = 0, m1 = 0, m2 = 0, length = 0;
};

// The vertical profile: slopes joined by smoothing arcs, and point sections
// (cubic splines), one after another from z = 0.
class Vertical {
 public:
  explicit Vertical(const TrackLayout& layout) {
    double vs = 0.0, vz = 0.0, last_grade = 0.0;
    for (std::size_t i = 0; i < layout.vertical.size(); ++i) {
      const std::string name = "vertical section " + std::to_string(i + 1);
      std::visit(
          [&](const auto& sec) {
            using T = std::decay_t<decltype(sec)>;
            VPiece p;
            p.s0 = vs;
            p.z0 = vz;
            if constexpr (std::is_same_v<T, SlopeSection>) {
              if (!(sec.length > 0.0)) throw std::invalid_argument(name + ": length must be positive");
              if (!(std::abs(sec.grade) < 0.1)) throw std::invalid_argument(name + ": grade beyond 100 ppt");
              if (sec.radius < 0.0) throw std::invalid_argument(name + ": smoothing radius must be >= 0");
              p.length = sec.length;
              p.grade = sec.grade;
              if (i > 0 && sec.radius > 0.0 && sec.grade != last_grade) {
                const double lb = sec.radius * std::abs(sec.grade - last_grade);
                if (lb > std::min(sec.length, vp_.back().length))
                  throw std::invalid_argument(name + ": the smoothing arc (" + FormatNumber(lb) +
                                              " m) is longer than the sections it joins");
                blends_.push_back({vs, last_grade, sec.grade, lb});
              }
              last_grade = sec.grade;
              vz += sec.grade * sec.length;
            } else {
              if (sec.s.size() < 2 || sec.s.size() != sec.z.size())
                throw std::invalid_argument(name + ": a point section needs >= 2 (s, z) points");
              if (sec.s.front() != 0.0) throw std::invalid_argument(name + ": the first distance must be 0");
              for (std::size_t k = 0; k < sec.s.size(); ++k)
                if (!(std::abs(sec.s[k]) <= kMaxLayoutPlan && std::abs(sec.z[k]) <= kMaxLayoutHeight))
                  throw std::invalid_argument(name + ": point " + std::to_string(k + 1) + " lies beyond " +
                                              FormatNumber(kMaxLayoutPlan) + " m along or " +
                                              FormatNumber(kMaxLayoutHeight) + " m in height");
              try {
                p.spline = std::make_shared<CubicSpline>(sec.s, sec.z);
              } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(name + ": " + e.what());
              }
              p.length = sec.s.back();
              p.z0 = vz - sec.z.front();
              vz = p.z0 + sec.z.back();
              last_grade = p.spline->Slope(p.length);
            }
            vs += p.length;
            vp_.push_back(p);
          },
          layout.vertical[i]);
    }
  }
  // the height at q (m) and the grade there
  double At(double q, double* grade) const {
    *grade = 0.0;
    if (vp_.empty()) return 0.0;
    const VPiece* p = &vp_.back();
    for (const VPiece& v : vp_)
      if (q < v.s0 + v.length) {
        p = &v;
        break;
      }
    double z;
    const double u = std::min(q - p->s0, p->length);
    if (p->spline) {
      z = p->z0 + p->spline->Value(u);
      *grade = q <= p->s0 + p->length ? p->spline->Slope(u) : 0.0;
    } else {
      z = p->z0 + p->grade * u;
      *grade = q <= p->s0 + p->length ? p->grade : 0.0;
    }
    for (const Blend& b : blends_) {
      const double t = q - b.s + 0.5 * b.length;
      if (t <= 0.0 || t >= b.length) continue;
      z += (b.m2 - b.m1) * t * t / (2.0 * b.length) - (q >= b.s ? (b.m2 - b.m1) * (q - b.s) : 0.0);
      *grade = b.m1 + (b.m2 - b.m1) * t / b.length;
    }
    return z;
  }

 private:
  struct VPiece {
    double s0 = 0, z0 = 0, length = 0, grade = 0;
    std::shared_ptr<CubicSpline> spline;
  };
  std::vector<VPiece> vp_;
  std::vector<Blend> blends_;
};

}  // namespace flange::tracks::plan
