#include "core/io/dicom/slice_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/common/input_error.hpp"

namespace lwv::kernel::dicom {

namespace {

using Vec = std::array<double, 3>;

double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec minus(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

std::string mm(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x << " mm";
  return s.str();
}

bool finite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

void checkSlice(const SliceHeader& s, const std::string& what) {
  if (!finite(s.position) || !finite(s.orientation) || !finite(s.pixelSpacing))
    throw InputError(what, "a slice's position, orientation or pixel spacing is not a finite number");
  if (!(s.pixelSpacing[0] > 0.0) || !(s.pixelSpacing[1] > 0.0))
    throw InputError(what, "PixelSpacing must be positive");
  if (s.rows == 0 || s.columns == 0) throw InputError(what, "a slice has no rows or columns");
  const Vec row{s.orientation[0], s.orientation[1], s.orientation[2]};
  const Vec column{s.orientation[3], s.orientation[4], s.orientation[5]};
  if (std::abs(norm(row) - 1.0) > 1e-3 || std::abs(norm(column) - 1.0) > 1e-3 || std::abs(dot(row, column)) > 1e-3)
    throw InputError(what, "ImageOrientationPatient is not two orthogonal unit vectors");
}

void checkSameFrame(std::span<const SliceHeader> slices, const std::string& what) {
  const SliceHeader& first = slices.front();
  for (const SliceHeader& s : slices) {
    if (s.rows != first.rows || s.columns != first.columns)
      throw InputError(what, "slices of different sizes (" + std::to_string(first.columns) + "x" +
                                 std::to_string(first.rows) + " and " + std::to_string(s.columns) + "x" +
                                 std::to_string(s.rows) + ")");
    for (int i = 0; i < 6; ++i)
      if (std::abs(s.orientation[i] - first.orientation[i]) > 1e-4)
        throw InputError(what, "mixed orientations: its slices do not share one ImageOrientationPatient");
    for (int i = 0; i < 2; ++i)
      if (std::abs(s.pixelSpacing[i] - first.pixelSpacing[i]) > 1e-4 * first.pixelSpacing[i])
        throw InputError(what, "slices of different PixelSpacing");
  }
}

/// Slices whose positions move within their own plane from one to the next were taken with a
/// tilted gantry: their grid is sheared, which an axis-aligned volume cannot hold.
void checkNoTilt(std::span<const SliceHeader> slices, const std::vector<std::size_t>& order, const Vec& normal,
                 const std::string& what) {
  const Vec& p0 = slices[order.front()].position;
  for (std::size_t i : order) {
    const Vec d = minus(slices[i].position, p0);
    const double along = dot(d, normal);
    const Vec inPlane{d[0] - along * normal[0], d[1] - along * normal[1], d[2] - along * normal[2]};
    const double shift = norm(inPlane);
    if (shift > 0.01 + 1e-3 * std::abs(along)) {
      const double degrees = std::atan2(shift, std::abs(along)) * 180.0 / 3.14159265358979323846;
      throw InputError(what, "gantry tilt: slices are shifted by " + mm(shift) + " in their plane over " +
                                 mm(std::abs(along)) + " (about " + std::to_string(static_cast<int>(degrees + 0.5)) +
                                 " degrees); resample the series to an untilted grid first");
    }
  }
}

double checkedSliceSpacing(const std::vector<double>& positions, const std::string& what) {
  std::vector<double> gaps(positions.size() - 1);
  for (std::size_t i = 0; i + 1 < positions.size(); ++i) gaps[i] = positions[i + 1] - positions[i];
  for (std::size_t i = 0; i < gaps.size(); ++i)
    if (gaps[i] < 1e-3)
      throw InputError(what, "two slices at the same position (" + mm(positions[i]) +
                                 " along the normal): two acquisitions in one series?");
  std::vector<double> sorted = gaps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double tolerance = std::max(0.01, kSpacingTolerance * median);
  for (std::size_t i = 0; i < gaps.size(); ++i)
    if (gaps[i] > 1.5 * median)
      throw InputError(what, "missing slices: a gap of " + mm(gaps[i]) + " after slice " + std::to_string(i) +
                                 " where the others are " + mm(median) + " apart (about " +
                                 std::to_string(static_cast<long>(std::lround(gaps[i] / median)) - 1) +
                                 " slices missing)");
  const auto [lo, hi] = std::minmax_element(gaps.begin(), gaps.end());
  if (*hi - *lo > tolerance)
    throw InputError(what, "unequal slice spacing: " + mm(*lo) + " to " + mm(*hi) + " (tolerance " + mm(tolerance) +
                               ")");
  return (positions.back() - positions.front()) / static_cast<double>(gaps.size());
}

}  // namespace

SeriesGeometry arrangeSlices(std::span<const SliceHeader> slices, const std::string& what) {
  if (slices.empty()) throw InputError(what, "no slices");
  if (slices.size() > 0x7fffffffu) throw InputError(what, "too many slices");
  for (const SliceHeader& s : slices) checkSlice(s, what);
  checkSameFrame(slices, what);
  const SliceHeader& first = slices.front();
  Vec row{first.orientation[0], first.orientation[1], first.orientation[2]};
  Vec column{first.orientation[3], first.orientation[4], first.orientation[5]};
  for (Vec* v : {&row, &column}) {  // written to a few decimals: unit length within 1e-3 only
    const double n = norm(*v);
    for (double& x : *v) x /= n;
  }
  Vec normal = cross(row, column);
  const double length = norm(normal);
  for (double& x : normal) x /= length;

  SeriesGeometry g;
  std::vector<double> along(slices.size());
  for (std::size_t i = 0; i < slices.size(); ++i) along[i] = dot(slices[i].position, normal);
  g.order.resize(slices.size());
  std::iota(g.order.begin(), g.order.end(), std::size_t{0});
  std::stable_sort(g.order.begin(), g.order.end(), [&](std::size_t a, std::size_t b) { return along[a] < along[b]; });

  double sliceSpacing = 1.0;
  if (slices.size() > 1) {
    checkNoTilt(slices, g.order, normal, what);
    std::vector<double> positions(slices.size());
    for (std::size_t i = 0; i < slices.size(); ++i) positions[i] = along[g.order[i]];
    sliceSpacing = checkedSliceSpacing(positions, what);
  }
  g.dims = {first.columns, first.rows, static_cast<std::uint32_t>(slices.size())};
  // PixelSpacing is (between rows, between columns): x steps along a row, i.e. between columns.
  g.spacing = {first.pixelSpacing[1], first.pixelSpacing[0], sliceSpacing};
  for (int r = 0; r < 3; ++r) {
    g.orientation.direction[r] = row[r];
    g.orientation.direction[3 + r] = column[r];
    g.orientation.direction[6 + r] = normal[r];
  }
  g.orientation.origin = slices[g.order.front()].position;
  g.orientation.patient = true;
  return g;
}

}  // namespace lwv::kernel::dicom
