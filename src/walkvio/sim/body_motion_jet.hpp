#pragma once
// A scalar signal of time with its first two time derivatives, f(t), f'(t), f''(t), and the
// arithmetic that carries them exactly (product and chain rules). The motion generator builds
// every position and angle from these so velocity, acceleration and angular rate are analytic.
//
//   (a b)'' = a'' b + 2 a' b' + a b''          sin(a)'' = cos(a) a'' - sin(a) a'^2
//   f(u(t))' = f'(u) u'   f(u(t))'' = f''(u) u'^2 + f'(u) u''

#include <cmath>

namespace walkvio::sim {

struct Jet {
  double v = 0.0;   ///< f(t)
  double d = 0.0;   ///< df/dt
  double dd = 0.0;  ///< d2f/dt2

  static Jet constant(double value) { return {value, 0.0, 0.0}; }
  /// f(t) = t - t0.
  static Jet timeSince(double t, double t0) { return {t - t0, 1.0, 0.0}; }
};

inline Jet operator+(const Jet& a, const Jet& b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
inline Jet operator-(const Jet& a, const Jet& b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline Jet operator-(const Jet& a) { return {-a.v, -a.d, -a.dd}; }
inline Jet operator*(double k, const Jet& a) { return {k * a.v, k * a.d, k * a.dd}; }
inline Jet operator*(const Jet& a, const Jet& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
inline Jet& operator+=(Jet& a, const Jet& b) {
  a = a + b;
  return a;
}

/// f(u(t)) from f(u), f'(u), f''(u) at u = u(t).
inline Jet chain(double f, double df, double ddf, const Jet& u) {
  return {f, df * u.d, ddf * u.d * u.d + df * u.dd};
}

inline Jet jetSin(const Jet& a) {
  const double s = std::sin(a.v);
  const double c = std::cos(a.v);
  return chain(s, c, -s, a);
}
inline Jet jetCos(const Jet& a) {
  const double s = std::sin(a.v);
  const double c = std::cos(a.v);
  return chain(c, -s, -c, a);
}
inline Jet jetExp(const Jet& a) {
  const double e = std::exp(a.v);
  return chain(e, e, e, a);
}

/// Quintic smootherstep S(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1] (0 below, 1 above), with S', S''.
/// S'(0) = S'(1) = S''(0) = S''(1) = 0, so blends built from it are C2.
struct Smootherstep {
  double s, ds, dds;
};
inline Smootherstep smootherstep(double u) {
  if (u <= 0.0) return {0.0, 0.0, 0.0};
  if (u >= 1.0) return {1.0, 0.0, 0.0};
  const double u2 = u * u;
  const double u3 = u2 * u;
  return {u3 * (10.0 - 15.0 * u + 6.0 * u2), 30.0 * u2 * (1.0 - 2.0 * u + u2),
          60.0 * u * (1.0 - 3.0 * u + 2.0 * u2)};
}
/// S(u(t)) as a Jet.
inline Jet jetSmootherstep(const Jet& u) {
  const Smootherstep s = smootherstep(u.v);
  return chain(s.s, s.ds, s.dds, u);
}

}  // namespace walkvio::sim
