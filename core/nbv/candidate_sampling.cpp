#include "core/nbv/candidate_sampling.h"

#include <cmath>
#include <stdexcept>

#include "core/geometry/angles.h"

namespace asr::nbv {

std::vector<OrientationSample> spiralOrientations(int n) {
  if (n < 1) throw std::invalid_argument("sphere sample count must be >= 1");
  std::vector<OrientationSample> out;
  out.reserve(n);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 1.0 / n - 2.0 * i / n;
    const double lon = golden * i;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    OrientationSample s;
    s.azimuth = std::atan2(rho * std::sin(lon), rho * std::cos(lon));
    s.tilt = std::asin(z);
    s.axis = Eigen::Vector3d(std::cos(s.tilt) * std::cos(s.azimuth),
                             std::cos(s.tilt) * std::sin(s.azimuth), std::sin(s.tilt));
    out.push_back(s);
  }
  return out;
}

std::vector<OrientationSample> reachableOrientations(int n, const PanTiltUnit& ptu) {
  std::vector<OrientationSample> out;
  for (const auto& s : spiralOrientations(n))
    if (s.tilt >= ptu.tilt_min && s.tilt <= ptu.tilt_max) out.push_back(s);
  return out;
}

double hexRadius(double contractor, double hex_radius, double exponent) {
  return std::pow(contractor, exponent) * hex_radius;
}

void hexGrid(const Eigen::Vector2d& centre, double c, double R, double exponent,
             const Eigen::Vector2d& map_size, std::vector<Eigen::Vector2d>& out) {
  out.clear();
  out.push_back(centre);
  const double r = hexRadius(c, R, exponent);
  const double h = r * std::cos(kPi / 6);
  const long span = std::max(static_cast<long>(std::ceil(c * 0.5 * map_size.x() / h)),
                             static_cast<long>(std::ceil(c * 0.25 * map_size.y() / r)));
  out.reserve(1 + 2 * static_cast<std::size_t>(2 * span) * static_cast<std::size_t>(2 * span + 1));
  for (long x = -span; x < span; ++x)
    for (long y = -span; y <= span; ++y) {
      const double o = (std::labs(y) % 2 == 0) ? h : 0.0;
      const double X = 2.0 * h * x + o;
      const double Y = 1.5 * r * y;
      out.emplace_back(centre.x() + X, centre.y() + Y + 0.5 * r);
      out.emplace_back(centre.x() + X, centre.y() + Y - 0.5 * r);
    }
}

namespace {

void appendLattice(const Eigen::Vector2d& anchor, double r, const Eigen::Vector2d& lo,
                   const Eigen::Vector2d& hi, std::vector<Eigen::Vector2d>& out) {
  const double h = r * std::cos(kPi / 6);
  const long x0 = static_cast<long>(std::floor((lo.x() - anchor.x()) / (2 * h))) - 1;
  const long x1 = static_cast<long>(std::ceil((hi.x() - anchor.x()) / (2 * h))) + 1;
  const long y0 = static_cast<long>(std::floor((lo.y() - anchor.y()) / (1.5 * r))) - 1;
  const long y1 = static_cast<long>(std::ceil((hi.y() - anchor.y()) / (1.5 * r))) + 1;
  for (long x = x0; x <= x1; ++x)
    for (long y = y0; y <= y1; ++y) {
      const double o = (std::labs(y) % 2 == 0) ? h : 0.0;
      const double X = anchor.x() + 2.0 * h * x + o;
      const double Y = anchor.y() + 1.5 * r * y;
      for (double s : {0.5 * r, -0.5 * r}) {
        const Eigen::Vector2d p(X, Y + s);
        if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) out.push_back(p);
      }
    }
}

}  // namespace

void hexLatticeOver(const Eigen::Vector2d& anchor, double r, const Eigen::Vector2d& lo,
                    const Eigen::Vector2d& hi, std::vector<Eigen::Vector2d>& out) {
  out.clear();
  appendLattice(anchor, r, lo, hi, out);
}

void hexGridInBox(const Eigen::Vector2d& centre, double r, const Eigen::Vector2d& lo,
                  const Eigen::Vector2d& hi, std::vector<Eigen::Vector2d>& out) {
  out.clear();
  out.push_back(centre);
  // Lattice vertices sit at +-r/2 off the rows through the anchor, so none equals the centre.
  appendLattice(centre, r, lo, hi, out);
}

}  // namespace asr::nbv
