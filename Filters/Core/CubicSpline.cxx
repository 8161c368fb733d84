// SPDX-License-Identifier: BSD-3-Clause
#include "CubicSpline.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mitral
{

void SolveTridiagonal(std::vector<double> sub,
                      std::vector<double> diag,
                      std::vector<double> sup,
                      std::vector<Point3>& rhs)
{
  const std::size_t n = diag.size();
  for (std::size_t i = 1; i < n; ++i)
  {
    const double w = sub[i] / diag[i - 1];
    diag[i] -= w * sup[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  rhs[n - 1] /= diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;)
  {
    rhs[i] = (rhs[i] - sup[i] * rhs[i + 1]) / diag[i];
  }
}

void SolveCyclicTridiagonal(const std::vector<double>& sub,
                            const std::vector<double>& diag,
                            const std::vector<double>& sup,
                            std::vector<Point3>& rhs)
{
  // A = T + u vᵀ with u = (gamma, 0, .., sup[n-1]) and v = (1, 0, .., sub[0] / gamma).
  const std::size_t n = diag.size();
  const double alpha = sup[n - 1]; // A(n-1, 0)
  const double beta = sub[0];      // A(0, n-1)
  const double gamma = -diag[0];
  std::vector<double> d = diag;
  d[0] -= gamma;
  d[n - 1] -= alpha * beta / gamma;
  SolveTridiagonal(sub, d, sup, rhs);
  std::vector<Point3> u(n, Point3::Zero());
  u[0] = Point3::Constant(gamma);
  u[n - 1] = Point3::Constant(alpha);
  SolveTridiagonal(sub, d, sup, u);
  const Point3 num = rhs[0] + (beta / gamma) * rhs[n - 1];
  const double den = 1.0 + u[0][0] + (beta / gamma) * u[n - 1][0];
  const Point3 factor = num / den;
  for (std::size_t i = 0; i < n; ++i)
  {
    rhs[i] -= u[i][0] * factor;
  }
}

bool CubicSpline::Fit(const std::vector<Point3>& knots,
                      Ends ends,
                      std::string* error,
                      Parametrization parametrization)
{
  const bool periodic = ends == Ends::Periodic;
  const std::size_t n = knots.size();
  if (n < (periodic ? 3u : 2u))
  {
    if (error)
    {
      *error = "a cubic spline needs at least " + std::to_string(periodic ? 3 : 2) +
               " points, got " + std::to_string(n);
    }
    return false;
  }
  this->Closed = periodic;
  this->Knots = knots;
  if (periodic)
  {
    this->Knots.push_back(knots.front());
  }
  const std::size_t intervals = this->Knots.size() - 1;
  this->Parameters.assign(intervals + 1, 0.0);
  std::vector<double> h(intervals);
  for (std::size_t i = 0; i < intervals; ++i)
  {
    h[i] = (this->Knots[i + 1] - this->Knots[i]).norm();
    if (!(h[i] > 0.0) || !std::isfinite(h[i]))
    {
      if (error)
      {
        std::ostringstream msg;
        msg << "zero-length or non-finite spline interval between points " << i << " and "
            << (i + 1) % (periodic ? n : n + 1) << " (length " << h[i] << ")";
        *error = msg.str();
      }
      return false;
    }
    if (parametrization == Parametrization::Centripetal)
    {
      h[i] = std::sqrt(h[i]);
    }
    this->Parameters[i + 1] = this->Parameters[i] + h[i];
  }

  this->SecondDerivs.assign(intervals + 1, Point3::Zero());
  auto slope = [&](std::size_t i) -> Point3
  { return (this->Knots[i + 1] - this->Knots[i]) / h[i]; };
  if (periodic)
  {
    // Unknowns M_0 .. M_{n-1}; M_n = M_0.
    std::vector<double> sub(n), diag(n), sup(n);
    std::vector<Point3> rhs(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t prev = (i + n - 1) % n;
      sub[i] = h[prev];
      diag[i] = 2.0 * (h[prev] + h[i]);
      sup[i] = h[i];
      rhs[i] = 6.0 * (slope(i) - slope(prev));
    }
    SolveCyclicTridiagonal(sub, diag, sup, rhs);
    for (std::size_t i = 0; i < n; ++i)
    {
      this->SecondDerivs[i] = rhs[i];
    }
    this->SecondDerivs[n] = rhs[0];
  }
  else if (n > 2)
  {
    // Natural ends: M_0 = M_{n-1} = 0, unknowns M_1 .. M_{n-2}.
    const std::size_t m = n - 2;
    std::vector<double> sub(m), diag(m), sup(m);
    std::vector<Point3> rhs(m);
    for (std::size_t k = 0; k < m; ++k)
    {
      const std::size_t i = k + 1;
      sub[k] = h[i - 1];
      diag[k] = 2.0 * (h[i - 1] + h[i]);
      sup[k] = h[i];
      rhs[k] = 6.0 * (slope(i) - slope(i - 1));
    }
    SolveTridiagonal(sub, diag, sup, rhs);
    for (std::size_t k = 0; k < m; ++k)
    {
      this->SecondDerivs[k + 1] = rhs[k];
    }
  }
  return true;
}

Point3 CubicSpline::Evaluate(int interval, double fraction) const
{
  const std::size_t i = static_cast<std::size_t>(interval);
  const double h = this->Parameters[i + 1] - this->Parameters[i];
  const double b = fraction;
  const double a = 1.0 - b;
  // At b = 0 both cubic weights vanish exactly, so knots are reproduced bit for bit.
  return a * this->Knots[i] + b * this->Knots[i + 1] +
         ((a * a * a - a) * this->SecondDerivs[i] + (b * b * b - b) * this->SecondDerivs[i + 1]) *
           (h * h / 6.0);
}

std::vector<Point3> CubicSpline::Resample(int count) const
{
  const long intervals = this->GetNumberOfIntervals();
  const bool open = !this->Closed;
  std::vector<Point3> samples;
  if (count < 1 || intervals < 1)
  {
    return samples;
  }
  samples.reserve(static_cast<std::size_t>(count));
  // Sample k sits at knot-index coordinate k * intervals / steps, split exactly into
  // its whole and fractional part with integer arithmetic.
  const long steps = open ? std::max(count - 1, 1) : count;
  for (long k = 0; k < count; ++k)
  {
    const long scaled = k * intervals;
    long whole = scaled / steps;
    double fraction = static_cast<double>(scaled % steps) / static_cast<double>(steps);
    if (whole == intervals) // the open curve's last knot
    {
      whole = intervals - 1;
      fraction = 1.0;
    }
    samples.push_back(this->Evaluate(static_cast<int>(whole), fraction));
  }
  return samples;
}

Point3 CubicSpline::EvaluateAt(double t) const
{
  const int intervals = this->GetNumberOfIntervals();
  if (this->Closed)
  {
    t = std::fmod(t, static_cast<double>(intervals));
    if (t < 0.0)
    {
      t += intervals;
    }
  }
  else
  {
    t = std::min(std::max(t, 0.0), static_cast<double>(intervals));
  }
  int whole = static_cast<int>(t);
  if (whole >= intervals)
  {
    whole = intervals - 1;
  }
  return this->Evaluate(whole, std::min(1.0, t - whole));
}

Point3 CubicSpline::EvaluateAtLength(double u) const
{
  const int intervals = this->GetNumberOfIntervals();
  u = std::min(std::max(u, 0.0), this->Parameters.back());
  int k = static_cast<int>(std::upper_bound(this->Parameters.begin(), this->Parameters.end(), u) -
                           this->Parameters.begin()) -
          1;
  k = std::min(std::max(k, 0), intervals - 1);
  const double width = this->Parameters[k + 1] - this->Parameters[k];
  return this->Evaluate(k, width > 0.0 ? std::min(1.0, (u - this->Parameters[k]) / width) : 0.0);
}

std::vector<Point3> CubicSpline::ResampleByLength(int count) const
{
  std::vector<Point3> samples;
  if (count < 1 || this->GetNumberOfIntervals() < 1)
  {
    return samples;
  }
  samples.reserve(static_cast<std::size_t>(count));
  const double total = this->Parameters.back();
  for (int k = 0; k < count; ++k)
  {
    if (k == 0)
    {
      samples.push_back(this->Knots.front());
    }
    else if (k == count - 1)
    {
      samples.push_back(this->Knots.back());
    }
    else
    {
      samples.push_back(this->EvaluateAtLength(total * k / (count - 1)));
    }
  }
  return samples;
}
}
