// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CubicSpline.h
 * @brief Interpolating C² cubic spline through 3-D points, open (natural ends) or closed
 * (periodic).
 *
 * The spline passes through every knot p_i at the chord-length parameter u_i
 * (u_0 = 0, u_{i+1} = u_i + |p_{i+1} - p_i|), or at the centripetal one
 * (u_{i+1} = u_i + |p_{i+1} - p_i|^½). Centripetal parameters keep a curve through unevenly
 * spaced knots (a short step beside a long one, as where a row of leaflet nodes climbs the side
 * of a narrow prolapsing scallop) from overshooting and looping back; on evenly spaced knots the
 * two agree. It is evaluated in *knot-index
 * coordinates*: t = i + f means "fraction f of the way, in parameter, along interval i".
 * Sampling t at whole numbers therefore reproduces the knots exactly, which is what
 * lets a refined leaflet mesh contain every traced point as a node.
 */
#ifndef MitralKit_CubicSpline_h
#define MitralKit_CubicSpline_h

#include "Geometry.h"

#include <string>
#include <vector>

namespace mitral
{
class CubicSpline
{
public:
  enum class Ends
  {
    Natural,  ///< open curve, zero curvature at both ends
    Periodic, ///< closed curve, the last knot joins the first with C² continuity
  };

  enum class Parametrization
  {
    ChordLength, ///< u advances by the distance between consecutive knots
    Centripetal, ///< u advances by the square root of that distance
  };

  /// Fits the spline. Returns false (and fills @p error) for fewer than 2 knots
  /// (3 when periodic) or for a zero-length interval between consecutive knots.
  bool Fit(const std::vector<Point3>& knots,
           Ends ends,
           std::string* error = nullptr,
           Parametrization parametrization = Parametrization::ChordLength);

  /// Number of intervals: n - 1 when open, n when periodic.
  int GetNumberOfIntervals() const { return static_cast<int>(this->Parameters.size()) - 1; }

  /// Point on interval @p interval at parameter fraction @p fraction in [0, 1].
  Point3 Evaluate(int interval, double fraction) const;

  /// Samples @p count points evenly in knot-index coordinates from the first knot to the
  /// last (open) or around the loop without repeating the first (periodic). When
  /// count - 1 (open) or count (periodic) is a whole multiple of the interval count,
  /// every knot is returned exactly.
  std::vector<Point3> Resample(int count) const;

  /// Point at knot-index coordinate @p t (interval + fraction); wraps around when periodic,
  /// clamps to the ends when open.
  Point3 EvaluateAt(double t) const;

  /// Point at parameter @p u in [0, GetChordLength()] (the chord length when fitted with
  /// chord-length parameters).
  Point3 EvaluateAtLength(double u) const;

  /// Samples @p count points of an open curve evenly in chord length from the first knot to
  /// the last (first and last knots exactly).
  std::vector<Point3> ResampleByLength(int count) const;

  /// The parameter range: the total chord length of the knot polygon with chord-length
  /// parameters.
  double GetChordLength() const { return this->Parameters.back(); }

private:
  bool Closed = false;
  std::vector<double> Parameters;   // u_0 .. u_intervals
  std::vector<Point3> Knots;        // p_0 .. p_intervals (periodic: last repeats the first)
  std::vector<Point3> SecondDerivs; // M_i at each knot, same size as Knots
};

/// Solves a tridiagonal system in place (Thomas algorithm). sub[0] and sup[n-1] are unused.
void SolveTridiagonal(std::vector<double> sub,
                      std::vector<double> diag,
                      std::vector<double> sup,
                      std::vector<Point3>& rhs);

/// Solves a cyclic tridiagonal system (corner terms sub[0] and sup[n-1]) by Sherman–Morrison.
void SolveCyclicTridiagonal(const std::vector<double>& sub,
                            const std::vector<double>& diag,
                            const std::vector<double>& sup,
                            std::vector<Point3>& rhs);
}

#endif
