#include "glauert_log_integrals.h"

#include <cmath>
#include <vector>

#include "indicial/cascade.h"

namespace indicial {
namespace {

// A cosine series sum_j c_j cos(j t).
using CosineSeries = std::vector<double>;

const double kLog2 = std::log(2.0);

CosineSeries glauert_basis(int n, int length) {
  CosineSeries c(length, 0.0);
  if (n == 0) {
    c[0] = 1.0;
    c[1] = 1.0;
  } else {  // sin(n t) sin(t) = (cos((n-1) t) - cos((n+1) t))/2
    c[n - 1] += 0.5;
    c[n + 1] -= 0.5;
  }
  return c;
}

// cos(t) times the series.
CosineSeries times_cosine(const CosineSeries& c) {
  CosineSeries out(c.size(), 0.0);
  for (std::size_t j = 0; j < c.size(); ++j) {
    if (c[j] == 0.0) continue;
    if (j == 0) {
      out[1] += c[0];
    } else {
      out[j - 1] += 0.5 * c[j];
      if (j + 1 < c.size()) out[j + 1] += 0.5 * c[j];
    }
  }
  return out;
}

// int_0^pi (ln|cos phi - cos theta| - ln 2) f(phi) d phi = int ln|x - xi| f d phi, in theta.
CosineSeries log_transform(const CosineSeries& c) {
  CosineSeries out(c.size(), 0.0);
  out[0] = -kPi * kLog2 * c[0] - kLog2 * kPi * c[0];
  for (std::size_t j = 1; j < c.size(); ++j) out[j] = -kPi / static_cast<double>(j) * c[j];
  return out;
}

Eigen::MatrixXd project(int terms, const std::vector<CosineSeries>& columns) {
  Eigen::MatrixXd g(terms, terms);
  for (int n = 0; n < terms; ++n) {
    for (int m = 0; m < terms; ++m) g(m, n) = (m == 0 ? kPi : 0.5 * kPi) * columns[n][m];
  }
  return g;
}

}  // namespace

Eigen::MatrixXd log_kernel_projection(int terms) {
  std::vector<CosineSeries> columns;
  for (int n = 0; n < terms; ++n) columns.push_back(log_transform(glauert_basis(n, terms + 3)));
  return project(terms, columns);
}

Eigen::MatrixXd x_log_kernel_projection(int terms) {
  // (x - xi) ln|x - xi| = (cos phi - cos theta)/2 ln|x - xi|.
  std::vector<CosineSeries> columns;
  for (int n = 0; n < terms; ++n) {
    const CosineSeries basis = glauert_basis(n, terms + 3);
    const CosineSeries first = log_transform(times_cosine(basis));
    const CosineSeries second = times_cosine(log_transform(basis));
    CosineSeries column(basis.size());
    for (std::size_t j = 0; j < basis.size(); ++j) column[j] = 0.5 * (first[j] - second[j]);
    columns.push_back(column);
  }
  return project(terms, columns);
}

}  // namespace indicial
